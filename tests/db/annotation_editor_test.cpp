// tests/db/annotation_editor_test.cpp: validated edits, their log, undo and redo across restarts.
#include "db/annotation_editor.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "db/edit_log.h"
#include "db/hierarchy_store.h"
#include "tests/db/corpus_fixture.h"
#include "tests/support/annotation_generator.h"

namespace prosodb::db {
namespace {

// thesisAnnotation(100): Phonetic items 59..100, each 100 samples long (dur 100) starting at
// (id - 59) * 101, back to back; each Phoneme (ITEM) dominates one of them.
constexpr std::int64_t kFirstPhone = 59;

class AnnotationEditorTest : public CorpusFixture {
protected:
    void SetUp() override {
        CorpusFixture::SetUp();
        corpus->hierarchy().writeAnnotation(bundleId, testing::thesisAnnotation(100));
    }

    schema::Item item(const std::string& level, std::int64_t localId) {
        for (const auto& i : corpus->hierarchy().items(bundleId, level)) {
            if (i.localId == localId) return i;
        }
        ADD_FAILURE() << "no item " << localId;
        return {};
    }

    AnnotationEditor editor() { return AnnotationEditor(*corpus, "tester"); }
};

TEST_F(AnnotationEditorTest, MovingAnEndBoundaryMovesTheContiguousNeighboursStartWithIt) {
    editor().moveBoundary(bundleId, "Phonetic", kFirstPhone, BoundarySide::kEnd, 150);
    const schema::Item left = item("Phonetic", kFirstPhone);
    const schema::Item right = item("Phonetic", kFirstPhone + 1);
    EXPECT_EQ(*left.sampleStart, 0);
    EXPECT_EQ(*left.sampleDur, 149);  // Last sample 149, just before the boundary.
    EXPECT_EQ(*right.sampleStart, 150);
    EXPECT_EQ(*right.sampleStart + *right.sampleDur, 201);  // Its end stays.
}

TEST_F(AnnotationEditorTest, ItemLevelTimesFollowAMovedBoundary) {
    const auto parents = corpus->hierarchy().ancestors(bundleId, kFirstPhone, "Phoneme");
    ASSERT_EQ(parents.size(), 1u);
    editor().moveBoundary(bundleId, "Phonetic", kFirstPhone, BoundarySide::kStart, 30);
    EXPECT_EQ(item("Phoneme", parents[0]).derivedStart, 30);
}

TEST_F(AnnotationEditorTest, ABoundaryThatWouldCrossTheNeighboursEndIsRefusedAndChangesNothing) {
    EXPECT_EQ(errorKindOf([&] { editor().moveBoundary(bundleId, "Phonetic", kFirstPhone, BoundarySide::kEnd, 250); }),
              schema::ErrorKind::kInvalidArgument);
    EXPECT_EQ(*item("Phonetic", kFirstPhone).sampleDur, 100);
    EXPECT_EQ(*item("Phonetic", kFirstPhone + 1).sampleStart, 101);
    EXPECT_TRUE(corpus->editLog().entries().empty());
}

TEST_F(AnnotationEditorTest, ABoundaryThatWouldEmptyASegmentIsRefused) {
    EXPECT_EQ(errorKindOf([&] { editor().moveBoundary(bundleId, "Phonetic", kFirstPhone, BoundarySide::kEnd, 1); }),
              schema::ErrorKind::kInvalidArgument);
}

TEST_F(AnnotationEditorTest, ABoundaryOutsideTheAudioIsRefused) {
    const std::int64_t last = 100;
    EXPECT_EQ(errorKindOf([&] { editor().moveBoundary(bundleId, "Phonetic", last, BoundarySide::kEnd, 58089 + 10); }),
              schema::ErrorKind::kInvalidArgument);
    EXPECT_EQ(*item("Phonetic", last).sampleDur, 100);
}

TEST_F(AnnotationEditorTest, BoundariesMoveOnlyOnSegmentLevels) {
    EXPECT_EQ(errorKindOf([&] { editor().moveBoundary(bundleId, "Word", 3, BoundarySide::kEnd, 100); }),
              schema::ErrorKind::kInvalidArgument);
}

TEST_F(AnnotationEditorTest, AnUnknownItemIsNotFound) {
    EXPECT_EQ(errorKindOf([&] { editor().moveBoundary(bundleId, "Phonetic", 9999, BoundarySide::kEnd, 100); }),
              schema::ErrorKind::kNotFound);
}

TEST_F(AnnotationEditorTest, SettingALabelChangesItAndLogsWhoDidIt) {
    editor().setLabel(bundleId, "Phonetic", kFirstPhone, "", "x");
    EXPECT_EQ(*item("Phonetic", kFirstPhone).label("Phonetic"), "x");
    const auto log = corpus->editLog().entries();
    ASSERT_EQ(log.size(), 1u);
    EXPECT_EQ(log[0].operation, "set-label");
    EXPECT_EQ(log[0].user, "tester");
    EXPECT_FALSE(log[0].time.empty());
}

TEST_F(AnnotationEditorTest, UndoRestoresTheBoundaryAndRedoMovesItAgain) {
    editor().moveBoundary(bundleId, "Phonetic", kFirstPhone, BoundarySide::kEnd, 150);
    ASSERT_TRUE(editor().undo());
    EXPECT_EQ(*item("Phonetic", kFirstPhone).sampleDur, 100);
    EXPECT_EQ(*item("Phonetic", kFirstPhone + 1).sampleStart, 101);
    ASSERT_TRUE(editor().redo());
    EXPECT_EQ(*item("Phonetic", kFirstPhone + 1).sampleStart, 150);
    EXPECT_FALSE(editor().redo());
}

TEST_F(AnnotationEditorTest, UndoAndRedoSurviveReopeningTheCorpus) {
    editor().moveBoundary(bundleId, "Phonetic", kFirstPhone, BoundarySide::kEnd, 150);
    editor().setLabel(bundleId, "Phonetic", kFirstPhone, "", "x");
    corpus.reset();
    corpus.emplace(Corpus::open(dir / "c.prosodb"));
    ASSERT_TRUE(editor().undo());
    ASSERT_TRUE(editor().undo());
    EXPECT_FALSE(editor().undo());
    EXPECT_EQ(*item("Phonetic", kFirstPhone).label("Phonetic"), "Ph0");
    EXPECT_EQ(*item("Phonetic", kFirstPhone).sampleDur, 100);
    corpus.reset();
    corpus.emplace(Corpus::open(dir / "c.prosodb"));
    ASSERT_TRUE(editor().redo());
    EXPECT_EQ(*item("Phonetic", kFirstPhone).sampleDur, 149);
    EXPECT_EQ(*item("Phonetic", kFirstPhone).label("Phonetic"), "Ph0");
}

TEST_F(AnnotationEditorTest, ANewEditDiscardsTheUndoneOnes) {
    editor().moveBoundary(bundleId, "Phonetic", kFirstPhone, BoundarySide::kEnd, 150);
    editor().undo();
    editor().setLabel(bundleId, "Phonetic", kFirstPhone, "", "x");
    EXPECT_FALSE(editor().redo());
    EXPECT_EQ(corpus->editLog().entries().size(), 1u);
}

TEST_F(AnnotationEditorTest, UndoIsRefusedWhenTheItemsChangedSinceTheEdit) {
    editor().moveBoundary(bundleId, "Phonetic", kFirstPhone, BoundarySide::kEnd, 150);
    corpus->hierarchy().writeAnnotation(bundleId, testing::thesisAnnotation(100));  // A re-import.
    EXPECT_EQ(errorKindOf([&] { editor().undo(); }), schema::ErrorKind::kConflict);
    EXPECT_FALSE(corpus->editLog().entries()[0].undone);
}

TEST_F(AnnotationEditorTest, AnEmptyUserIsRefused) {
    EXPECT_EQ(errorKindOf([&] { AnnotationEditor(*corpus, ""); }), schema::ErrorKind::kInvalidArgument);
}

}  // namespace
}  // namespace prosodb::db
