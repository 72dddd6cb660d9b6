// fitting/rig_fit.h: measured markers in a rig's marker order, and the per-frame result of fitting
// a rig to them.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "fitting/face_rig.h"
#include "schema/assert.h"
#include "schema/mocap.h"

namespace prosodb::fitting {

// Frames of measured positions in the order of a rig's virtual markers, in the rig's head
// frame (mm). A rig marker the capture lacks is never valid.
struct RigObservations {
    std::int64_t frames = 0;
    std::size_t markers = 0;
    std::vector<double> positions;    // frames × markers × 3, mm.
    std::vector<std::uint8_t> valid;  // frames × markers.

    // Frame f's markers × 3 positions and its markers flags; f in [0, frames).
    const double* frame(std::int64_t f) const {
        PROSODB_ASSERT(f >= 0 && f < frames, "a frame of the observations");
        return positions.data() + static_cast<std::size_t>(f) * markers * 3;
    }
    const std::uint8_t* validity(std::int64_t f) const {
        PROSODB_ASSERT(f >= 0 && f < frames, "a frame of the observations");
        return valid.data() + static_cast<std::size_t>(f) * markers;
    }
};

// The take's markers matched to the rig's by name. kInvalidArgument when fewer than 3 of
// the rig's markers are in the take (naming a few rig markers that were looked for).
RigObservations observationsFromTake(const FaceRig& rig, const schema::MocapTake& take);

// What happened to a frame (stored as the fit's outcome code).
enum class FitOutcome : std::uint8_t {
    kConverged = 0,      // The step or the cost change fell below the tolerance.
    kMaxIterations = 1,  // Stopped at the iteration limit.
    kNoMarkers = 2,      // No valid marker: parameters and errors are NaN.
    kStalled = 3,        // No step lowered the cost even with the largest damping.
    kGridDone = 4,       // The grid search visited its lattice (it has no convergence test).
};

// A frame's rigid head-pose correction, fitted with the parameters (LmOptions::headPose): the
// model's markers are R (v − pivot) + pivot + translation, with v the rig's markers, R the
// rotation by the rotation vector `rotation` (rad) and the pivot TakeFit::headPivot (mm).
struct HeadPose {
    Eigen::Vector3d rotation = Eigen::Vector3d::Zero();     // rad, about the pivot.
    Eigen::Vector3d translation = Eigen::Vector3d::Zero();  // mm.
    bool fitted = false;  // false: held at the identity (not asked, or too few head-rigid markers).
};

// Told before each frame is fitted: (frames done, frames in all). What it throws ends the fit
// there (a caller's cancel).
using FrameProgress = std::function<void(std::int64_t, std::int64_t)>;

// A fit of a rig to observations. errors: frames × stages, the RMS distance in mm between the
// measured and virtual markers (valid markers only) after each stage; stage 0 is the starting
// point: the rest pose, the thesis's "Initial" error.
struct TakeFit {
    std::int64_t frames = 0;
    int stages = 0;
    std::vector<std::string> stageNames;
    std::vector<RigParameters> values;
    std::vector<double> errors;
    std::vector<FitOutcome> outcomes;
    std::int64_t iterations = 0;  // LM iterations or grid model evaluations, summed over frames.
    std::int64_t restarts = 0;    // LM frames refitted from rest after a residual spike.
    std::vector<HeadPose> headPoses;  // Per frame when the lm fitted the head pose; else empty.
    Eigen::Vector3d headPivot = Eigen::Vector3d::Zero();  // Centroid of the rig's rest markers, mm.

    double error(std::int64_t frame, int stage) const {
        return errors[static_cast<std::size_t>(frame) * static_cast<std::size_t>(stages) +
                      static_cast<std::size_t>(stage)];
    }
};

// RMS distance (mm) between the measured and the virtual markers of one frame over its valid
// markers; NaN when none is valid.
double frameRmsError(const Eigen::VectorXd& model,
                     const double* measured,
                     const std::uint8_t* valid,
                     std::size_t markers);

// The RMS marker distance (mm) a perfect fit leaves on markers with Gaussian noise of
// sigmaMm per axis: sigma √3 √((3m − p) / 3m) for m markers and p fitted parameters (a
// least-squares fit of p unknowns to 3m coordinates leaves σ²(3m − p) of squared residual).
// 0 when 3m <= p.
double expectedResidualRms(double sigmaMm, std::size_t markers, int parameters = kRigParameters);

// The observations with each frame's markers mapped by the inverse of that frame's fitted
// head pose, y' = Rᵀ (y − pivot − t) + pivot: the measured markers in the rig's own frame,
// where the rig's markers at the fitted parameters meet them. Frames whose pose was not
// fitted stay as they are. kInvalidArgument when there is not one pose per frame.
void removeHeadPoses(RigObservations& observations,
                     const std::vector<HeadPose>& poses,
                     const Eigen::Vector3d& pivot);

// The noise floor of a whole fit: the mean over its solved frames of expectedResidualRms with
// that frame's valid markers and unknowns (19, plus 6 where the head pose was fitted), the
// figure the mean of the fit's last-stage errors is compared with. NaN when no frame was solved.
double fitNoiseFloor(const TakeFit& fit, const RigObservations& observations, double sigmaMm);

}  // namespace prosodb::fitting
