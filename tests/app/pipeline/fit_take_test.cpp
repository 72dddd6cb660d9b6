// tests/app/pipeline/fit_take_test.cpp: the default rig file, fitting synthesised takes (lm and
// grid), calibration, and the fit/rig commands.
#include "app/pipeline/fit_take.h"

#include <cmath>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "app/analysis/fitted_rig.h"
#include "app/pipeline/rig_lookup.h"
#include "app/pipeline/rig_render.h"
#include "db/corpus.h"
#include "db/fit_store.h"
#include "db/rig_store.h"
#include "db/take_store.h"
#include "db/track_store.h"
#include "fitting/face_rig.h"
#include "fitting/head_alignment.h"
#include "fitting/noise_estimate.h"
#include "fitting/rigid_tracker.h"
#include "importers/params_csv.h"
#include "importers/rig_file.h"
#include "schema/error.h"
#include "tests/fitting/rig_synth.h"
#include "tests/fitting/rig_take_synth.h"
#include "tests/support/cli_runner.h"
#include "tests/support/signals.h"
#include "tests/support/temp_dir.h"

namespace prosodb {
namespace {

using testing::runCli;

const fitting::RigDefinition& defaultRig() {
    static const fitting::RigDefinition rig = pipeline::loadRig("default");
    return rig;
}

// The take head-aligned on the thesis jig over its rest stretch, with the jig's noise estimate.
schema::MocapTake aligned(const schema::MocapTake& take, long restFrames, double* noise = nullptr) {
    fitting::RigidTrackOptions o;
    o.neutralEnd = restFrames;
    const auto track =
        fitting::trackRigid(take, fitting::markerIndices(take, fitting::defaultHeadReference()), o);
    if (noise) *noise = fitting::estimateNoise(track).rms;
    return fitting::applyHeadTrack(take, track);
}

std::array<double, fitting::kRigParameters> rmsPerParameter(const fitting::TakeFit& fit,
                                                            const testing::RigTake& s,
                                                            long from) {
    std::array<double, fitting::kRigParameters> rms{};
    long n = 0;
    for (long f = from; f < fit.frames; ++f, ++n)
        for (std::size_t j = 0; j < rms.size(); ++j)
            rms[j] += std::pow(fit.values[static_cast<std::size_t>(f)][j] -
                                   s.truth[static_cast<std::size_t>(f)][j],
                               2);
    for (double& r : rms) r = std::sqrt(r / static_cast<double>(n));
    return rms;
}

double meanError(const fitting::TakeFit& fit, int stage) {
    double sum = 0;
    long n = 0;
    for (std::int64_t f = 0; f < fit.frames; ++f)
        if (std::isfinite(fit.error(f, stage))) sum += fit.error(f, stage), ++n;
    return sum / static_cast<double>(n);
}

TEST(RigFileTest, DefaultRigHasTheThesisSeventyFiveMarkersAndEveryParameterMovesOne) {
    const fitting::FaceRig rig(defaultRig());
    ASSERT_EQ(rig.markerCount(), 75u);
    EXPECT_EQ(rig.markerNames().front(), "jig1:LOH");
    EXPECT_EQ(rig.markerNames().back(), "sk:LLJM");
    Eigen::VectorXd rest, moved;
    rig.evaluate(rig.rest(), rest);
    for (int j = 0; j < fitting::kRigParameters; ++j) {
        fitting::RigParameters k = rig.rest();
        k[static_cast<std::size_t>(j)] = rig.upperBound(j);
        rig.evaluate(k, moved);
        EXPECT_GT((moved - rest).cwiseAbs().maxCoeff(), 0.5)
            << fitting::rigParameterNames()[static_cast<std::size_t>(j)];
    }
    EXPECT_DOUBLE_EQ(rig.lowerBound(1), -0.2);
    EXPECT_DOUBLE_EQ(rig.upperBound(1), 0.2);
}

TEST(RigFileTest, RigJsonReadsBackToTheSameModel) {
    const fitting::FaceRig a(defaultRig());
    const fitting::FaceRig b(
        analysis::rigFromJson(importers::rigToJson(defaultRig()), "round trip"));
    fitting::RigParameters k;
    for (std::size_t j = 0; j < k.size(); ++j) k[j] = 0.05 * static_cast<double>(j % 7);
    Eigen::VectorXd pa, pb;
    a.evaluate(k, pa);
    b.evaluate(k, pb);
    EXPECT_LT((pa - pb).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(RigFitTest, LmReachesTheCramerRaoPrecisionOnAHeadFixedNoisyTakeWithDropouts) {
    const fitting::FaceRig rig(defaultRig());
    testing::RigTakeOptions o;
    o.noiseMm = 0.2;
    o.maxRotationDeg = 0;
    o.maxTranslationMm = 0;
    const testing::RigTake s = testing::makeRigTake(rig, o);
    // The head is known to be still: the bound is that of the 19 parameters alone.
    pipeline::FitOptions options;
    options.headPose = false;
    const pipeline::TakeFitResult r = pipeline::fitMocapTake(s.take, defaultRig(), options);
    const auto rms = rmsPerParameter(r.fit, s, 0);
    const auto bound = testing::cramerRaoRms(
        rig, {fitting::observationsFromTake(rig, s.take), s.truth}, o.noiseMm);
    for (std::size_t j = 0; j < rms.size(); ++j)
        EXPECT_LT(rms[j], 1.3 * bound[j]) << fitting::rigParameterNames()[j];
}

// The jig alignment leaves a pose error in every frame; refitted with the parameters (the
// default), it costs them little.
TEST(RigFitTest, LmRecoversEveryParameterOfAHeadMovingTakeWithinTwoTenths) {
    const fitting::FaceRig rig(defaultRig());
    testing::RigTakeOptions o;
    o.noiseMm = 0.2;
    const testing::RigTake s = testing::makeRigTake(rig, o);
    const pipeline::TakeFitResult r =
        pipeline::fitMocapTake(aligned(s.take, o.restFrames), defaultRig(), {});
    const auto rms = rmsPerParameter(r.fit, s, 0);
    for (std::size_t j = 0; j < rms.size(); ++j)
        EXPECT_LT(rms[j], 0.2) << fitting::rigParameterNames()[j];
}

TEST(RigFitTest, LmRecoversEveryParameterWithinTwoHundredthsAtFiftiethMillimetreNoise) {
    const fitting::FaceRig rig(defaultRig());
    testing::RigTakeOptions o;
    o.frames = 240;
    o.noiseMm = 0.02;
    const testing::RigTake s = testing::makeRigTake(rig, o);
    const pipeline::TakeFitResult r =
        pipeline::fitMocapTake(aligned(s.take, o.restFrames), defaultRig(), {});
    const auto rms = rmsPerParameter(r.fit, s, 0);
    for (std::size_t j = 0; j < rms.size(); ++j)
        EXPECT_LT(rms[j], 0.02) << fitting::rigParameterNames()[j];
}

TEST(RigFitTest, LmFrameErrorIsWithinTenPercentOfTheNoiseFloor) {
    const fitting::FaceRig rig(defaultRig());
    testing::RigTakeOptions o;
    o.noiseMm = 0.3;
    o.maxRotationDeg = 0;
    o.maxTranslationMm = 0;
    const testing::RigTake s = testing::makeRigTake(rig, o);
    pipeline::FitOptions options;
    options.noiseMm = o.noiseMm;
    const pipeline::TakeFitResult r = pipeline::fitMocapTake(s.take, defaultRig(), options);
    ASSERT_TRUE(r.noiseFloorMm);
    EXPECT_NEAR(meanError(r.fit, 1) / *r.noiseFloorMm, 1.0, 0.1);
}

// A 150-frame head-moving take with 0.3 mm noise and dropouts, aligned on the jig and fitted
// with lm, the head pose refitted or not.
pipeline::TakeFitResult fitHeadMovingTake(bool headPose) {
    testing::RigTakeOptions o;
    o.frames = 150;
    o.restFrames = 30;
    o.noiseMm = 0.3;
    const testing::RigTake s = testing::makeRigTake(fitting::FaceRig(defaultRig()), o);
    pipeline::FitOptions options;
    options.noiseMm = o.noiseMm;
    options.headPose = headPose;
    return pipeline::fitMocapTake(aligned(s.take, o.restFrames), defaultRig(), options);
}

// With the head pose refitted from all 46 head-rigid markers, the mean frame error meets the
// floor of 25 unknowns per frame.
TEST(RigFitTest, LmFrameErrorOfAHeadAlignedTakeIsWithinTenPercentOfTheNoiseFloor) {
    const pipeline::TakeFitResult r = fitHeadMovingTake(true);
    ASSERT_TRUE(r.noiseFloorMm);
    EXPECT_NEAR(meanError(r.fit, 1) / *r.noiseFloorMm, 1.0, 0.1);
    EXPECT_EQ(nlohmann::json::parse(r.settingsJson)["head_pose_correction"]["frames"], 150);
}

// Taken as exact, the jig's per-frame pose error (7 markers, up to 200 mm from the chin) adds
// to every face marker: about a quarter above the floor.
TEST(RigFitTest, WithTheHeadAlignmentTakenAsExactTheJigsPoseErrorLiftsTheFrameErrorAboveTheFloor) {
    const pipeline::TakeFitResult r = fitHeadMovingTake(false);
    ASSERT_TRUE(r.noiseFloorMm);
    EXPECT_GT(meanError(r.fit, 1) / *r.noiseFloorMm, 1.15);
    EXPECT_TRUE(r.fit.headPoses.empty());
}

TEST(RigFitTest, GridEndsWellAboveLmOnTheSameTake) {
    const fitting::FaceRig rig(defaultRig());
    testing::RigTakeOptions o;
    o.frames = 90;
    o.restFrames = 10;
    const testing::RigTake s = testing::makeRigTake(rig, o);
    const schema::MocapTake take = aligned(s.take, o.restFrames);
    pipeline::FitOptions grid;
    grid.method = "grid";
    const auto g = pipeline::fitMocapTake(take, defaultRig(), grid);
    const auto l = pipeline::fitMocapTake(take, defaultRig(), {});
    EXPECT_EQ(g.fit.stages, 7);
    EXPECT_GT(meanError(g.fit, 6), 3 * meanError(l.fit, 1));
}

TEST(RigFitTest, CalibrationByLandmarkRolesRemovesAMisplacedRigsOffset) {
    const fitting::FaceRig truth(defaultRig());
    testing::RigTakeOptions o;
    o.frames = 120;
    o.noiseMm = 0.1;
    const testing::RigTake s = testing::makeRigTake(truth, o);
    const schema::MocapTake take = aligned(s.take, o.restFrames);
    fitting::RigDefinition wrong = defaultRig();
    std::mt19937 random(3);
    std::normal_distribution<double> offset(0.0, 2.0);
    for (auto& v : wrong.markers)
        v.rest = fitting::toVec3(fitting::toEigen(v.rest) +
                                 Eigen::Vector3d(offset(random), offset(random), offset(random)));
    pipeline::FitOptions plain;
    plain.noiseMm = 0.1;
    pipeline::FitOptions calibrated = plain;
    calibrated.calibrate = true;
    calibrated.calibrateEnd = o.restFrames;
    calibrated.landmarks = {{"nose_tip", "sk:NOSE"},
                            {"nose_bridge", "sk:BRDG"},
                            {"mouth_left", "sk:LMTH"},
                            {"mouth_right", "sk:RMTH"},
                            {"chin", "sk:CHIN"}};
    const auto before = pipeline::fitMocapTake(take, wrong, plain);
    const auto after = pipeline::fitMocapTake(take, wrong, calibrated);
    ASSERT_TRUE(after.noiseFloorMm);
    double neutralBefore = 0, neutralAfter = 0;
    for (long f = 0; f < o.restFrames; ++f) {
        neutralBefore += before.fit.error(f, 1) / static_cast<double>(o.restFrames);
        neutralAfter += after.fit.error(f, 1) / static_cast<double>(o.restFrames);
    }
    EXPECT_GT(neutralBefore, 5 * *after.noiseFloorMm);
    EXPECT_LT(neutralAfter, 1.25 * *after.noiseFloorMm);
    EXPECT_LT(meanError(after.fit, 1), meanError(before.fit, 1) / 3);
}

class RigCliTest : public ::testing::Test {
protected:
    testing::TempDir dir;

    // A corpus with the take imported (take 1) and head-aligned on the jig over the take's
    // first 30 frames (take 2); its path.
    std::string alignedCorpus(const schema::MocapTake& take) {
        const std::string corpus = (dir / "c.prosodb").string();
        EXPECT_EQ(runCli({"init", corpus}).exitCode, 0);
        testing::writeAudio(dir / "talk.wav", testing::sine(200, 16000, 16000 * 3), 16000, 1);
        EXPECT_EQ(runCli({"import", "audio", corpus, (dir / "talk.wav").string()}).exitCode, 0);
        pipeline::writeMocapFile(dir / "take.c3d", take);
        EXPECT_EQ(
            runCli({"import", "mocap", corpus, (dir / "take.c3d").string(), "--bundle", "talk"})
                .exitCode,
            0);
        const auto a = runCli({"align", corpus, "--take", "1", "--neutral-end", "30"});
        EXPECT_EQ(a.exitCode, 0) << a.err;
        return corpus;
    }
};

TEST_F(RigCliTest, RenderedParametersFitBackThroughTheFileCommand) {
    const auto params = dir / "params.csv";
    {
        std::ofstream out(params);
        out << "time,OPEN_JAW,ORB_ORIS,L_ZYG\n";
        for (int f = 0; f < 24; ++f)
            out << f / 120.0 << "," << 0.01 * f << "," << 0.3 << "," << 0.5 - 0.01 * f << "\n";
    }
    const auto c3d = dir / "render.c3d";
    const auto r = runCli({"rig", "render", "--params", params.string(), "-o", c3d.string()});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto fitted = dir / "fitted.csv";
    const auto f =
        runCli({"fit", "--mocap", c3d.string(), "-o", fitted.string(), "--format", "json"});
    ASSERT_EQ(f.exitCode, 0) << f.err;
    const schema::ParamTrajectory back = importers::readParamsCsv(fitted);
    ASSERT_EQ(back.values.size(), 24u);
    for (int row = 0; row < 24; ++row) {
        EXPECT_NEAR(back.values[static_cast<std::size_t>(row)][0], 0.01 * row, 1e-3);
        EXPECT_NEAR(back.values[static_cast<std::size_t>(row)][3], 0.3, 1e-3);
        EXPECT_NEAR(back.values[static_cast<std::size_t>(row)][8], 0.5 - 0.01 * row, 1e-3);
    }
    EXPECT_NEAR(back.times[23], 23 / 120.0, 1e-6);
}

TEST_F(RigCliTest, FitOfAStoredTakeStoresTheFitAndParameterTracks) {
    testing::RigTakeOptions o;
    o.frames = 240;
    const testing::RigTake s = testing::makeRigTake(fitting::FaceRig(defaultRig()), o);
    const std::string corpus = alignedCorpus(s.take);
    const auto f = runCli({"fit", corpus, "--take", "2", "--smooth", "1", "--format", "json"});
    ASSERT_EQ(f.exitCode, 0) << f.err;
    const auto summary = nlohmann::json::parse(f.out);
    EXPECT_EQ(summary["frames"], 240);
    db::Corpus c = db::Corpus::open(corpus, db::OpenMode::kReadOnly);
    const auto fits = c.fits().list();
    ASSERT_EQ(fits.size(), 1u);
    const schema::Fit fit = c.fits().get(fits[0].id);
    EXPECT_EQ(fit.method, "lm");
    EXPECT_EQ(fit.stages, 2);
    EXPECT_TRUE(fit.noiseFloor.has_value());
    const auto track = c.tracks().find(c.takes().get(2).bundleId, "param:OPEN_JAW");
    ASSERT_TRUE(track.has_value());
    EXPECT_EQ(track->values.size(), 240u);
    EXPECT_NEAR(track->values[200], s.truth[200][0], 0.05);
}

// The stored head poses move the measured markers into the rig's frame, so that the fitted
// rig meets them with the fit's own per-frame errors (what the face view and the viseme
// evaluation compare against).
TEST_F(RigCliTest, AStoredFitsObservationsMeetItsRigWithTheFitsOwnErrors) {
    testing::RigTakeOptions o;
    o.frames = 120;
    o.restFrames = 30;
    const std::string corpus =
        alignedCorpus(testing::makeRigTake(fitting::FaceRig(defaultRig()), o).take);
    ASSERT_EQ(runCli({"fit", corpus, "--take", "2"}).exitCode, 0);
    db::Corpus c = db::Corpus::open(corpus, db::OpenMode::kReadOnly);
    const schema::Fit fit = c.fits().get(c.fits().list().at(0).id);
    const auto poses = c.tracks().find(c.takes().get(2).bundleId, schema::kHeadPoseTrack);
    ASSERT_TRUE(poses.has_value());
    EXPECT_EQ(poses->columns, 6);
    const analysis::FittedRig fitted = analysis::loadFittedRig(c, fit.rigId);
    const fitting::RigObservations observations =
        analysis::fitObservations(c, fitted.rig, 2, fit.settings, fit.id);
    Eigen::VectorXd p;
    double worst = 0;
    for (std::int64_t f = 0; f < fit.frames; ++f) {
        fitting::RigParameters k;
        std::copy_n(fit.values.begin() + f * fitting::kRigParameters, fitting::kRigParameters,
                    k.begin());
        fitted.rig.evaluate(k, p);
        const double e = fitting::frameRmsError(p, observations.frame(f), observations.validity(f),
                                                fitted.rig.markerCount());
        worst =
            std::max(worst, std::abs(e - fit.errors[static_cast<std::size_t>(f * fit.stages + 1)]));
    }
    EXPECT_LT(worst, 1e-6);
}

TEST_F(RigCliTest, FitWithoutATakeOrFileIsBadUsage) {
    const auto r = runCli({"fit"});
    EXPECT_EQ(r.exitCode, 2) << r.err;
}

TEST_F(RigCliTest, RenderOfUnevenTimesIsRefusedNamingTheRow) {
    const auto params = dir / "uneven.csv";
    std::ofstream(params) << "time,OPEN_JAW\n0,0\n0.01,0.1\n0.05,0.2\n";
    const auto r =
        runCli({"rig", "render", "--params", params.string(), "-o", (dir / "x.trc").string()});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("row 2"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace prosodb
