// tests/studio/results_follow_edits_test.cpp: the results table after boundary edits, offscreen,
// on a private copy of the ae corpus: moved boundaries, derived ITEM times, a split, and undo.
#include <atomic>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "app/studio/main_window.h"
#include "app/studio/models/result_table_model.h"
#include "app/studio/panels/results_panel.h"
#include "app/studio/views/boundary_editor.h"
#include "app/studio/views/signal_view.h"
#include "tests/studio/qt_app.h"

namespace prosodb::studio {
namespace {

namespace fs = std::filesystem;

// From msajc003_annot.json: Phonetic 147 "V", the first phone, spans samples 3749..5138, 148 "m"
// follows at 5139; the Word whose Text is "amongst" starts with 147. 20 kHz.
constexpr std::int64_t kFollowV = 147;
constexpr std::int64_t kFollowM = 148;
constexpr std::int64_t kFollowVEnd = 5139;  // The first sample after V.
constexpr std::int64_t kFollowVStart = 3749;

class ResultsFollowEditsTest : public ::testing::Test {
protected:
    void SetUp() override {
        testing::ensureQtApp();
        const fs::path& ae = testing::aeCorpus();
        if (ae.empty()) GTEST_SKIP() << "needs ../shared/data/emu-ae/ae_emuDB, which is not there";
        // Beside the shared corpus, so that its relative media paths still reach the audio.
        static std::atomic<int> counter{0};
        corpus = ae.parent_path() / ("follow-" + std::to_string(++counter) + ".prosodb");
        fs::copy_file(ae, corpus, fs::copy_options::overwrite_existing);
        window = std::make_unique<MainWindow>();
        ASSERT_TRUE(window->openCorpus(corpus, false)) << window->errorMessage().toStdString();
        ASSERT_TRUE(window->openBundleByName("msajc003"));
    }

    void TearDown() override {
        window.reset();
        if (corpus.empty()) return;
        for (const char* suffix : {"", "-wal", "-shm"}) fs::remove(corpus.string() + suffix);
    }

    BoundaryEditor* editor() const { return window->signalView()->editor(); }
    ResultsPanel* results() const { return window->results(); }

    // The visible row of msajc003 whose chain starts with item `localId`; -1 when none.
    int rowOf(std::int64_t localId) const {
        for (int r = 0; r < results()->visibleRows(); ++r) {
            const auto& row = results()->visibleRow(r);
            if (row.bundle == "msajc003" && row.startItemId == localId) return r;
        }
        return -1;
    }
    int rowsOfBundle(const std::string& bundle) const {
        int n = 0;
        for (int r = 0; r < results()->visibleRows(); ++r)
            n += results()->visibleRow(r).bundle == bundle;
        return n;
    }
    // The boundary between V and m.
    static Boundary vEnd() {
        return {QStringLiteral("Phonetic"), schema::LevelType::kSegment, kFollowVEnd, kFollowV,
                kFollowM};
    }

    fs::path corpus;
    std::unique_ptr<MainWindow> window;
};

TEST_F(ResultsFollowEditsTest, AMovedBoundaryGivesTheHitsRowItsNewEndAndUndoRestoresIt) {
    ASSERT_GT(window->runQuery("Phonetic == V"), 0);
    const int r = rowOf(kFollowV);
    ASSERT_GE(r, 0);
    const auto before = results()->visibleRow(r);
    const int all = results()->visibleRows();
    results()->view()->selectRow(r);

    ASSERT_TRUE(editor()->moveBoundary(vEnd(), kFollowVEnd + 61));
    ASSERT_EQ(rowOf(kFollowV), r);  // Unsorted: the row stays where it was.
    const auto& moved = results()->visibleRow(r);
    ASSERT_TRUE(moved.sampleEnd && moved.endMs);
    EXPECT_EQ(*moved.sampleEnd, *before.sampleEnd + 61);
    EXPECT_NEAR(*moved.endMs, *before.endMs + 61 / 20.0, 1e-9);  // 61 samples at 20 kHz, in ms
    EXPECT_EQ(moved.startMs, before.startMs);
    EXPECT_EQ(results()->visibleRows(), all);
    EXPECT_TRUE(results()->view()->selectionModel()->isRowSelected(r, {}));

    ASSERT_TRUE(editor()->undo());
    EXPECT_EQ(results()->visibleRow(r).sampleEnd, before.sampleEnd);
    EXPECT_EQ(results()->visibleRow(r).endMs, before.endMs);
    ASSERT_TRUE(editor()->redo());
    EXPECT_EQ(*results()->visibleRow(r).sampleEnd, *before.sampleEnd + 61);
}

TEST_F(ResultsFollowEditsTest, ItemLevelRowsFollowTheirDerivedTimes) {
    ASSERT_EQ(window->runQuery("Text == amongst"), 1);
    const auto before = results()->visibleRow(0);
    const Boundary vStart{QStringLiteral("Phonetic"), schema::LevelType::kSegment, kFollowVStart,
                          std::nullopt, kFollowV};
    ASSERT_TRUE(editor()->moveBoundary(vStart, kFollowVStart + 100));
    ASSERT_TRUE(results()->visibleRow(0).startMs && before.startMs);
    EXPECT_NEAR(*results()->visibleRow(0).startMs, *before.startMs + 5.0, 1e-9);  // 100 samples
    EXPECT_EQ(results()->visibleRow(0).endMs, before.endMs);
}

TEST_F(ResultsFollowEditsTest, ASortedTableReordersByTheNewEnd) {
    ASSERT_GT(window->runQuery("Phonetic =~ .*"), 2);
    results()->sortByColumn(2, Qt::DescendingOrder);  // end
    const int r = rowOf(kFollowV);
    ASSERT_GE(r, 0);
    ASSERT_TRUE(editor()->moveBoundary(vEnd(), kFollowVEnd + 200));
    for (int k = 1; k < results()->visibleRows(); ++k) {
        ASSERT_GE(results()->visibleRow(k - 1).endMs.value_or(-1),
                  results()->visibleRow(k).endMs.value_or(-1))
            << "row " << k;
    }
    EXPECT_EQ(*results()->visibleRow(rowOf(kFollowV)).sampleEnd, kFollowVEnd + 199);
}

TEST_F(ResultsFollowEditsTest, ASplitAddsTheNewHitAndUndoRemovesIt) {
    ASSERT_GT(window->runQuery("Phonetic == V"), 0);
    const int ownRows = rowsOfBundle("msajc003");
    const int otherRows = results()->visibleRows() - ownRows;
    ASSERT_TRUE(editor()->addBoundary(QStringLiteral("Phonetic"), 4500, QStringLiteral("V")));
    EXPECT_EQ(rowsOfBundle("msajc003"), ownRows + 1);
    EXPECT_EQ(results()->visibleRows() - rowsOfBundle("msajc003"), otherRows);
    ASSERT_TRUE(editor()->undo());
    EXPECT_EQ(rowsOfBundle("msajc003"), ownRows);
    ASSERT_GE(rowOf(kFollowV), 0);
    EXPECT_EQ(*results()->visibleRow(rowOf(kFollowV)).sampleEnd, kFollowVEnd - 1);
}

}  // namespace
}  // namespace prosodb::studio
