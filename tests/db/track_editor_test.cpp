// tests/db/track_editor_test.cpp: track corrections as versions beside the original, logged,
// undone and redone, and refused without a trace.
#include "db/track_editor.h"

#include <cmath>

#include <gtest/gtest.h>

#include "db/annotation_editor.h"
#include "db/edit_log.h"
#include "db/track_store.h"
#include "tests/db/corpus_fixture.h"

namespace prosodb::db {
namespace {

using schema::ErrorKind;

class TrackEditorTest : public CorpusFixture {
protected:
    void SetUp() override {
        CorpusFixture::SetUp();
        schema::Track f0;
        f0.bundleId = bundleId;
        f0.name = "f0";
        f0.startTime = 0.005;
        f0.frameRate = 100;
        f0.unit = "Hz";
        f0.algorithm = "praat-ac";
        for (int k = 0; k < 100; ++k) f0.values.push_back(100.0 + k);
        corpus->tracks().put(f0);
        schema::Track fm;
        fm.bundleId = bundleId;
        fm.name = "fm";
        fm.startTime = 0.0125;
        fm.frameRate = 160;
        fm.columns = 4;
        fm.unit = "Hz";
        fm.algorithm = "praat-burg";
        for (int k = 0; k < 50; ++k) fm.values.insert(fm.values.end(), {500, 1500, 2500, 3500});
        corpus->tracks().put(fm);
    }

    std::vector<double> f0Values(std::int64_t version) {
        return corpus->tracks().find(bundleId, "f0", version)->values;
    }

