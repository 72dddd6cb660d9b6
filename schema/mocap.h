// schema/mocap.h: a motion-capture take, marker trajectories synchronised with a bundle's audio.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "schema/session.h"

namespace prosodb::schema {

// frames × markers × 3 positions in mm (float32), with a validity flag per frame and marker.
// Frame f is at audioOffset + f / frameRate seconds on the bundle's time axis.
struct MocapTake {
    RowId id = 0;
    RowId bundleId = 0;
    std::string name;  // Unique within the bundle.
    std::string sourceFile;
    std::optional<RowId> sourceTakeId;  // Set for derived takes (head-aligned, filtered).
    std::string derivation;             // "" for a raw take.
    double frameRate = 120.0;           // Hz, > 0.
    std::int64_t frames = 0;
    std::vector<std::string> markerNames;
    double audioOffset = 0.0;         // Seconds.
    std::vector<float> positions;     // frames × markers × 3, mm.
    std::vector<std::uint8_t> valid;  // frames × markers, 1 = seen.
    std::vector<double> transforms;   // Derived takes: frames × 12 (R row-major, then t in mm).
    std::vector<float> residuals;     // Derived takes: frames, mm.
    std::string settings = "{}";
    std::string created;

    std::size_t markerCount() const { return markerNames.size(); }
};

}  // namespace prosodb::schema
