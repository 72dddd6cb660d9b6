// fitting/lm_solver.h: the projected Levenberg–Marquardt fit of a face rig to markers, frame by frame.
#pragma once

#include <cstdint>

#include "fitting/face_rig.h"
#include "fitting/rig_fit.h"

namespace prosodb::fitting {

struct LmOptions {
    int maxIterations = 50;       // Per frame, >= 1.
    double tolerance = 1e-7;      // Stop when the largest parameter step is below this (parameter units).
    // Temporal smoothness: adds smooth × Σ (k − k_previous)² to the per-frame cost of
    // Σ ‖measured − virtual‖² (mm²); units mm² per parameter unit². 0: none.
    double smooth = 0.0;
    // Robust loss: markers farther than huberMm from their virtual marker count linearly
    // (Huber, by iteratively reweighting), so that a swapped or wild marker does not drag
    // the fit. 0: plain least squares.
    double huberMm = 0.0;
    bool warmStart = true;        // Start each frame from the previous frame's solution.
    // A warm-started frame whose error ends above restartFactor × the previous frame's error
    // (and above 1 mm) is refitted from rest and the better fit kept. 0: never.
    double restartFactor = 4.0;
};

// One frame's result.
struct LmFrameResult {
    RigParameters k{};
    double startRmsMm = 0;
    double finalRmsMm = 0;
    int iterations = 0;
    FitOutcome outcome = FitOutcome::kConverged;
};

// A projected LM within the rig's bounds: each step solves (JᵀWJ + λ diag) Δ = JᵀW e over the
// parameters not held at a bound by an outward gradient, clamps k + Δ into the box, and is
// kept only when the cost falls (otherwise λ grows). Missing markers have weight 0. The
// Jacobian is the rig's analytic one. Not thread-safe (reuses buffers); one per thread.
class LmSolver {
public:
    // kInvalidArgument for maxIterations < 1, tolerance <= 0, or a negative smooth or huberMm.
    LmSolver(const FaceRig& rig, const LmOptions& options = {});

    // Fits one frame: measured holds markers × 3 mm in rig order, valid one flag per marker.
    // `previous` (may be null) is the smoothness prior's anchor.
    LmFrameResult solveFrame(const double* measured, const std::uint8_t* valid, const RigParameters& start,
                             const RigParameters* previous) const;

    // Fits every frame. Stages: "rest" (the error with every parameter at rest, the thesis's
    // "Initial" error) and "lm" (after the fit).
    TakeFit fit(const RigObservations& observations) const;

private:
    double cost(const double* measured, const std::uint8_t* valid, const RigParameters& k,
                const RigParameters* previous, Eigen::VectorXd& positions) const;

    const FaceRig& m_rig;
    LmOptions m_options;
    mutable Eigen::VectorXd m_positions, m_trial;
    mutable Eigen::MatrixXd m_jacobian;
};

}  // namespace prosodb::fitting
