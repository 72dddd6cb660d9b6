// tests/app/pipeline/import_mocap_test.cpp: motion capture end to end: inspect, import mocap,
// align, through the pipeline and the CLI.
#include "app/pipeline/import_mocap.h"

#include <cmath>
#include <filesystem>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "app/pipeline/align_take.h"
#include "app/pipeline/take_measures.h"
#include "db/corpus.h"
#include "db/take_store.h"
#include "db/track_store.h"
#include "importers/c3d_writer.h"
#include "importers/trc_file.h"
#include "schema/error.h"
#include "tests/support/cli_runner.h"
#include "tests/support/mocap_synth.h"
#include "tests/support/signals.h"
#include "tests/support/temp_dir.h"

namespace prosodb {
namespace {

using nlohmann::json;
using testing::runCli;

class MocapTest : public ::testing::Test {
protected:
    void SetUp() override {
        corpus = (dir / "c.prosodb").string();
        ASSERT_EQ(runCli({"init", corpus}).exitCode, 0);
        const auto wav = dir / "sing.wav";
        testing::writeAudio(wav, testing::sine(220, 16000, 16000 * 31), 16000, 1);
        const auto r = runCli({"import", "audio", corpus, wav.string()});
        ASSERT_EQ(r.exitCode, 0) << r.err;
    }
    // Writes the synthetic take as a C3D file.
    std::string syntheticC3d(const testing::SyntheticTake& s) {
        importers::C3dData d;
        d.frameRate = s.take.frameRate;
        d.frames = s.take.frames;
        d.labels = s.take.markerNames;
        d.positions = s.take.positions;
        d.valid = s.take.valid;
        const auto path = dir / "synthetic.c3d";
        importers::writeC3d(path, d);
        return path.string();
    }

