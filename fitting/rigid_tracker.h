// fitting/rigid_tracker.h: per-frame rigid transforms of a marker set to its reference pose
// (Umeyama, no scaling).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "schema/mocap.h"

namespace prosodb::fitting {

struct RigidTrackOptions {
    // Frames [neutralStart, neutralEnd) whose head-fixed median is the reference pose; an empty
    // or inverted range means the whole take. Clamped to the take.
    std::int64_t neutralStart = 0;
    std::int64_t neutralEnd = -1;
    // A marker whose residual exceeds outlierFactor × the take's median marker residual (and
    // outlierFloorMm) is dropped and the frame refitted, while more than 3 markers remain.
    double outlierFactor = 4.0;
    double outlierFloorMm = 0.05;
};

// The rigid track of a marker set. The transform of frame f maps lab coordinates into the
// reference (head) frame: x_ref = R x_lab + t.
struct RigidTrack {
    std::vector<std::size_t> markers;   // Indices into the take's markers.
    std::vector<double> referencePose;  // markers × 3, mm.
    std::vector<std::uint8_t>
        solved;  // Per frame: 1 when at least 3 usable markers gave a transform.
    std::vector<double> transforms;  // frames × 12: R row-major then t (mm); NaN where unsolved.
    std::vector<float> residuals;    // Per frame: RMS distance of the used markers to the pose, mm;
                                     // NaN where unsolved.
    std::vector<float>
        markerErrors;  // frames × markers × 3: x_ref − pose per axis, mm; NaN where not used.
    std::vector<std::uint8_t> used;  // frames × markers: 1 when the marker entered the final fit.
    std::int64_t rejected = 0;       // Marker samples dropped as outliers.
    double medianMarkerResidualMm = 0;  // The take-wide scale the outlier test uses.

    std::int64_t solvedFrames() const;
};

// The markers' indices in the take, in the order given. kNotFound naming every missing name;
// kInvalidArgument for fewer than 3 names.
std::vector<std::size_t> markerIndices(const schema::MocapTake& take,
                                       const std::vector<std::string>& names);

// Tracks the markers through the take: the reference pose is the per-axis median of the
// neutral stretch after aligning it to its first complete frame (twice, so that head motion
// within the stretch does not blur the pose); each frame is then fitted from its visible
// markers, with outliers rejected. kInvalidArgument when fewer than 3 markers are given or no
// frame of the neutral stretch shows at least 3 of them.
RigidTrack trackRigid(const schema::MocapTake& take,
                      const std::vector<std::size_t>& markers,
                      const RigidTrackOptions& options = {});

}  // namespace prosodb::fitting
