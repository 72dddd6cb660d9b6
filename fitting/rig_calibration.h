// fitting/rig_calibration.h: calibrates a rig to a speaker and marker set from a neutral stretch of
// a head-aligned take.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "fitting/rig_definition.h"
#include "schema/mocap.h"

namespace prosodb::fitting {

struct CalibrationOptions {
    // Frames [start, end) of a neutral (closed-mouth, rest) stretch; end < 0: to the end of the
    // take.
    std::int64_t start = 0;
    std::int64_t end = -1;
    // (rig side, capture marker): the rig side is a landmark role of the rig ("nose_tip") or
    // one of its virtual marker names. Empty: every take marker whose name is a virtual marker.
    std::vector<std::pair<std::string, std::string>> landmarks;
    // Also fit a uniform scale (the speaker's face is smaller or larger than the rig's).
    bool scale = false;
    // A calibrated marker the rig has by name keeps that marker's jaw weight (or height rule);
    // any other within this distance (mm, rig frame) of a rig marker with its own jaw weight
    // takes that weight; farther ones follow the jaw's height rule.
    double jawWeightRadiusMm = 12.0;
};

// The rig placed on the capture: x_rig = scale × R x_take + t.
struct RigCalibration {
    RigDefinition rig;  // The rig with the take's markers as virtual markers.
    Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
    Eigen::Vector3d translation = Eigen::Vector3d::Zero();
    double scale = 1.0;
    double landmarkRmsMm = 0.0;  // RMS landmark distance after registration (rig frame).
    std::size_t landmarkCount = 0;
    std::vector<std::string>
        unplaced;  // Take markers with no valid neutral sample: not in the rig.
};

// Registers the take to the rig's head frame from the landmarks' neutral positions (per-axis
// median over the stretch; Umeyama), then places one virtual marker per take marker at its
// registered neutral median, so that the neutral pose fits at rest. kInvalidArgument for an
// empty or out-of-range stretch, fewer than 3 usable landmarks, collinear landmarks, or an
// unknown role; kNotFound for a landmark marker the take or the rig lacks.
RigCalibration calibrateRig(const RigDefinition& rig,
                            const schema::MocapTake& take,
                            const CalibrationOptions& options);

// A copy of the take with every valid position mapped by the calibration into the rig frame.
schema::MocapTake takeInRigFrame(const schema::MocapTake& take, const RigCalibration& calibration);

}  // namespace prosodb::fitting
