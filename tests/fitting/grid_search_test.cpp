// tests/fitting/grid_search_test.cpp: the thesis's six-step grid search.
#include "fitting/grid_search.h"

#include <gtest/gtest.h>

#include "fitting/lm_solver.h"
#include "tests/fitting/rig_synth.h"
#include "tests/fitting/test_rig.h"

namespace prosodb::fitting {
namespace {

RigObservations renderOne(const FaceRig& rig, const RigParameters& k) {
    RigObservations obs;
    obs.frames = 1;
    obs.markers = rig.markerCount();
    Eigen::VectorXd p;
    rig.evaluate(k, p);
    obs.positions.assign(p.data(), p.data() + p.size());
    obs.valid.assign(rig.markerCount(), 1);
    return obs;
}

TEST(GridSearchTest, ThesisLatticesCostSevenHundredEightyEvaluations) {
    std::size_t evaluations = 0;
    for (const GridStage& s : thesisGridStages()) {
        std::size_t n = 1;
        for (const auto& v : s.values) n *= v.size();
        evaluations += n;
    }
    EXPECT_EQ(evaluations, 780u);
    EXPECT_EQ(thesisGridStages().size(), 6u);
    EXPECT_EQ(thesisGridStages()[4].parameters, (std::vector<int>{11, 17, 18}));
}

TEST(GridSearchTest, JawOnTheLatticeIsFoundExactly) {
    const FaceRig rig(testing::makeTestRig());
    RigParameters k = rig.rest();
    k[0] = 0.3;
    k[1] = 0.2;
    const TakeFit fit = fitGrid(rig, renderOne(rig, k));
    EXPECT_DOUBLE_EQ(fit.values[0][0], 0.3);
    EXPECT_DOUBLE_EQ(fit.values[0][1], 0.2);
    EXPECT_LT(fit.error(0, fit.stages - 1), 1e-9);
    EXPECT_EQ(fit.iterations, 781);
}

TEST(GridSearchTest, StageErrorsNeverRise) {
    const FaceRig rig(testing::makeTestRig());
    const auto frames = testing::renderRigFrames(rig, 10, 0.2, 0.0, 11);
    const TakeFit fit = fitGrid(rig, frames.observations);
    ASSERT_EQ(fit.stages, 7);
    EXPECT_EQ(fit.stageNames[1], "k0,k1");
    for (std::int64_t f = 0; f < fit.frames; ++f)
        for (int s = 1; s < fit.stages; ++s) EXPECT_LE(fit.error(f, s), fit.error(f, s - 1) + 1e-9);
}

TEST(GridSearchTest, LmEndsFarBelowTheGridOnTheSameFrames) {
    const FaceRig rig(testing::makeTestRig());
    const auto frames = testing::renderRigFrames(rig, 20, 0.2, 0.0, 12);
    const TakeFit grid = fitGrid(rig, frames.observations);
    const TakeFit lm = LmSolver(rig).fit(frames.observations);
    double gridError = 0, lmError = 0;
    for (std::int64_t f = 0; f < grid.frames; ++f) {
        gridError += grid.error(f, grid.stages - 1);
        lmError += lm.error(f, lm.stages - 1);
    }
    EXPECT_GT(gridError, 3 * lmError);
}

}  // namespace
}  // namespace prosodb::fitting
