// fitting/noise_estimate.cpp: residual sums of squares corrected for the rigid fit's degrees of
// freedom.
#include "fitting/noise_estimate.h"

#include <cmath>

#include "schema/error.h"

namespace prosodb::fitting {

NoiseEstimate estimateNoise(const RigidTrack& track) {
    const std::size_t n = track.markers.size();
    double sum[3] = {0, 0, 0};
    double dof = 0;
    NoiseEstimate out;
    for (std::size_t f = 0; f < track.solved.size(); ++f) {
        if (!track.solved[f]) continue;
        std::size_t used = 0;
        for (std::size_t j = 0; j < n; ++j) {
            if (!track.used[f * n + j]) continue;
            ++used;
            for (std::size_t k = 0; k < 3; ++k) {
                const double e = track.markerErrors[(f * n + j) * 3 + k];
                sum[k] += e * e;
            }
        }
        if (used < 3) continue;
        dof += static_cast<double>(used) - 2.0;
        out.samples += static_cast<std::int64_t>(used);
        ++out.frames;
    }
    if (out.frames == 0)
        throw schema::Error(schema::ErrorKind::kInvalidArgument, "noise estimate",
                            "no frame was solved from 3 or more markers");
    out.x = std::sqrt(sum[0] / dof);
    out.y = std::sqrt(sum[1] / dof);
    out.z = std::sqrt(sum[2] / dof);
    out.rms = std::sqrt((out.x * out.x + out.y * out.y + out.z * out.z) / 3.0);
    return out;
}

}  // namespace prosodb::fitting
