// fitting/grid_search.h: the thesis's six-step prioritised grid search (its Appendix C), kept as
// the baseline.
#pragma once

#include <vector>

#include "fitting/face_rig.h"
#include "fitting/rig_fit.h"

namespace prosodb::fitting {

// One step of the search: the parameters searched together and each one's lattice.
struct GridStage {
    std::vector<int> parameters;
    std::vector<std::vector<double>> values;  // One lattice per parameter.
};

// The thesis's six steps and lattices: k0 ∈ {0, 0.1, …, 0.9} × k1 ∈ {−0.2, 0, 0.2};
// k3 ∈ {0, 0.2, …, 0.8} × k12 ∈ {0, 0.1, …, 0.9} × k14 ∈ {0, 0.2, …, 0.8}; then
// (k4, k5, k6), (k7, k15, k16), (k11, k17, k18) and (k8, k9, k10), each on {0, 0.2, …, 0.8}.
// JAW_SIDE (k2) and DEP_ORIS (k13) are never searched, as in the thesis. 780 evaluations.
const std::vector<GridStage>& thesisGridStages();

// Per frame, starting from all parameters 0, each stage tries every combination of its
// lattices with the earlier stages' choices fixed and keeps one only when it lowers the
// thesis's objective, the sum of marker distances (mm) over the valid markers. Stages:
// "initial" (all 0, the thesis's MoCapToVM_Error[7]) then "k0,k1" ... "k8,k9,k10"; errors are
// stored as RMS distances like lm's. Lattice values are clamped into the rig's bounds.
TakeFit fitGrid(const FaceRig& rig,
                const RigObservations& observations,
                const std::vector<GridStage>& stages = thesisGridStages(),
                const FrameProgress& progress = {});

}  // namespace prosodb::fitting
