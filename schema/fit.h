// schema/fit.h: face rigs and the per-frame fits of a rig to a take.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "schema/session.h"

namespace prosodb::schema {

// A face rig as its JSON document; sha256 (lower-case hex) of the JSON is set by the store.
struct Rig {
    RowId id = 0;
    std::string name;
    std::string json;
    std::string sha256;
    std::string created;
};

// Per-frame parameters of a rig fitted to a take. values: frames × parameters;
// errors: frames × stages (mm, RMS marker distance after each solver stage);
// outcomes: one solver outcome code per frame (0 converged; other codes belong to the solver).
struct Fit {
    RowId id = 0;
    RowId takeId = 0;
    RowId rigId = 0;
    std::string method;  // "lm", "grid".
    std::string settings = "{}";
    std::int64_t frames = 0;
    int parameters = 19;
    int stages = 1;
    std::vector<double> values;
    std::vector<double> errors;
    std::vector<std::uint8_t> outcomes;
    std::optional<double> noiseFloor;  // mm.
    std::string created;
};

// The track of a fit's head poses: 6 columns per frame, the rotation vector (degrees) and the
// translation (mm) of fitting::HeadPose; the pivot is the fit's settings head_pivot_mm. Written
// by the fit, read by whatever shows or evaluates it.
inline constexpr const char* kHeadPoseTrack = "fit:head_pose";

}  // namespace prosodb::schema
