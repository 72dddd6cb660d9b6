// tests/db/annotation_editor_test.cpp: validated edits, their log, undo and redo across restarts.
#include "db/annotation_editor.h"

#include <algorithm>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "db/edit_log.h"
#include "db/hierarchy_store.h"
#include "tests/db/corpus_fixture.h"
#include "tests/support/annotation_generator.h"

namespace prosodb::db {
namespace {

// thesisAnnotation(100): Phonetic items 59..100, each 100 samples long (dur 100) starting at
// (id - 59) * 101, back to back; each Phoneme (ITEM) dominates one of them (Phoneme 17 dominates
// Phonetic 59), and Syllable 8 dominates Phonetic 64..67 (samples 505..908).
constexpr std::int64_t kFirstPhone = 59;
constexpr std::int64_t kLastPhone = 100;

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

    bool exists(const std::string& level, std::int64_t localId) {
        const auto items = corpus->hierarchy().items(bundleId, level);
        return std::any_of(items.begin(), items.end(),
                           [&](const auto& i) { return i.localId == localId; });
    }

    // A Tone EVENT level below Syllable, as in ae.
    void addToneLevel() {
        corpus->hierarchy().addLevel({"Tone", schema::LevelType::kEvent, {{"Tone", {}, {}}}});
        corpus->hierarchy().addLinkDef({"Syllable", "Tone", schema::LinkType::kOneToMany});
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
    EXPECT_EQ(errorKindOf([&] {
                  editor().moveBoundary(bundleId, "Phonetic", kFirstPhone, BoundarySide::kEnd, 250);
              }),
              schema::ErrorKind::kInvalidArgument);
    EXPECT_EQ(*item("Phonetic", kFirstPhone).sampleDur, 100);
    EXPECT_EQ(*item("Phonetic", kFirstPhone + 1).sampleStart, 101);
    EXPECT_TRUE(corpus->editLog().entries().empty());
}

TEST_F(AnnotationEditorTest, ABoundaryThatWouldEmptyASegmentIsRefused) {
    EXPECT_EQ(errorKindOf([&] {
                  editor().moveBoundary(bundleId, "Phonetic", kFirstPhone, BoundarySide::kEnd, 1);
              }),
              schema::ErrorKind::kInvalidArgument);
}

TEST_F(AnnotationEditorTest, ABoundaryOutsideTheAudioIsRefused) {
    const std::int64_t last = 100;
    EXPECT_EQ(errorKindOf([&] {
                  editor().moveBoundary(bundleId, "Phonetic", last, BoundarySide::kEnd, 58089 + 10);
              }),
              schema::ErrorKind::kInvalidArgument);
    EXPECT_EQ(*item("Phonetic", last).sampleDur, 100);
}

TEST_F(AnnotationEditorTest, BoundariesMoveOnlyOnSegmentLevels) {
    EXPECT_EQ(
        errorKindOf([&] { editor().moveBoundary(bundleId, "Word", 3, BoundarySide::kEnd, 100); }),
        schema::ErrorKind::kInvalidArgument);
}

TEST_F(AnnotationEditorTest, AnUnknownItemIsNotFound) {
    EXPECT_EQ(errorKindOf([&] {
                  editor().moveBoundary(bundleId, "Phonetic", 9999, BoundarySide::kEnd, 100);
              }),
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

TEST_F(AnnotationEditorTest, MovingABoundaryClearsTheAlignersConfidenceAndUndoRestoresIt) {
    schema::Annotation a = testing::thesisAnnotation(100);
    for (schema::Item& i : a.items) {
        if (i.level == "Phonetic") i.confidence = 0.25;
    }
    corpus->hierarchy().writeAnnotation(bundleId, a);
    ASSERT_EQ(item("Phonetic", kFirstPhone + 1).confidence, 0.25);
    editor().moveBoundary(bundleId, "Phonetic", kFirstPhone, BoundarySide::kEnd, 150);
    EXPECT_FALSE(item("Phonetic", kFirstPhone + 1).confidence.has_value());
    EXPECT_EQ(item("Phonetic", kFirstPhone).confidence, 0.25);  // Its start did not move.
    ASSERT_TRUE(editor().undo());
    EXPECT_EQ(item("Phonetic", kFirstPhone + 1).confidence, 0.25);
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

TEST_F(AnnotationEditorTest, SplittingASegmentMakesANewItemAfterItUnderTheSameParent) {
    const NewItem added = editor().splitSegment(bundleId, "Phonetic", kFirstPhone, 40, "x");
    EXPECT_EQ(added.localId, kLastPhone + 1);
    EXPECT_EQ(*item("Phonetic", kFirstPhone).sampleDur, 39);  // Samples 0..39.
    const schema::Item right = item("Phonetic", added.localId);
    EXPECT_EQ(*right.sampleStart, 40);
    EXPECT_EQ(*right.sampleDur, 60);  // Ends at sample 100, where the split item did.
    EXPECT_EQ(*right.label("Phonetic"), "x");
    EXPECT_EQ(right.seqIdx, 1);
    EXPECT_EQ(corpus->hierarchy().ancestors(bundleId, added.localId, "Phoneme"),
              std::vector<std::int64_t>{17});
    EXPECT_EQ(item("Phoneme", 17).derivedEnd, 100);
    EXPECT_EQ(corpus->editLog().entries().back().operation, "split");
}

TEST_F(AnnotationEditorTest, ASplitLeavingAPartOfOneSampleIsRefusedAndChangesNothing) {
    EXPECT_EQ(
        errorKindOf([&] { editor().splitSegment(bundleId, "Phonetic", kFirstPhone, 100, "x"); }),
        schema::ErrorKind::kInvalidArgument);
    EXPECT_FALSE(exists("Phonetic", kLastPhone + 1));
    EXPECT_EQ(*item("Phonetic", kFirstPhone).sampleDur, 100);
    EXPECT_TRUE(corpus->editLog().entries().empty());
}

TEST_F(AnnotationEditorTest, UndoOfASplitRemovesTheNewItemAndRedoAfterReopeningRestoresIt) {
    const NewItem added = editor().splitSegment(bundleId, "Phonetic", kFirstPhone, 40, "x");
    ASSERT_TRUE(editor().undo());
    EXPECT_FALSE(exists("Phonetic", added.localId));
    EXPECT_EQ(*item("Phonetic", kFirstPhone).sampleDur, 100);
    corpus.reset();
    corpus.emplace(Corpus::open(dir / "c.prosodb"));
    ASSERT_TRUE(editor().redo());
    EXPECT_EQ(*item("Phonetic", added.localId).sampleStart, 40);
    EXPECT_EQ(corpus->hierarchy().ancestors(bundleId, added.localId, "Phoneme"),
              std::vector<std::int64_t>{17});
}

TEST_F(AnnotationEditorTest, MergingDeletesTheBoundaryAndTheMergedItemKeepsBothParents) {
    editor().mergeSegments(bundleId, "Phonetic", kFirstPhone);
    EXPECT_FALSE(exists("Phonetic", kFirstPhone + 1));
    const schema::Item merged = item("Phonetic", kFirstPhone);
    EXPECT_EQ(*merged.sampleStart, 0);
    EXPECT_EQ(*merged.sampleDur, 201);  // To the end of item 60, sample 201.
    EXPECT_EQ(*merged.label("Phonetic"), "Ph0Ph1");
    EXPECT_EQ(corpus->hierarchy().ancestors(bundleId, kFirstPhone, "Phoneme"),
              (std::vector<std::int64_t>{17, 18}));
    EXPECT_EQ(item("Phoneme", 18).derivedStart, 0);
}

TEST_F(AnnotationEditorTest, MergingTheLastSegmentIsRefusedForWantOfANextOne) {
    EXPECT_EQ(errorKindOf([&] { editor().mergeSegments(bundleId, "Phonetic", kLastPhone); }),
              schema::ErrorKind::kInvalidArgument);
}

TEST_F(AnnotationEditorTest, MergingSegmentsOfDifferentParentsOnAOneToManyLinkIsRefused) {
    corpus->hierarchy().writeAnnotation(bundleId, {});
    schema::HierarchyDef def;
    def.levels = {{"Word", schema::LevelType::kItem, {{"Word", {}, {}}}},
                  {"Phone", schema::LevelType::kSegment, {{"Phone", {}, {}}}}};
    def.links = {{"Word", "Phone", schema::LinkType::kOneToMany}};
    corpus->hierarchy().setDefinitions(def);
    schema::Annotation a;
    a.items = {{0, 1, "Word", 0, {}, {}, {}, {}, {}, {{"Word", "a"}}, {}},
               {0, 2, "Word", 1, {}, {}, {}, {}, {}, {{"Word", "b"}}, {}},
               {0, 3, "Phone", 0, 0, 99, {}, {}, {}, {{"Phone", "x"}}, {}},
               {0, 4, "Phone", 1, 100, 99, {}, {}, {}, {{"Phone", "y"}}, {}}};
    a.links = {{1, 3, ""}, {2, 4, ""}};
    corpus->hierarchy().writeAnnotation(bundleId, a);
    EXPECT_EQ(errorKindOf([&] { editor().mergeSegments(bundleId, "Phone", 3); }),
              schema::ErrorKind::kInvalidArgument);
    EXPECT_TRUE(exists("Phone", 4));
}

TEST_F(AnnotationEditorTest, UndoOfAMergeRestoresBothSegmentsAndTheirLinks) {
    editor().mergeSegments(bundleId, "Phonetic", kFirstPhone, std::string("m"));
    ASSERT_TRUE(editor().undo());
    EXPECT_EQ(*item("Phonetic", kFirstPhone).sampleDur, 100);
    EXPECT_EQ(*item("Phonetic", kFirstPhone).label("Phonetic"), "Ph0");
    EXPECT_EQ(*item("Phonetic", kFirstPhone + 1).sampleStart, 101);
    EXPECT_EQ(item("Phonetic", kFirstPhone + 1).seqIdx, 1);
    EXPECT_EQ(corpus->hierarchy().ancestors(bundleId, kFirstPhone, "Phoneme"),
              std::vector<std::int64_t>{17});
    EXPECT_EQ(corpus->hierarchy().ancestors(bundleId, kFirstPhone + 1, "Phoneme"),
              std::vector<std::int64_t>{18});
}

TEST_F(AnnotationEditorTest, AnAddedEventIsLinkedToTheSyllableThatHoldsItsTime) {
    addToneLevel();
    const NewItem added = editor().addEvent(bundleId, "Tone", 600, "H*");
    EXPECT_EQ(*item("Tone", added.localId).samplePoint, 600);
    EXPECT_EQ(corpus->hierarchy().ancestors(bundleId, added.localId, "Syllable"),
              std::vector<std::int64_t>{8});
}

TEST_F(AnnotationEditorTest, AnEventOutsideTheAudioIsRefused) {
    addToneLevel();
    EXPECT_EQ(errorKindOf([&] { editor().addEvent(bundleId, "Tone", 58089 + 5, "H*"); }),
              schema::ErrorKind::kInvalidArgument);
    EXPECT_TRUE(corpus->hierarchy().items(bundleId, "Tone").empty());
}

TEST_F(AnnotationEditorTest, ADeletedEventComesBackWithItsLinkOnUndo) {
    addToneLevel();
    const NewItem added = editor().addEvent(bundleId, "Tone", 600, "H*");
    editor().deleteEvent(bundleId, "Tone", added.localId);
    EXPECT_FALSE(exists("Tone", added.localId));
    ASSERT_TRUE(editor().undo());
    EXPECT_EQ(*item("Tone", added.localId).label("Tone"), "H*");
    EXPECT_EQ(corpus->hierarchy().ancestors(bundleId, added.localId, "Syllable"),
              std::vector<std::int64_t>{8});
}

TEST_F(AnnotationEditorTest, EventsAreAddedOnlyOnEventLevels) {
    EXPECT_EQ(errorKindOf([&] { editor().addEvent(bundleId, "Phonetic", 600, "x"); }),
              schema::ErrorKind::kInvalidArgument);
}

TEST_F(AnnotationEditorTest, TheLogDescribesEachEditItemByItem) {
    editor().moveBoundary(bundleId, "Phonetic", kFirstPhone, BoundarySide::kEnd, 150);
    const NewItem added = editor().splitSegment(bundleId, "Phonetic", kFirstPhone + 2, 250, "x");
    editor().mergeSegments(bundleId, "Phonetic", kFirstPhone + 2);
    const auto log = corpus->editLog().entries();
    ASSERT_EQ(log.size(), 3u);
    EXPECT_EQ(describeEdit(log[0]),
              "Phonetic 59: dur 100 -> 149; Phonetic 60: start 101 -> 150, dur 100 -> 51");
    EXPECT_EQ(
        describeEdit(log[1]),
        fmt::format("Phonetic 61: dur 100 -> 47; added Phonetic {} at 250+52 'x'", added.localId));
    EXPECT_EQ(describeEdit(log[2]),
              fmt::format("Phonetic 61: dur 47 -> 100, label 'Ph2' -> 'Ph2x'; deleted "
                          "Phonetic {} 'x'",
                          added.localId));
}

TEST_F(AnnotationEditorTest, AnEmptyUserIsRefused) {
    EXPECT_EQ(errorKindOf([&] { AnnotationEditor(*corpus, ""); }),
              schema::ErrorKind::kInvalidArgument);
}

}  // namespace
}  // namespace prosodb::db
