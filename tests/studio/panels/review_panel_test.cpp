// tests/studio/panels/review_panel_test.cpp: the Review dock, offscreen, on a private copy of the
// ae corpus with aligner confidences given to three Phonetic boundaries: their order, the
// bundle filter, choosing one (its bundle shown around it, the audio loaded, the boundary
// preselected), and a boundary moved in the editor leaving the list until undone.
#include "app/studio/panels/review_panel.h"

#include <QComboBox>
#include <QTreeWidget>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "app/studio/main_window.h"
#include "app/studio/screenshot.h"
#include "app/studio/views/boundary_editor.h"
#include "app/studio/views/signal_view.h"
#include "db/corpus.h"
#include "db/hierarchy_store.h"
#include "db/session_store.h"
#include "schema/time.h"
#include "tests/studio/qt_app.h"

namespace prosodb::studio {
namespace {

namespace fs = std::filesystem;

// From msajc003_annot.json: Phonetic 148 "m" starts at sample 5139 (20 kHz).
constexpr std::int64_t kReviewM = 148;
constexpr std::int64_t kReviewMStart = 5139;

struct Confident {
    std::string bundle;
    std::int64_t localId = 0;
    std::int64_t sample = 0;
    double confidence = 0.0;
};

class ReviewPanelTest : public ::testing::Test {
protected:
    void SetUp() override {
        testing::ensureQtApp();
        corpus = testing::aeCorpusCopy("review");
        if (corpus.empty())
            GTEST_SKIP() << "needs ../shared/data/emu-ae/ae_emuDB, which is not there";
        {
            db::Corpus c = db::Corpus::open(corpus);
            marked = {confide(c, "msajc003", kReviewM, 0.2), confide(c, "msajc010", 0, 0.4),
                      confide(c, "msajc003", 0, 0.6)};
        }
        window = std::make_unique<MainWindow>();
        window->resize(1400, 900);
        window->show();
        ASSERT_TRUE(window->openCorpus(corpus, false)) << window->errorMessage().toStdString();
        window->review()->show();
    }

    void TearDown() override {
        window.reset();
        testing::removeCorpusCopy(corpus);
    }

    // Gives the Phonetic item `localId` (0: the tenth Phonetic segment of the bundle, one that
    // does not start it) of `bundle` an aligner's confidence, as segmentBundles stores it.
    static Confident confide(db::Corpus& c,
                             const std::string& bundle,
                             std::int64_t localId,
                             double confidence) {
        schema::RowId id = 0;
        for (const schema::Bundle& b : c.sessions().bundles())
            if (b.name == bundle) id = b.id;
        schema::Annotation a = c.hierarchy().readAnnotation(id);
        int phonetic = 0;
        Confident out{bundle, 0, 0, confidence};
        for (schema::Item& item : a.items) {
            if (item.level != "Phonetic" || !item.sampleStart) continue;
            if (localId ? item.localId != localId : ++phonetic != 10) continue;
            item.confidence = confidence;
            out.localId = item.localId;
            out.sample = *item.sampleStart;
            break;
        }
        c.hierarchy().writeAnnotation(id, a);
        return out;
    }

