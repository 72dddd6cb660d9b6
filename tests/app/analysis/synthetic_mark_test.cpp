// tests/app/analysis/synthetic_mark_test.cpp: the synthetic mark from import through align and fit,
// found up a derived take's sources, and the curves that read motion capture.
#include "app/analysis/synthetic_mark.h"

#include <memory>

#include <gtest/gtest.h>

#include "app/pipeline/align_take.h"
#include "app/pipeline/fit_take.h"
#include "app/pipeline/import_audio.h"
#include "app/pipeline/import_mocap.h"
#include "app/pipeline/rig_lookup.h"
#include "app/pipeline/synth_mocap.h"
#include "db/fit_store.h"
#include "db/take_store.h"
#include "db/track_store.h"
#include "fitting/coarticulation.h"
#include "fitting/face_rig.h"
#include "tests/support/signals.h"
#include "tests/support/temp_dir.h"

namespace prosodb::pipeline {
namespace {

// Two 0.9 s bundles, built once: "synth" with a take imported from prosodb synth-mocap's C3D,
// its head-aligned take and an lm fit of that; "capture" with the same frames written without
// the synthesiser's note (as a capture system writes them) and its head-aligned take.
class SyntheticMarkTest : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        dir = new testing::TempDir;
        path = new std::filesystem::path(*dir / "s.prosodb");
        db::Corpus c = db::Corpus::create(*path);
        std::vector<std::filesystem::path> wavs;
        for (const char* name : {"synth", "capture"}) {
            wavs.push_back(*dir / (std::string(name) + ".wav"));
            testing::writeAudio(wavs.back(), testing::sine(200, 16000, 16000 * 9 / 10), 16000, 1);
        }
        importAudio(c, wavs, AudioImportOptions{});
        const fitting::FaceRig rig(loadRig("default"));
        const fitting::Coarticulation model(loadVisemeTargets("default"));
        SynthMocapOptions options;
        options.frameRate = 30.0;  // Keeps the fit short.
        SynthMocap synth = synthesiseMocap(
            rig, model, {{"", 0.0, 0.3}, {"B", 0.3, 0.38}, {"AA", 0.38, 0.58, 1}, {"", 0.58, 0.9}},
            options);
        note = new std::string(synth.description);
        writeSyntheticC3d(*dir / "synth.c3d", synth);
        synth.description.clear();
        writeSyntheticC3d(*dir / "capture.c3d", synth);
        AlignOptions align;
        align.neutralEnd = synth.neutralFrames;
        align.noiseObject = synth.objectMarkers;
        for (const char* bundle : {"synth", "capture"}) {
            MocapImportOptions import;
            import.bundle = bundle;
            const schema::MocapTake raw =
                importMocap(c, *dir / (std::string(bundle) + ".c3d"), import);
            const schema::MocapTake aligned = alignTake(c, raw.id, align).take;
            (std::string(bundle) == "synth" ? ids.synthRaw : ids.captureRaw) = raw.id;
            (std::string(bundle) == "synth" ? ids.synthAligned : ids.captureAligned) = aligned.id;
            (std::string(bundle) == "synth" ? ids.synthBundle : ids.captureBundle) = raw.bundleId;
        }
        ids.fit = fitStoredTake(c, ids.synthAligned, "default", FitOptions{}).fit.id;
    }
    static void TearDownTestSuite() {
        delete note;
        delete path;
        delete dir;
    }

    struct Ids {
        schema::RowId synthBundle = 0, synthRaw = 0, synthAligned = 0, captureBundle = 0,
                      captureRaw = 0, captureAligned = 0, fit = 0;
    };
    static testing::TempDir* dir;
    static std::filesystem::path* path;
    static std::string* note;
    static Ids ids;
};

testing::TempDir* SyntheticMarkTest::dir = nullptr;
std::filesystem::path* SyntheticMarkTest::path = nullptr;
std::string* SyntheticMarkTest::note = nullptr;
SyntheticMarkTest::Ids SyntheticMarkTest::ids;

TEST_F(SyntheticMarkTest, AnImportedSynthesisedTakeIsMarkedWithItsNoteAndACapturedOneIsNot) {
    db::Corpus c = db::Corpus::open(*path, db::OpenMode::kReadOnly);
    EXPECT_EQ(analysis::settingsSyntheticNote(c.takes().get(ids.synthRaw).settings), *note);
    EXPECT_EQ(note->rfind(analysis::kSyntheticMark, 0), 0u);
    EXPECT_FALSE(analysis::settingsSyntheticNote(c.takes().get(ids.captureRaw).settings));
}

