// fitting/lm_solver.h: the projected Levenberg–Marquardt fit of a face rig to markers, frame by
// frame.
#pragma once

#include <cstdint>

#include "fitting/face_rig.h"
#include "fitting/rig_fit.h"

namespace prosodb::fitting {

struct LmOptions {
    int maxIterations = 50;  // Per frame, >= 1.
    double tolerance =
        1e-7;  // Stop when the largest parameter step is below this (parameter units).
    // Temporal smoothness: adds smooth × Σ (k − k_previous)² to the per-frame cost of
    // Σ ‖measured − virtual‖² (mm²); units mm² per parameter unit². 0: none.
    double smooth = 0.0;
    // Robust loss: markers farther than huberMm from their virtual marker count linearly
    // (Huber, by iteratively reweighting), so that a swapped or wild marker does not drag
    // the fit. 0: plain least squares.
    double huberMm = 0.0;
    bool warmStart = true;  // Start each frame from the previous frame's solution.
    // A warm-started frame whose error ends above restartFactor × the previous frame's error
    // (and above 1 mm) is refitted from rest and the better fit kept. 0: never.
    double restartFactor = 4.0;
    // Fit a rigid head-pose correction per frame with the parameters (6 more unknowns; see
    // HeadPose). The head alignment leaves the error of a pose estimated from a few jig
    // markers, which the lever arm from the jig carries to every face marker; refitted here,
    // the pose is pinned by all the rig's head-rigid markers (FaceRig::isHeadRigid) and the
    // model of the moving ones. A frame with fewer than 3 valid head-rigid markers, or
    // collinear ones, keeps the identity. false: the markers are taken as head-fixed.
    bool headPose = false;
};

// One frame's result.
struct LmFrameResult {
    RigParameters k{};
    HeadPose pose;  // The identity unless LmOptions::headPose.
    double startRmsMm = 0;
    double finalRmsMm = 0;
    int iterations = 0;
    FitOutcome outcome = FitOutcome::kConverged;
};

// A projected LM within the rig's bounds: each step solves (JᵀWJ + λ diag) Δ = JᵀW e over the
// parameters not held at a bound by an outward gradient (and the 6 pose unknowns, which have
// no bounds), clamps k + Δ into the box, and is kept only when the cost falls (otherwise λ
// grows). Missing markers have weight 0. The Jacobian is the rig's analytic one; the pose is
// updated on the right, R ← R exp([δω]×), t ← t + R δt. Not thread-safe (reuses buffers).
class LmSolver {
public:
    // kInvalidArgument for maxIterations < 1, tolerance <= 0, or a negative smooth or huberMm.
    LmSolver(const FaceRig& rig, const LmOptions& options = {});

    // Fits one frame: measured holds markers × 3 mm in rig order, valid one flag per marker.
    // `previous` (may be null) is the smoothness prior's anchor; `startPose` (may be null: the
    // identity) where the pose starts when LmOptions::headPose.
    LmFrameResult solveFrame(const double* measured,
                             const std::uint8_t* valid,
                             const RigParameters& start,
                             const RigParameters* previous,
                             const HeadPose* startPose = nullptr) const;

    // Fits every frame. Stages: "rest" (the error with every parameter at rest, the thesis's
    // "Initial" error) and "lm" (after the fit). With LmOptions::headPose, TakeFit::headPoses
    // holds each frame's pose, warm-started from the previous frame's.
    TakeFit fit(const RigObservations& observations, const FrameProgress& progress = {}) const;

private:
    // The rig's markers for k, moved by the pose (rotation matrix, translation).
    void place(const RigParameters& k,
               const Eigen::Matrix3d& rotation,
               const Eigen::Vector3d& translation,
               Eigen::VectorXd& positions) const;
    double cost(const double* measured,
                const std::uint8_t* valid,
                const RigParameters& k,
                const Eigen::Matrix3d& rotation,
                const Eigen::Vector3d& translation,
                const RigParameters* previous,
                Eigen::VectorXd& positions) const;
    // Whether the frame's valid head-rigid markers pin a rigid motion (3, not collinear).
    bool poseObservable(const std::uint8_t* valid) const;

    const FaceRig& m_rig;
    LmOptions m_options;
    Eigen::Vector3d m_pivot = Eigen::Vector3d::Zero();
    mutable Eigen::VectorXd m_positions, m_trial;
    mutable Eigen::MatrixXd m_jacobian;
};

}  // namespace prosodb::fitting
