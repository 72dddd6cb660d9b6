// tests/studio/panels/bundle_notes_panel_test.cpp: the Bundle notes dock and the corpus browser's
// annotator and status filters, offscreen, on a private copy of the ae corpus.
#include "app/studio/panels/bundle_notes_panel.h"

#include <QAbstractItemModel>
#include <QTreeView>
#include <atomic>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "app/studio/main_window.h"
#include "app/studio/models/corpus_tree_model.h"
#include "app/studio/models/time_axis.h"
#include "app/studio/panels/corpus_browser.h"
#include "app/studio/views/signal_view.h"
#include "db/bundle_list_store.h"
#include "db/corpus.h"
#include "db/session_store.h"
#include "tests/studio/qt_app.h"

namespace prosodb::studio {
namespace {

namespace fs = std::filesystem;

// The bundle names the browser shows under `parent`, depth first.
QStringList shownBundles(const QAbstractItemModel& model, const QModelIndex& parent = {}) {
    QStringList out;
    for (int r = 0; r < model.rowCount(parent); ++r) {
        const QModelIndex index = model.index(r, 0, parent);
        if (index.data(CorpusTreeModel::kKindRole).toInt() ==
            static_cast<int>(CorpusNodeKind::kBundle))
            out << index.data().toString();
        out << shownBundles(model, index);
    }
    return out;
}

class BundleNotesPanelTest : public ::testing::Test {
protected:
    void SetUp() override {
        testing::ensureQtApp();
        corpus = testing::aeCorpusCopy("notes");
        if (corpus.empty())
            GTEST_SKIP() << "needs ../shared/data/emu-ae/ae_emuDB, which is not there";
        window = std::make_unique<MainWindow>();
        window->resize(1400, 900);
        window->show();
        ASSERT_TRUE(window->openCorpus(corpus, false)) << window->errorMessage().toStdString();
        ASSERT_TRUE(window->openBundleByName(QStringLiteral("msajc003")));
        notes = window->bundleNotes();
        notes->show();
    }

    void TearDown() override {
        window.reset();
        testing::removeCorpusCopy(corpus);
    }

    QStringList shown() const { return shownBundles(*window->browser()->view()->model()); }

    fs::path corpus;
    std::unique_ptr<MainWindow> window;
    BundleNotesPanel* notes = nullptr;
};

TEST_F(BundleNotesPanelTest, TheOpenBundlesAssignmentShowsInTheBrowserAndItsFilter) {
    ASSERT_NE(notes->bundle(), 0);
    ASSERT_TRUE(notes->assign(QStringLiteral("anna")));
    EXPECT_EQ(shown().size(), 7);
    ASSERT_TRUE(window->browser()->setAnnotatorFilter(QStringLiteral("anna")));
    EXPECT_EQ(shown(), QStringList{QStringLiteral("msajc003")});
    ASSERT_TRUE(window->browser()->setAnnotatorFilter(QString()));  // Nobody's.
    EXPECT_EQ(shown().size(), 6);
    EXPECT_FALSE(shown().contains(QStringLiteral("msajc003")));
    EXPECT_FALSE(window->browser()->setAnnotatorFilter(QStringLiteral("ben")));
    window->browser()->setAnnotatorFilter(std::nullopt);
    EXPECT_EQ(shown().size(), 7);
}

TEST_F(BundleNotesPanelTest, StatusFilterShowsTheBundlesOfThatStatus) {
    ASSERT_TRUE(notes->setStatus(schema::BundleStatus::kFinished));
    window->browser()->setStatusFilter(schema::BundleStatus::kFinished);
    EXPECT_EQ(shown(), QStringList{QStringLiteral("msajc003")});
    window->browser()->setStatusFilter(schema::BundleStatus::kTodo);
    EXPECT_EQ(shown().size(), 6);
    window->browser()->setFilter(QStringLiteral("010"));
    EXPECT_EQ(shown(), QStringList{QStringLiteral("msajc010")});
}

TEST_F(BundleNotesPanelTest, CommentsAreStoredAtOnceWithTheCursorsPlaceAndRemoved) {
    window->signalView()->axis()->setSelection(TimeSpan{1.25, 1.5});
    ASSERT_TRUE(notes->addComment(QStringLiteral("creaky here"), true));
    ASSERT_TRUE(notes->addComment(QStringLiteral("check the last word")));
    EXPECT_EQ(notes->commentCount(), 2);
    {
        db::Corpus c = db::Corpus::open(corpus, db::OpenMode::kReadOnly);
        const auto comments = c.bundleLists().comments(notes->bundle());
        ASSERT_EQ(comments.size(), 2u);
        EXPECT_EQ(comments[0].text, "creaky here");
        EXPECT_EQ(comments[0].positionSeconds, 1.25);
        EXPECT_FALSE(comments[1].positionSeconds.has_value());
    }
    const QModelIndex row = window->browser()
                                ->model()
                                ->bundleIndex(notes->bundle())
                                .siblingAtColumn(CorpusTreeModel::kStatusColumn);
    EXPECT_TRUE(row.data().toString().contains(QStringLiteral("2 comments")))
        << row.data().toString().toStdString();
    ASSERT_TRUE(notes->removeComment(0));
    EXPECT_EQ(notes->commentCount(), 1);
}

TEST_F(BundleNotesPanelTest, AnEmptyCommentIsRefusedWithTheStoresReason) {
    EXPECT_FALSE(notes->addComment(QStringLiteral("  ")));
    EXPECT_TRUE(notes->message().contains(QStringLiteral("empty")))
        << notes->message().toStdString();
    EXPECT_EQ(notes->commentCount(), 0);
    EXPECT_FALSE(notes->removeComment(0));
}

}  // namespace
}  // namespace prosodb::studio
