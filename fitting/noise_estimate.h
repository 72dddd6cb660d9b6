// fitting/noise_estimate.h: per-axis marker noise from the residuals of a rigid marker set.
#pragma once

#include <cstdint>

#include "fitting/rigid_tracker.h"

namespace prosodb::fitting {

// Standard deviations of marker position noise, mm, in the rigid body's reference frame.
struct NoiseEstimate {
    double x = 0, y = 0, z = 0;
    double rms = 0;            // sqrt((x² + y² + z²) / 3): one per-axis figure.
    std::int64_t frames = 0;   // Frames that contributed.
    std::int64_t samples = 0;  // Marker samples that contributed.
};

// Estimates the noise from a rigid track's per-axis residuals. A rigid fit to n markers
// absorbs 6 of their 3n degrees of freedom, so each axis's sum of squares is divided by
// frames × (n − 2) rather than by the sample count. kInvalidArgument when no frame used at
// least 3 markers.
NoiseEstimate estimateNoise(const RigidTrack& track);

}  // namespace prosodb::fitting