    testing::TempDir dir;
    std::string corpus;
};

TEST_F(MocapTest, InspectSummarisesAC3dFileWithEventsAndAnalogChannels) {
    PROSODB_SHARED_FILE(file, "c3d/motionanalysis_walk1.c3d");
    const auto r = runCli({"inspect", file.string(), "--format", "json"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const json s = json::parse(r.out);
    EXPECT_EQ(s["kind"], "c3d");
    EXPECT_EQ(s["processor"], "intel");
    EXPECT_EQ(s["frames"], 151);
    EXPECT_EQ(s["markers"].size(), 49u);
    EXPECT_EQ(s["invalid_samples"], 1208);
    EXPECT_EQ(s["events"].size(), 8u);
    EXPECT_EQ(s["analog_channels"], 18);
    EXPECT_EQ(s["analog_rate"].get<double>(), 960.0);
}

TEST_F(MocapTest, InspectSummarisesATrcFileWithItsMissingSamplesPerMarker) {
    importers::TrcData d;
    d.dataRate = 60;
    d.markers = {"a", "b"};
    d.frames = 3;
    d.positions.assign(18, 1.0f);
    d.valid = {1, 1, 0, 1, 1, 1};
    importers::writeTrc(dir / "t.trc", d);
    const auto r = runCli({"inspect", (dir / "t.trc").string(), "--format", "json"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const json s = json::parse(r.out);
    EXPECT_EQ(s["kind"], "trc");
    EXPECT_EQ(s["frames"], 3);
    EXPECT_EQ(s["missing_per_marker"]["a"], 1);
}

TEST_F(MocapTest, ImportedTakeKeepsItsMarkersRateOffsetAndValidity) {
    PROSODB_SHARED_FILE(file, "face-mocap/naturalpoint_facial_sing.c3d");
    const auto r =
        runCli({"import", "mocap", corpus, file.string(), "--bundle", "sing", "--offset", "0.25"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    db::Corpus c = db::Corpus::open(corpus, db::OpenMode::kReadOnly);
    const auto takes = c.takes().list();
    ASSERT_EQ(takes.size(), 1u);
    const schema::MocapTake t = c.takes().get(takes[0].id);
    EXPECT_EQ(t.frames, 3000);
    EXPECT_EQ(t.markerCount(), 38u);
    EXPECT_DOUBLE_EQ(t.frameRate, 100.0);
    EXPECT_DOUBLE_EQ(t.audioOffset, 0.25);
    EXPECT_EQ(std::count(t.valid.begin(), t.valid.end(), 0), 3716);
}

TEST_F(MocapTest, DamagedFileFailsNamingTheByteAndLeavesTheCorpusUnchanged) {
    PROSODB_SHARED_FILE(file, "c3d/sample02_pc_int.c3d");
    testing::truncateCopy(file, dir / "cut.c3d", 30000);
    const auto r =
        runCli({"import", "mocap", corpus, (dir / "cut.c3d").string(), "--bundle", "sing"});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("cut.c3d: byte "), std::string::npos) << r.err;
    db::Corpus c = db::Corpus::open(corpus, db::OpenMode::kReadOnly);
    EXPECT_TRUE(c.takes().list().empty());
}

TEST_F(MocapTest, UnknownBundleIsRefused) {
    PROSODB_SHARED_FILE(file, "c3d/sample02_pc_int.c3d");
    const auto r = runCli({"import", "mocap", corpus, file.string(), "--bundle", "nope"});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("bundle nope"), std::string::npos) << r.err;
}

TEST_F(MocapTest, TrcInMetresIsStoredInMillimetres) {
    importers::TrcData d;
    d.dataRate = 60;
    d.units = std::string(1, 'm');  // Not = "m": g++ 12 -O3 warns falsely (-Wrestrict) on it.
    d.markers = {"a"};
    d.frames = 1;
    d.positions = {0.1f, 0.2f, 0.3f};
    d.valid = {1};
    importers::writeTrc(dir / "m.trc", d);
    db::Corpus c = db::Corpus::open(corpus);
    const schema::MocapTake t = pipeline::importMocap(c, dir / "m.trc", {"sing", "", 0.0, ""});
    EXPECT_NEAR(c.takes().get(t.id).positions[2], 300.0f, 1e-3f);
}

TEST_F(MocapTest, FacialSingAlignsOnItsRootMarkersAndReportsTheResidualOfEveryFrame) {
    PROSODB_SHARED_FILE(file, "face-mocap/naturalpoint_facial_sing.c3d");
    ASSERT_EQ(runCli({"import", "mocap", corpus, file.string(), "--bundle", "sing"}).exitCode, 0);
    const auto r = runCli({"align", corpus, "--take", "1", "--reference",
                           "root-1,root-2,root-3,root-4,root-5,root-6", "--fill-gaps", "10",
                           "--lowpass", "12", "--residuals", "--format", "json"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const json s = json::parse(r.out);
    ASSERT_EQ(s["residuals"].size(), 3000u);
    for (const json& f : s["residuals"]) {
        ASSERT_TRUE(f["residual_mm"].is_number()) << f.dump();
        // The root markers are not quite rigid (their distances wander by 0.3-1.8 mm SD).
        EXPECT_LT(f["residual_mm"].get<double>(), 3.0) << f.dump();
    }
    db::Corpus c = db::Corpus::open(corpus, db::OpenMode::kReadOnly);
    const schema::MocapTake derived = c.takes().get(s["take"].get<schema::RowId>());
    EXPECT_EQ(derived.sourceTakeId, std::optional<schema::RowId>(1));
    EXPECT_EQ(derived.transforms.size(), 3000u * 12u);
    EXPECT_EQ(derived.derivation, "head-aligned+gap-filled+lowpass");
    const json settings = json::parse(derived.settings);
    EXPECT_GT(settings["noise_mm"]["rms"].get<double>(), 0.0);
}

TEST_F(MocapTest, SyntheticTakeThroughC3dGivesTheNoiseOfItsRigidObjectWithinTenPercent) {
    testing::SyntheticTakeOptions o;
    o.noiseMm = 0.2;
    const auto s = testing::makeSyntheticTake(o);
    ASSERT_EQ(runCli({"import", "mocap", corpus, syntheticC3d(s), "--bundle", "sing"}).exitCode, 0);
    db::Corpus c = db::Corpus::open(corpus);
    pipeline::AlignOptions options;
    options.noiseObject = s.object;
    const pipeline::AlignResult r = pipeline::alignTake(c, 1, options);
    EXPECT_EQ(r.noiseSource, "object");
    EXPECT_NEAR(r.noise.rms, o.noiseMm, 0.1 * o.noiseMm);
    EXPECT_EQ(r.solvedFrames, o.frames);
}

TEST_F(MocapTest, MeasureOfAnAlignedTakeIsStoredAsATrackMatchingTheTruth) {
    testing::SyntheticTakeOptions o;
    o.noiseMm = 0.05;
    const auto s = testing::makeSyntheticTake(o);
    ASSERT_EQ(
        runCli({"import", "mocap", corpus, syntheticC3d(s), "--bundle", "sing", "--offset", "1.5"})
            .exitCode,
        0);
    ASSERT_EQ(runCli({"align", corpus, "--take", "1"}).exitCode, 0);
    const auto r =
        runCli({"measure", corpus, "--take", "2", "--measure", "lip_aperture=sk:F3,sk:F8"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    db::Corpus c = db::Corpus::open(corpus, db::OpenMode::kReadOnly);
    const auto track = c.tracks().find(c.takes().get(2).bundleId, "synthetic-aligned.lip_aperture");
    ASSERT_TRUE(track.has_value());
    EXPECT_DOUBLE_EQ(track->startTime, 1.5);
    ASSERT_EQ(track->values.size(), static_cast<std::size_t>(o.frames));
    const std::size_t m = s.take.markerCount();
    for (std::size_t f = 0; f < track->values.size(); f += 37) {
        double d2 = 0;
        for (std::size_t k = 0; k < 3; ++k) {
            const double e = s.headFixed[(f * m + 9) * 3 + k] - s.headFixed[(f * m + 14) * 3 + k];
            d2 += e * e;
        }
        EXPECT_NEAR(track->values[f], std::sqrt(d2), 0.3) << f;
    }
}

TEST_F(MocapTest, AlignWithoutTheDefaultJigNamesTheMissingMarkers) {
    PROSODB_SHARED_FILE(file, "c3d/sample02_pc_int.c3d");
    ASSERT_EQ(runCli({"import", "mocap", corpus, file.string(), "--bundle", "sing"}).exitCode, 0);
    const auto r = runCli({"align", corpus, "--take", "1"});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("jig1:LOH"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace prosodb
