// tests/fitting/rig_fit_test.cpp: the noise floor a perfect fit leaves, per frame and over a fit.
#include "fitting/rig_fit.h"

#include <cmath>

#include <gtest/gtest.h>

#include "schema/error.h"

namespace prosodb::fitting {
namespace {

TEST(NoiseFloorTest, ExpectedResidualIsSigmaTimesRootThreeTimesTheFreeShareOfTheCoordinates) {
    // 75 markers, 19 parameters: 225 coordinates of which 206 stay in the residual.
    EXPECT_NEAR(expectedResidualRms(0.2, 75), 0.2 * std::sqrt(3.0 * 206.0 / 225.0), 1e-12);
    EXPECT_NEAR(expectedResidualRms(0.2, 75, 25), 0.2 * std::sqrt(3.0 * 200.0 / 225.0), 1e-12);
    EXPECT_EQ(expectedResidualRms(0.2, 6), 0.0);
}

TEST(NoiseFloorTest, FitFloorAveragesFramesWithTheirOwnMarkersAndUnknownsAndSkipsEmptyFrames) {
    RigObservations obs;
    obs.frames = 3;
    obs.markers = 40;
    obs.positions.assign(3 * 40 * 3, 0.0);
    obs.valid.assign(3 * 40, 1);
    for (std::size_t i = 0; i < 10; ++i) obs.valid[40 + i] = 0;  // Frame 1 sees 30 markers.
    std::fill_n(obs.valid.begin() + 80, 40, 0);                  // Frame 2 sees none.
    TakeFit fit;
    fit.frames = 3;
    fit.outcomes = {FitOutcome::kConverged, FitOutcome::kConverged, FitOutcome::kNoMarkers};
    fit.headPoses.resize(3);
    fit.headPoses[0].fitted = true;
    const double expected =
        (expectedResidualRms(0.3, 40, 25) + expectedResidualRms(0.3, 30, 19)) / 2;
    EXPECT_NEAR(fitNoiseFloor(fit, obs, 0.3), expected, 1e-12);
    fit.headPoses.clear();
    EXPECT_NEAR(fitNoiseFloor(fit, obs, 0.3),
                (expectedResidualRms(0.3, 40) + expectedResidualRms(0.3, 30)) / 2, 1e-12);
    fit.outcomes.assign(3, FitOutcome::kNoMarkers);
    EXPECT_TRUE(std::isnan(fitNoiseFloor(fit, obs, 0.3)));
}

TEST(RemoveHeadPosesTest, EachFramesMarkersAreMovedByTheInverseOfItsPose) {
    RigObservations obs;
    obs.frames = 2;
    obs.markers = 2;
    // In the rig: (10, 0, 0) and (0, 0, 20). The pose turns 90° about z through the pivot
    // (0, 0, 10) and shifts by (1, 2, 3): R v = (−y, x, z).
    const Eigen::Vector3d pivot(0, 0, 10), shift(1, 2, 3);
    // (10, 0, 0) − pivot = (10, 0, −10) → (0, 10, −10) → (1, 12, 3); (0, 0, 20) → (1, 2, 23).
    obs.positions = {1, 12, 3, 1, 2, 23, 1, 12, 3, 1, 2, 23};
    obs.valid.assign(4, 1);
    std::vector<HeadPose> poses(2);
    poses[0].rotation = Eigen::Vector3d(0, 0, 3.141592653589793 / 2);
    poses[0].translation = shift;
    poses[0].fitted = true;
    const std::vector<double> second(obs.positions.begin() + 6, obs.positions.end());
    removeHeadPoses(obs, poses, pivot);
    EXPECT_NEAR(obs.positions[0], 10, 1e-12);
    EXPECT_NEAR(obs.positions[1], 0, 1e-12);
    EXPECT_NEAR(obs.positions[2], 0, 1e-12);
    EXPECT_NEAR(obs.positions[3], 0, 1e-12);
    EXPECT_NEAR(obs.positions[5], 20, 1e-12);
    EXPECT_EQ(std::vector<double>(obs.positions.begin() + 6, obs.positions.end()),
              second);  // Not fitted: unmoved.
    poses.pop_back();
    EXPECT_THROW(removeHeadPoses(obs, poses, pivot), schema::Error);
}

}  // namespace
}  // namespace prosodb::fitting