TEST_F(SyntheticMarkTest, TheHeadAlignedTakeOfASynthesisedTakeKeepsTheMarkInItsOwnSettings) {
    db::Corpus c = db::Corpus::open(*path, db::OpenMode::kReadOnly);
    const schema::MocapTake aligned = c.takes().get(ids.synthAligned);
    EXPECT_EQ(analysis::settingsSyntheticNote(aligned.settings), *note);
    EXPECT_TRUE(takeNoise(aligned));  // The alignment's own settings are still there.
    EXPECT_FALSE(analysis::settingsSyntheticNote(c.takes().get(ids.captureAligned).settings));
}

TEST_F(SyntheticMarkTest, TheFitOfAnAlignedSynthesisedTakeAndItsParameterTracksAreMarked) {
    db::Corpus c = db::Corpus::open(*path, db::OpenMode::kReadOnly);
    EXPECT_EQ(analysis::settingsSyntheticNote(c.fits().get(ids.fit).settings), *note);
    const std::optional<schema::Track> jaw = c.tracks().find(ids.synthBundle, "param:OPEN_JAW");
    ASSERT_TRUE(jaw);
    EXPECT_EQ(analysis::settingsSyntheticNote(jaw->settings), *note);
}

TEST_F(SyntheticMarkTest, ADerivedTakeStoredWithoutTheMarkFindsItUpItsSources) {
    db::Corpus c = db::Corpus::open(*path);
    // As align stored derived takes before it kept the mark: a chain of two without it.
    schema::MocapTake first = c.takes().get(ids.synthAligned);
    first.name = "unmarked";
    first.sourceTakeId = ids.synthRaw;
    first.settings = "{}";
    first.id = c.takes().add(first);
    schema::MocapTake second = first;
    second.name = "unmarked-again";
    second.sourceTakeId = first.id;
    second.id = c.takes().add(second);
    EXPECT_EQ(analysis::takeSyntheticNote(c, second.id), *note);
    EXPECT_EQ(analysis::bundleSyntheticNote(c, ids.synthBundle), *note);
    c.takes().remove(first.id);
}

TEST_F(SyntheticMarkTest, ACapturedTakeAndWhatIsAlignedFromItAreNotSynthetic) {
    db::Corpus c = db::Corpus::open(*path, db::OpenMode::kReadOnly);
    EXPECT_FALSE(analysis::takeSyntheticNote(c, ids.captureRaw));
    EXPECT_FALSE(analysis::takeSyntheticNote(c, ids.captureAligned));
    EXPECT_FALSE(analysis::bundleSyntheticNote(c, ids.captureBundle));
    EXPECT_FALSE(analysis::takeSyntheticNote(c, 9999));
}

TEST(SyntheticMarkNamesTest, CurvesAndMeasuresOfMotionCaptureAreToldFromAcousticOnes) {
    for (const char* name :
         {"param:OPEN_JAW", "param:OPEN_JAW:mid", "marker:sk:MUL:y", "fit:error_mm", "jaw",
          "jaw_opening:peak", "lip_aperture@aligned", "chin:mean"})
        EXPECT_TRUE(analysis::readsMotionCapture(name, {"chin"})) << name;
    for (const char* name : {"f0", "f0:mean", "intensity:peak", "fm:1", "duration"})
        EXPECT_FALSE(analysis::readsMotionCapture(name, {"chin"})) << name;
}

TEST(SyntheticMarkNamesTest, TheNoteIsAddedToSettingsAndReadBack) {
    EXPECT_EQ(analysis::settingsSyntheticNote(
                  analysis::withSyntheticNote(R"({"method":"lm"})", "SYNTHETIC: x")),
              "SYNTHETIC: x");
    EXPECT_EQ(analysis::withSyntheticNote(R"({"method":"lm"})", std::nullopt),
              R"({"method":"lm"})");
    EXPECT_EQ(
        analysis::settingsSyntheticNote(analysis::withSyntheticNote("not json", "SYNTHETIC: y")),
        "SYNTHETIC: y");
    EXPECT_FALSE(analysis::settingsSyntheticNote(R"({"synthetic":true})"));
    EXPECT_FALSE(analysis::settingsSyntheticNote("[]"));
}

}  // namespace
}  // namespace prosodb::pipeline
