// schema/track.h: a sampled track of a bundle (F0, intensity, an imported SSFF track).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "schema/session.h"

namespace prosodb::schema {

// Values are held as double whatever their stored type; valueType records the type of the
// source (SSFF's FLOAT, DOUBLE, SHORT, LONG, BYTE, CHAR) so that exports can restore it.
struct Track {
    RowId id = 0;
    RowId bundleId = 0;
    std::string name;          // "f0", "intensity", "fm"...
    double startTime = 0.0;    // Seconds, time of frame 0.
    double frameRate = 100.0;  // Hz, > 0.
    int columns = 1;           // >= 1.
    std::string valueType = "DOUBLE";
    std::string unit;             // "Hz", "dB"...
    std::string algorithm;        // What made it: "praat-ac", "ssff-import".
    std::string settings = "{}";  // JSON of the parameters that made it.
    std::string created;          // ISO 8601 UTC, set by the store.
    std::vector<double> values;   // frames × columns, row-major.

    std::int64_t frames() const {
        return columns > 0 ? static_cast<std::int64_t>(values.size()) / columns : 0;
    }
};

}  // namespace prosodb::schema
