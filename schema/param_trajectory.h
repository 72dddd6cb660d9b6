// schema/param_trajectory.h: the 19 rig parameters sampled at given times (a synthesis's truth, a
// fit's result, a parameter CSV's rows).
#pragma once

#include <vector>

#include "schema/rig.h"

namespace prosodb::schema {

// Trajectories of the 19 parameters over time: one row per time.
struct ParamTrajectory {
    std::vector<double> times;          // Seconds, one per row.
    std::vector<RigParameters> values;  // One per row.

    bool operator==(const ParamTrajectory&) const = default;
};

}  // namespace prosodb::schema