    TrackEditor editor() { return TrackEditor(*corpus, "tester"); }
    AnnotationEditor undoer() { return AnnotationEditor(*corpus, "tester"); }
};

TEST_F(TrackEditorTest, DeletedF0FramesBecomeZeroInANewVersionAndTheOriginalStays) {
    // Frames 51..62 lie at 0.515..0.625 s.
    const TrackEdit e = editor().deleteFrames(bundleId, "f0", 0.512, 0.633);
    EXPECT_EQ(e.version, 1);
    EXPECT_EQ(e.firstFrame, 51);
    EXPECT_EQ(e.lastFrame, 62);
    const auto current = corpus->tracks().find(bundleId, "f0");
    EXPECT_EQ(current->version, 1);
    for (int k = 0; k < 100; ++k)
        EXPECT_EQ(current->values[k], k >= 51 && k <= 62 ? 0.0 : 100.0 + k) << "frame " << k;
    EXPECT_EQ(f0Values(0)[55], 155.0);
    EXPECT_EQ(corpus->tracks().find(bundleId, "f0", 0)->version, 0);
}

TEST_F(TrackEditorTest, DeletingOneFormantColumnLeavesTheOthersAndWritesNaN) {
    editor().deleteFrames(bundleId, "fm", 0.1, 0.2, 2);
    const auto fm = corpus->tracks().find(bundleId, "fm");
    // Frames 14..30 of 160 Hz from 0.0125 s lie in 0.1..0.2 s (both ends included).
    for (int k = 0; k < 50; ++k) {
        EXPECT_EQ(fm->values[k * 4 + 1], 1500.0);
        EXPECT_EQ(std::isnan(fm->values[k * 4 + 2]), k >= 14 && k <= 30) << "frame " << k;
    }
}

TEST_F(TrackEditorTest, SetValueMovesTheNearestFrame) {
    const TrackEdit e = editor().setValue(bundleId, "f0", 0.307, 77.5);
    EXPECT_EQ(e.firstFrame, 30);
    EXPECT_EQ(f0Values(1)[30], 77.5);
    EXPECT_EQ(f0Values(1)[31], 131.0);
}

TEST_F(TrackEditorTest, TheLogDescribesTrackEditsReadably) {
    editor().deleteFrames(bundleId, "f0", 0.512, 0.633);
    editor().setValue(bundleId, "fm", 0.2625, 2380, 2);
    const auto log = corpus->editLog().entries();
    ASSERT_EQ(log.size(), 2u);
    EXPECT_EQ(log[0].operation, "track-delete-frames");
    EXPECT_EQ(describeEdit(log[0]), "f0 of 0000/msajc003: 12 frames 0.515–0.625 s deleted");
    EXPECT_EQ(describeEdit(log[1]), "fm:2 of 0000/msajc003: frame 40 at 0.263 s 2500 -> 2380");
}

TEST_F(TrackEditorTest, UndoRestoresThePreviousVersionAndRedoTheCorrection) {
    editor().deleteFrames(bundleId, "f0", 0.1, 0.2);
    editor().setValue(bundleId, "f0", 0.505, 300);
    EXPECT_EQ(corpus->tracks().find(bundleId, "f0")->version, 2);
    ASSERT_TRUE(undoer().undo().has_value());
    EXPECT_EQ(corpus->tracks().find(bundleId, "f0")->version, 1);
    ASSERT_TRUE(undoer().undo().has_value());
    EXPECT_EQ(corpus->tracks().find(bundleId, "f0")->values, f0Values(0));
    EXPECT_FALSE(corpus->tracks().hasCorrections(bundleId, "f0"));
    ASSERT_TRUE(undoer().redo().has_value());
    EXPECT_EQ(corpus->tracks().find(bundleId, "f0")->version, 1);
    EXPECT_EQ(corpus->tracks().find(bundleId, "f0")->values[15], 0.0);
    EXPECT_TRUE(corpus->tracks().hasCorrections(bundleId, "f0"));
}

TEST_F(TrackEditorTest, ANewEditAfterUndoDiscardsTheUndoneVersion) {
    editor().deleteFrames(bundleId, "f0", 0.1, 0.2);
    undoer().undo();
    const TrackEdit e = editor().setValue(bundleId, "f0", 0.505, 300);
    EXPECT_EQ(e.version, 1);
    EXPECT_EQ(corpus->tracks().versions(bundleId, "f0").size(), 1u);
    EXPECT_EQ(f0Values(1)[15], 115.0);
    EXPECT_EQ(f0Values(1)[50], 300.0);
}

TEST_F(TrackEditorTest, UndoOfAReplacedTrackIsAConflictAndChangesNothing) {
    editor().deleteFrames(bundleId, "f0", 0.1, 0.2);
    schema::Track fresh = *corpus->tracks().find(bundleId, "f0", 0);
    corpus->tracks().put(fresh);
    EXPECT_EQ(errorKindOf([&] { undoer().undo(); }), ErrorKind::kConflict);
    EXPECT_FALSE(corpus->editLog().entries()[0].undone);
}

TEST_F(TrackEditorTest, ReplacingATrackDropsItsVersionsAndRedoOfThemIsAConflict) {
    editor().deleteFrames(bundleId, "f0", 0.1, 0.2);
    undoer().undo();
    corpus->tracks().put(*corpus->tracks().find(bundleId, "f0", 0));
    EXPECT_TRUE(corpus->tracks().versions(bundleId, "f0").empty());
    EXPECT_EQ(errorKindOf([&] { undoer().redo(); }), ErrorKind::kConflict);
    EXPECT_EQ(corpus->tracks().find(bundleId, "f0")->version, 0);
}

TEST_F(TrackEditorTest, RefusalsNameTheProblemAndLeaveTheCorpusUnchanged) {
    EXPECT_EQ(errorKindOf([&] { editor().deleteFrames(bundleId, "nope", 0, 1); }),
              ErrorKind::kNotFound);
    EXPECT_EQ(errorKindOf([&] { editor().deleteFrames(bundleId, "f0", 2.0, 3.0); }),
              ErrorKind::kInvalidArgument);
    EXPECT_EQ(errorKindOf([&] { editor().deleteFrames(bundleId, "f0", 0.5, 0.4); }),
              ErrorKind::kInvalidArgument);
    EXPECT_EQ(errorKindOf([&] { editor().deleteFrames(bundleId, "fm", 0.1, 0.2, 4); }),
              ErrorKind::kInvalidArgument);
    EXPECT_EQ(errorKindOf([&] { editor().setValue(bundleId, "f0", 1.5, 100); }),
              ErrorKind::kInvalidArgument);
    EXPECT_EQ(errorKindOf([&] { editor().setValue(bundleId, "f0", 0.5, 0); }),
              ErrorKind::kInvalidArgument);
    try {
        editor().deleteFrames(bundleId, "f0", 2.0, 3.0);
    } catch (const schema::Error& e) {
        EXPECT_NE(std::string(e.what()).find("0000/msajc003: track f0"), std::string::npos)
            << e.what();
        EXPECT_NE(std::string(e.what()).find("0.005–0.995 s"), std::string::npos) << e.what();
    }
    EXPECT_TRUE(corpus->editLog().entries().empty());
    EXPECT_TRUE(corpus->tracks().versions(bundleId, "f0").empty());
}

TEST_F(TrackEditorTest, ListingsShowTheCurrentVersion) {
    editor().deleteFrames(bundleId, "fm", 0.1, 0.2);
    const auto tracks = corpus->tracks().list(bundleId);
    ASSERT_EQ(tracks.size(), 2u);
    EXPECT_EQ(tracks[0].name, "f0");
    EXPECT_EQ(tracks[0].version, 0);
    EXPECT_EQ(tracks[1].version, 1);
}

}  // namespace
}  // namespace prosodb::db
