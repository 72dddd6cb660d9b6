// tests/fitting/lm_solver_test.cpp: the projected LM recovers known parameters from rendered, noisy
// frames.
#include "fitting/lm_solver.h"

#include <cmath>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "schema/error.h"
#include "tests/fitting/rig_synth.h"
#include "tests/fitting/test_rig.h"

namespace prosodb::fitting {
namespace {

double meanFinalError(const TakeFit& fit) {
    double sum = 0;
    for (std::int64_t f = 0; f < fit.frames; ++f) sum += fit.error(f, fit.stages - 1);
    return sum / static_cast<double>(fit.frames);
}

TEST(LmSolverTest, RecoversEveryParameterToWithinAQuarterAboveItsCramerRaoPrecision) {
    const FaceRig rig(testing::makeTestRig());
    const auto frames = testing::renderRigFrames(rig, 240, 0.2, 0.0, 3);
    const TakeFit fit = LmSolver(rig).fit(frames.observations);
    const auto rms = testing::parameterRmsError(fit, frames.truth);
    const auto bound = testing::cramerRaoRms(rig, frames, 0.2);
    for (std::size_t j = 0; j < rms.size(); ++j)
        EXPECT_LT(rms[j], 1.25 * bound[j]) << rigParameterNames()[j];
}

TEST(LmSolverTest, ProgressIsToldBeforeEachFrameAndWhatItThrowsEndsTheFit) {
    const FaceRig rig(testing::makeTestRig());
    const auto frames = testing::renderRigFrames(rig, 10, 0.1, 0.0, 5);
    std::vector<std::int64_t> told;
    LmSolver(rig).fit(frames.observations, [&](std::int64_t done, std::int64_t total) {
        EXPECT_EQ(total, 10);
        told.push_back(done);
    });
    EXPECT_EQ(told, (std::vector<std::int64_t>{0, 1, 2, 3, 4, 5, 6, 7, 8, 9}));
    struct Stop {};
    int calls = 0;
    EXPECT_THROW(LmSolver(rig).fit(frames.observations,
                                   [&](std::int64_t done, std::int64_t) {
                                       ++calls;
                                       if (done == 3) throw Stop{};
                                   }),
                 Stop);
    EXPECT_EQ(calls, 4);
}

TEST(LmSolverTest, RecoversEveryParameterWithinTwoHundredthsAtAFiftiethOfAMillimetreNoise) {
    const FaceRig rig(testing::makeTestRig());
    const auto frames = testing::renderRigFrames(rig, 120, 0.02, 0.0, 13);
    const auto rms =
        testing::parameterRmsError(LmSolver(rig).fit(frames.observations), frames.truth);
    for (std::size_t j = 0; j < rms.size(); ++j) EXPECT_LT(rms[j], 0.02) << rigParameterNames()[j];
}

TEST(LmSolverTest, FrameErrorIsWithinTenPercentOfTheNoiseFloor) {
    const FaceRig rig(testing::makeTestRig());
    const auto frames = testing::renderRigFrames(rig, 240, 0.3, 0.0, 4);
    const TakeFit fit = LmSolver(rig).fit(frames.observations);
    const double floor = expectedResidualRms(0.3, rig.markerCount());
    EXPECT_NEAR(meanFinalError(fit) / floor, 1.0, 0.1);
}

// The test rig plus head-rigid markers (forehead, temples, bridge), outside every zone, as
// the default rig's jig and forehead markers are.
RigDefinition rigWithHeadMarkers() {
    RigDefinition rig = testing::makeTestRig();
    rig.markers.push_back({"fore", {0, 95, 2}, 0.0});
    rig.markers.push_back({"lfore", {32, 90, -8}, 0.0});
    rig.markers.push_back({"rfore", {-32, 90, -8}, 0.0});
    rig.markers.push_back({"ltemple", {62, 68, -52}, 0.0});
    rig.markers.push_back({"rtemple", {-62, 68, -52}, 0.0});
    rig.markers.push_back({"bridge", {0, 58, 8}, 0.0});
    return rig;
}

TEST(LmSolverTest, HeadPoseFitUndoesARigidMotionOfTheWholeFrame) {
    const FaceRig rig(rigWithHeadMarkers());
    for (std::size_t i = rig.markerCount() - 6; i < rig.markerCount(); ++i)
        ASSERT_TRUE(rig.isHeadRigid(i)) << i;
    auto frames = testing::renderRigFrames(rig, 4, 0.0, 0.0, 11);
    // What a jig's pose error would leave: 0.8° about a tilted axis and 1.5 mm, about the origin.
    const Eigen::Matrix3d turn =
        Eigen::AngleAxisd(0.8 * 3.141592653589793 / 180, Eigen::Vector3d(1, 2, -1).normalized())
            .toRotationMatrix();
    const Eigen::Vector3d shift(1.5, -0.5, 0.8);
    for (std::size_t s = 0; s < frames.observations.positions.size(); s += 3) {
        Eigen::Map<Eigen::Vector3d> p(frames.observations.positions.data() + s);
        p = turn * p + shift;
    }
    LmOptions options;
    EXPECT_GT(meanFinalError(LmSolver(rig, options).fit(frames.observations)), 0.3);
    options.headPose = true;
    const TakeFit fit = LmSolver(rig, options).fit(frames.observations);
    ASSERT_EQ(fit.headPoses.size(), 4u);
    // R (v − c) + c + t = turn v + shift, so t = turn c + shift − c.
    const Eigen::Vector3d translation = turn * fit.headPivot + shift - fit.headPivot;
    for (std::size_t f = 0; f < 4; ++f) {
        EXPECT_LT(fit.error(static_cast<std::int64_t>(f), 1), 1e-4) << f;
        const HeadPose& pose = fit.headPoses[f];
        ASSERT_TRUE(pose.fitted);
        EXPECT_LT((Eigen::AngleAxisd(pose.rotation.norm(), pose.rotation.normalized())
                       .toRotationMatrix() -
                   turn)
                      .norm(),
                  1e-6);
        EXPECT_LT((pose.translation - translation).norm(), 1e-4);
        for (std::size_t j = 0; j < kRigParameters; ++j)
            EXPECT_NEAR(fit.values[f][j], frames.truth[f][j], 1e-4) << j;
    }
}

TEST(LmSolverTest, HeadPoseIsHeldWhereFewerThanThreeHeadRigidMarkersAreSeen) {
    const FaceRig rig(rigWithHeadMarkers());
    auto frames = testing::renderRigFrames(rig, 2, 0.05, 0.0, 12);
    const std::size_t m = rig.markerCount();
    for (std::size_t i = 0; i < m; ++i)
        if (rig.isHeadRigid(i) && rig.markerNames()[i] != "fore" && rig.markerNames()[i] != "nose")
            frames.observations.valid[m + i] = 0;
    LmOptions options;
    options.headPose = true;
    const TakeFit fit = LmSolver(rig, options).fit(frames.observations);
    EXPECT_TRUE(fit.headPoses[0].fitted);
    EXPECT_FALSE(fit.headPoses[1].fitted);
    EXPECT_EQ(fit.headPoses[1].rotation.norm(), 0.0);
    EXPECT_EQ(fit.outcomes[1], FitOutcome::kConverged);
}

TEST(LmSolverTest, NoiseFreeFramesFitExactlyFromRest) {
    const FaceRig rig(testing::makeTestRig());
    const auto frames = testing::renderRigFrames(rig, 20, 0.0, 0.0, 5);
    LmOptions options;
    options.warmStart = false;
    const TakeFit fit = LmSolver(rig, options).fit(frames.observations);
    for (std::int64_t f = 0; f < fit.frames; ++f) {
        EXPECT_LT(fit.error(f, 1), 1e-5) << "frame " << f;
        EXPECT_EQ(fit.outcomes[static_cast<std::size_t>(f)], FitOutcome::kConverged);
    }
}

TEST(LmSolverTest, MissingMarkersAreDroppedFromTheResidual) {
    const FaceRig rig(testing::makeTestRig());
    const auto frames = testing::renderRigFrames(rig, 240, 0.2, 0.1, 6);
    const TakeFit fit = LmSolver(rig).fit(frames.observations);
    const auto rms = testing::parameterRmsError(fit, frames.truth);
    const auto bound = testing::cramerRaoRms(rig, frames, 0.2);
    for (std::size_t j = 0; j < rms.size(); ++j)
        EXPECT_LT(rms[j], 1.25 * bound[j]) << rigParameterNames()[j];
}

TEST(LmSolverTest, ParametersAtRestStayOnTheirLowerBound) {
    const FaceRig rig(testing::makeTestRig());
    const auto frames = testing::renderRigFrames(rig, 60, 0.02, 0.0, 7, {6, 15});
    const TakeFit fit = LmSolver(rig).fit(frames.observations);
    for (const RigParameters& k : fit.values) {
        EXPECT_GE(k[6], 0.0);
        EXPECT_LT(k[6], 0.03);
        EXPECT_GE(k[15], 0.0);
        EXPECT_LT(k[15], 0.03);
    }
}

TEST(LmSolverTest, HuberLossKeepsAWildMarkerFromDraggingTheFit) {
    const FaceRig rig(testing::makeTestRig());
    auto frames = testing::renderRigFrames(rig, 60, 0.1, 0.0, 8);
    auto dropped = frames;
    for (std::int64_t f = 0; f < frames.observations.frames; ++f) {
        frames.observations
            .positions[static_cast<std::size_t>(f) * rig.markerCount() * 3 + 3 * 3 + 1] += 15.0;
        dropped.observations.valid[static_cast<std::size_t>(f) * rig.markerCount() + 3] = 0;
    }
    LmOptions robust;
    robust.huberMm = 0.5;
    auto worst = [&](const LmOptions& options, const testing::RigFrames& input) {
        const auto rms =
            testing::parameterRmsError(LmSolver(rig, options).fit(input.observations), input.truth);
        return *std::max_element(rms.begin(), rms.end());
    };
    const double plain = worst({}, frames), huber = worst(robust, frames),
                 ideal = worst({}, dropped);
    EXPECT_LT(huber, 4.0 * ideal) << "plain " << plain;
    EXPECT_GT(plain, 3.0 * huber);
}

TEST(LmSolverTest, LargeSmoothnessWeightHoldsTheFitNearThePreviousFrame) {
    const FaceRig rig(testing::makeTestRig());
    const auto frames = testing::renderRigFrames(rig, 2, 0.0, 0.0, 9);
    LmOptions options;
    options.smooth = 1e8;
    const LmSolver solver(rig, options);
    const RigParameters previous = rig.rest();
    const LmFrameResult r = solver.solveFrame(frames.observations.frame(1),
                                              frames.observations.validity(1), previous, &previous);
    for (std::size_t j = 0; j < r.k.size(); ++j) EXPECT_NEAR(r.k[j], previous[j], 1e-3);
}

TEST(LmSolverTest, AFrameWithoutMarkersIsNaNWithItsOutcome) {
    const FaceRig rig(testing::makeTestRig());
    auto frames = testing::renderRigFrames(rig, 3, 0.1, 0.0, 10);
    std::fill_n(frames.observations.valid.begin() + static_cast<std::ptrdiff_t>(rig.markerCount()),
                rig.markerCount(), 0);
    const TakeFit fit = LmSolver(rig).fit(frames.observations);
    EXPECT_EQ(fit.outcomes[1], FitOutcome::kNoMarkers);
    EXPECT_TRUE(std::isnan(fit.values[1][0]));
    EXPECT_TRUE(std::isnan(fit.error(1, 1)));
    EXPECT_EQ(fit.outcomes[2], FitOutcome::kConverged);
}

TEST(LmSolverTest, BadOptionsAreRefused) {
    const FaceRig rig(testing::makeTestRig());
    LmOptions options;
    options.maxIterations = 0;
    EXPECT_THROW(LmSolver(rig, options), schema::Error);
    options = {};
    options.huberMm = -1;
    EXPECT_THROW(LmSolver(rig, options), schema::Error);
}

}  // namespace
}  // namespace prosodb::fitting
