// tests/fitting/rig_calibration_test.cpp: calibration to a neutral stretch removes a mis-placed
// rig's offset error.
#include "fitting/rig_calibration.h"

#include <random>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "fitting/lm_solver.h"
#include "schema/error.h"
#include "tests/fitting/rig_synth.h"
#include "tests/fitting/test_rig.h"

namespace prosodb::fitting {
namespace {

// A take of the test rig's markers in a capture frame (rotated 20° and shifted), the first
// 30 frames at rest, the others moving; noise 0.1 mm.
schema::MocapTake captureTake(const FaceRig& rig, const Eigen::Isometry3d& rigToCapture) {
    const auto frames = testing::renderRigFrames(rig, 90, 0.1, 0.0, 21);
    schema::MocapTake take;
    take.name = "capture";
    take.frames = 90;
    take.markerNames = rig.markerNames();
    const std::size_t m = rig.markerCount();
    take.positions.resize(90 * m * 3);
    take.valid.assign(90 * m, 1);
    Eigen::VectorXd rest;
    rig.evaluate(rig.rest(), rest);
    std::mt19937 random(5);
    std::normal_distribution<double> gauss(0.0, 0.1);
    for (std::size_t f = 0; f < 90; ++f)
        for (std::size_t i = 0; i < m; ++i) {
            Eigen::Vector3d p =
                f < 30
                    ? Eigen::Vector3d(rest.segment<3>(static_cast<Eigen::Index>(3 * i)) +
                                      Eigen::Vector3d(gauss(random), gauss(random), gauss(random)))
                    : Eigen::Vector3d(Eigen::Map<const Eigen::Vector3d>(
                          frames.observations.frame(static_cast<std::int64_t>(f)) + 3 * i));
            p = rigToCapture * p;
            for (std::size_t a = 0; a < 3; ++a)
                take.positions[(f * m + i) * 3 + a] =
                    static_cast<float>(p[static_cast<Eigen::Index>(a)]);
        }
    return take;
}

Eigen::Isometry3d somePose() {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.rotate(Eigen::AngleAxisd(0.35, Eigen::Vector3d(0.2, 1, 0.1).normalized()));
    pose.pretranslate(Eigen::Vector3d(40, -12, 300));
    return pose;
}

TEST(RigCalibrationTest, LandmarksRegisterTheCaptureToTheRigFrameWithinTheNoise) {
    const RigDefinition d = testing::makeTestRig();
    const FaceRig rig(d);
    const schema::MocapTake take = captureTake(rig, somePose());
    CalibrationOptions options;
    options.end = 30;
    options.landmarks = {{"nose_tip", "nose"},
                         {"chin", "chin"},
                         {"mouth_left", "m0_0"},
                         {"mouth_right", "m0_6"},
                         {"lcheek", "lcheek"}};
    const RigCalibration c = calibrateRig(d, take, options);
    EXPECT_EQ(c.landmarkCount, 5u);
    EXPECT_LT(c.landmarkRmsMm, 0.2);
    EXPECT_LT((c.rotation - somePose().rotation().transpose()).norm(), 0.01);
}

TEST(RigCalibrationTest, CalibrationRemovesAMisplacedRigsOffsetError) {
    RigDefinition misplaced = testing::makeTestRig();
    const FaceRig truthRig(misplaced);
    const schema::MocapTake take = captureTake(truthRig, Eigen::Isometry3d::Identity());
    std::mt19937 random(9);
    std::normal_distribution<double> offset(0.0, 2.0);
    for (VirtualMarker& v : misplaced.markers)
        v.rest = toVec3(toEigen(v.rest) +
                        Eigen::Vector3d(offset(random), offset(random), offset(random)));
    const FaceRig wrong(misplaced);
    const TakeFit before = LmSolver(wrong).fit(observationsFromTake(wrong, take));

    CalibrationOptions options;
    options.end = 30;
    const RigCalibration c = calibrateRig(misplaced, take, options);
    const FaceRig calibrated(c.rig);
    const TakeFit after =
        LmSolver(calibrated).fit(observationsFromTake(calibrated, takeInRigFrame(take, c)));
    const double floor = expectedResidualRms(0.1, calibrated.markerCount());
    double sumBefore = 0, sumAfter = 0;
    for (std::int64_t f = 0; f < 30; ++f) {
        sumBefore += before.error(f, 1);
        sumAfter += after.error(f, 1);
    }
    EXPECT_GT(sumBefore / 30, 5 * floor);
    EXPECT_LT(sumAfter / 30, 1.3 * floor);
}

TEST(RigCalibrationTest, FewerThanThreeLandmarksAreRefused) {
    const RigDefinition d = testing::makeTestRig();
    const schema::MocapTake take = captureTake(FaceRig(d), Eigen::Isometry3d::Identity());
    CalibrationOptions options;
    options.end = 30;
    options.landmarks = {{"nose_tip", "nose"}, {"chin", "chin"}};
    EXPECT_THROW(calibrateRig(d, take, options), schema::Error);
}

TEST(RigCalibrationTest, AnUnknownRoleOrCaptureMarkerIsNamed) {
    const RigDefinition d = testing::makeTestRig();
    const schema::MocapTake take = captureTake(FaceRig(d), Eigen::Isometry3d::Identity());
    CalibrationOptions options;
    options.landmarks = {{"ear_lobe", "nose"}, {"chin", "chin"}, {"lcheek", "lcheek"}};
    try {
        calibrateRig(d, take, options);
        FAIL() << "no error";
    } catch (const schema::Error& e) {
        EXPECT_NE(std::string(e.what()).find("ear_lobe"), std::string::npos);
    }
    options.landmarks = {{"nose_tip", "nose"}, {"chin", "nowhere"}, {"lcheek", "lcheek"}};
    EXPECT_THROW(calibrateRig(d, take, options), schema::Error);
}

TEST(RigCalibrationTest, AnEmptyNeutralStretchIsRefused) {
    const RigDefinition d = testing::makeTestRig();
    const schema::MocapTake take = captureTake(FaceRig(d), Eigen::Isometry3d::Identity());
    CalibrationOptions options;
    options.start = 95;
    EXPECT_THROW(calibrateRig(d, take, options), schema::Error);
}

}  // namespace
}  // namespace prosodb::fitting