    ReviewPanel* panel() const { return window->review(); }
    std::vector<Confident> marked;
    fs::path corpus;
    std::unique_ptr<MainWindow> window;
};

TEST_F(ReviewPanelTest, ListsTheBoundariesLeastConfidentFirst) {
    ASSERT_EQ(panel()->rowCount(), 3);
    ASSERT_EQ(panel()->list()->topLevelItemCount(), 3);
    for (int r = 0; r < 3; ++r) {
        const db::ReviewBoundary& b = panel()->boundary(r);
        EXPECT_EQ(b.bundle, marked[static_cast<size_t>(r)].bundle) << r;
        EXPECT_EQ(b.localId, marked[static_cast<size_t>(r)].localId) << r;
        EXPECT_EQ(b.level, "Phonetic");
        EXPECT_DOUBLE_EQ(b.confidence, marked[static_cast<size_t>(r)].confidence);
    }
    const QTreeWidgetItem* first = panel()->list()->topLevelItem(0);
    EXPECT_EQ(first->text(0), QStringLiteral("0000/msajc003"));
    EXPECT_EQ(first->text(2), QStringLiteral("m"));
    // 5139 samples at 20 kHz, half a sample before the segment's first sample.
    EXPECT_EQ(first->text(3), QStringLiteral("0.257"));
    EXPECT_EQ(first->text(4), QStringLiteral("0.200"));
}

TEST_F(ReviewPanelTest, TheBundleFilterKeepsOnlyThatBundlesBoundaries) {
    const schema::RowId msajc010 = panel()->boundary(1).bundleId;
    ASSERT_TRUE(panel()->setBundleFilter(msajc010));
    ASSERT_EQ(panel()->rowCount(), 1);
    EXPECT_EQ(panel()->boundary(0).bundle, "msajc010");
    EXPECT_FALSE(panel()->setBundleFilter(9999));
    ASSERT_TRUE(panel()->setBundleFilter(0));
    EXPECT_EQ(panel()->rowCount(), 3);
}

TEST_F(ReviewPanelTest, ChoosingABoundaryShowsItsBundleAroundItWithTheAudioLoaded) {
    ASSERT_TRUE(window->openBundleByName("msajc003"));
    ASSERT_TRUE(panel()->choose(1));
    const BundleData* shown = window->signalView()->bundle();
    ASSERT_NE(shown, nullptr);
    EXPECT_EQ(shown->bundle.name, "msajc010");
    EXPECT_FALSE(shown->mono.empty()) << shown->mediaWarning;
    const double at = schema::segmentStartSeconds(marked[1].sample, 20000.0);
    const auto selection = window->signalView()->axis()->selection();
    ASSERT_TRUE(selection.has_value());
    EXPECT_NEAR(selection->start, at - 0.5, 1e-9);
    EXPECT_NEAR(selection->end, at + 0.5, 1e-9);
    const TimeSpan visible = window->signalView()->axis()->visible();
    EXPECT_LE(visible.start, at - 0.5);
    EXPECT_GE(visible.end, at + 0.5);
    EXPECT_LT(visible.length(), 2.0);
    const auto& pre = window->signalView()->editor()->preselected();
    ASSERT_TRUE(pre.has_value());
    EXPECT_EQ(pre->level, QStringLiteral("Phonetic"));
    EXPECT_EQ(pre->sample, marked[1].sample);
    EXPECT_EQ(pre->right, marked[1].localId);
    EXPECT_EQ(panel()->list()->currentItem(), panel()->list()->topLevelItem(1));
}

TEST_F(ReviewPanelTest, AMovedBoundaryLeavesTheListAndUndoBringsItBack) {
    ASSERT_TRUE(panel()->choose(0));
    BoundaryEditor* editor = window->signalView()->editor();
    ASSERT_TRUE(editor->preselected().has_value());
    ASSERT_EQ(editor->preselected()->sample, kReviewMStart);
    ASSERT_TRUE(editor->movePreselectedBy(40));
    ASSERT_EQ(panel()->rowCount(), 2);
    for (int r = 0; r < 2; ++r) EXPECT_NE(panel()->boundary(r).localId, kReviewM);
    EXPECT_EQ(panel()->boundary(0).bundle, "msajc010");
    ASSERT_TRUE(editor->undo());
    ASSERT_EQ(panel()->rowCount(), 3);
    EXPECT_EQ(panel()->boundary(0).localId, kReviewM);
    EXPECT_EQ(panel()->boundary(0).sample, kReviewMStart);
    EXPECT_DOUBLE_EQ(panel()->boundary(0).confidence, 0.2);
}

TEST_F(ReviewPanelTest, TheReviewScreenshotChoosesTheLeastConfidentBoundaryOfTheOpenBundle) {
    MainWindow w;
    StudioOptions o;
    o.corpus = QString::fromStdString(corpus.string());
    o.view = QStringLiteral("review");
    QString error;
    ASSERT_TRUE(prepareWindow(w, o, &error)) << error.toStdString();
    EXPECT_EQ(w.signalView()->bundle()->bundle.name, "msajc003");
    ASSERT_TRUE(w.signalView()->editor()->preselected().has_value());
    EXPECT_EQ(w.signalView()->editor()->preselected()->sample, kReviewMStart);
    MainWindow w2;
    o.open = QStringLiteral("msajc010");
    ASSERT_TRUE(prepareWindow(w2, o, &error)) << error.toStdString();
    EXPECT_EQ(w2.review()->rowCount(), 1);
    EXPECT_EQ(w2.signalView()->editor()->preselected()->sample, marked[1].sample);
}

TEST(ReviewScreenshotTest, ACorpusWithoutConfidencesIsRefused) {
    testing::ensureQtApp();
    testing::TempDir dir;
    db::Corpus::create(dir / "empty.prosodb");
    MainWindow w;
    StudioOptions o;
    o.corpus = QString::fromStdString((dir / "empty.prosodb").string());
    o.view = QStringLiteral("review");
    QString error;
    EXPECT_FALSE(prepareWindow(w, o, &error));
    EXPECT_TRUE(error.contains("no boundary has a confidence")) << error.toStdString();
}

}  // namespace
}  // namespace prosodb::studio
