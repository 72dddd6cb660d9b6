// tests/studio/main_window_test.cpp: the studio on the ae corpus, offscreen: open, query,
// open a hit, zoom and scroll, and what the widgets then hold.
#include "app/studio/main_window.h"

#include <QImage>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "app/studio/jobs/background_job.h"
#include "app/studio/models/corpus_tree_model.h"
#include "app/studio/panels/corpus_browser.h"
#include "app/studio/panels/query_bar.h"
#include "app/studio/panels/results_panel.h"
#include "app/studio/screenshot.h"
#include "app/studio/views/layers/spectrogram_layer.h"
#include "app/studio/views/layers/tier_layer.h"
#include "app/studio/views/layers/track_layer.h"
#include "app/studio/views/layers/waveform_layer.h"
#include "app/studio/views/signal_view.h"
#include "db/corpus.h"
#include "db/track_store.h"
#include "tests/studio/qt_app.h"

namespace prosodb::studio {
namespace {

class MainWindowTest : public ::testing::Test {
protected:
    void SetUp() override { testing::ensureQtApp(); }
};

TEST_F(MainWindowTest, OpeningTheCorpusListsItsSevenBundles) {
    PROSODB_AE_CORPUS(ae);
    MainWindow w;
    ASSERT_TRUE(w.openCorpus(ae, false)) << w.errorMessage().toStdString();
    EXPECT_EQ(w.browser()->model()->bundleCount(), 7u);
    EXPECT_TRUE(w.queryBar()->vocabulary().contains("Phonetic"));
    EXPECT_TRUE(w.queryBar()->vocabulary().contains("Text"));
}

TEST_F(MainWindowTest, AMissingCorpusFileIsReportedNotOpened) {
    testing::TempDir dir;
    MainWindow w;
    EXPECT_FALSE(w.openCorpus(dir / "none.prosodb", false));
    EXPECT_TRUE(w.errorMessage().contains("none.prosodb"));
    EXPECT_FALSE(w.hasCorpus());
}

TEST_F(MainWindowTest, AQueryFillsTheResultsTableWithEmuRsRows) {
    PROSODB_AE_CORPUS(ae);
    MainWindow w;
    ASSERT_TRUE(w.openCorpus(ae, false));
    // emuR: query(ae, "Phonetic == n") gives 12 rows, the first at 1031.925 ms in msajc003.
    ASSERT_EQ(w.runQuery("Phonetic == n"), 12);
    ASSERT_EQ(w.results()->visibleRows(), 12);
    EXPECT_EQ(w.results()->visibleRow(0).bundle, "msajc003");
    EXPECT_NEAR(*w.results()->visibleRow(0).startMs, 1031.925, 1e-6);
    w.results()->setFilter("msajc010");
    EXPECT_EQ(w.results()->visibleRows(), 2);
}

TEST_F(MainWindowTest, ABadQueryMarksTheOffendingCharacter) {
    PROSODB_AE_CORPUS(ae);
    MainWindow w;
    ASSERT_TRUE(w.openCorpus(ae, false));
    EXPECT_EQ(w.runQuery("Phonetic == n & Bogus == x"), -1);
    EXPECT_EQ(w.queryBar()->errorCharacter(), 17);
    EXPECT_FALSE(w.queryBar()->errorText().isEmpty());
}

TEST_F(MainWindowTest, SortingByStartOrdersTheRowsByTimeNotText) {
    PROSODB_AE_CORPUS(ae);
    MainWindow w;
    ASSERT_TRUE(w.openCorpus(ae, false));
    ASSERT_EQ(w.runQuery("Phonetic == n"), 12);
    w.results()->sortByColumn(1, Qt::AscendingOrder);
    for (int r = 1; r < w.results()->visibleRows(); ++r) {
        EXPECT_LE(*w.results()->visibleRow(r - 1).startMs, *w.results()->visibleRow(r).startMs);
    }
}

TEST_F(MainWindowTest, ExportWritesTheVisibleRowsAsCsv) {
    PROSODB_AE_CORPUS(ae);
    testing::TempDir dir;
    MainWindow w;
    ASSERT_TRUE(w.openCorpus(ae, false));
    ASSERT_EQ(w.runQuery("Phonetic == n"), 12);
    w.results()->setFilter("msajc012");
    const std::filesystem::path file = dir / "hits.csv";
    ASSERT_TRUE(w.results()->exportCsv(QString::fromStdString(file.string())));
    std::ifstream in(file);
    std::stringstream buffer;
    buffer << in.rdbuf();
    const std::string text = buffer.str();
    EXPECT_EQ(text.substr(0, 23), "labels,start,end,sessio");
    EXPECT_NE(text.find("n,894.975,1022.975,0000,msajc012,158,158,Phonetic,Phonetic,9,9,SEGMENT,"
                        "17900,20459,20000\n"),
              std::string::npos);
    EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 3);
}

TEST_F(MainWindowTest, OpeningAHitShowsItsBundleWithTheSegmentSelected) {
    PROSODB_AE_CORPUS(ae);
    MainWindow w;
    ASSERT_TRUE(w.openCorpus(ae, false));
    ASSERT_EQ(w.runQuery("Phonetic == n"), 12);
    w.results()->activate(2);  // msajc010, 1515.475 .. 1554.475 ms.
    SignalView* view = w.signalView();
    ASSERT_NE(view->bundle(), nullptr);
    EXPECT_EQ(view->bundle()->bundle.name, "msajc010");
    ASSERT_TRUE(view->axis()->selection());
    EXPECT_NEAR(view->axis()->selection()->start, 1.515475, 1e-9);
    EXPECT_NEAR(view->axis()->selection()->end, 1.554475, 1e-9);
    EXPECT_LT(view->axis()->visible().start, 1.515475);
    EXPECT_GT(view->axis()->visible().end, 1.554475);
    EXPECT_EQ(w.browser()->selectedBundle(), view->bundle()->bundle.id);
}

TEST_F(MainWindowTest, TiersShowEveryTimedLevelWithItemLevelsAboveSpanningDerivedTimes) {
    PROSODB_AE_CORPUS(ae);
    MainWindow w;
    ASSERT_TRUE(w.openCorpus(ae, false));
    ASSERT_TRUE(w.openBundleByName("0000/msajc003"));
    SignalView* view = w.signalView();
    ASSERT_NE(view->tier("Phonetic"), nullptr);
    ASSERT_NE(view->tier("Tone"), nullptr);
    ASSERT_NE(view->tier("Word"), nullptr);
    EXPECT_EQ(view->tier("Tone")->type(), schema::LevelType::kEvent);
    // ITEM levels come first.
    const auto& tiers = view->tiers();
    const auto pos = [&](const char* name) {
        return std::find(tiers.begin(), tiers.end(), view->tier(name)) - tiers.begin();
    };
    EXPECT_LT(pos("Word"), pos("Phonetic"));
    EXPECT_LT(pos("Syllable"), pos("Phonetic"));
    // The first word's span is that of its first to last phonetic segment.
    const std::vector<TierItem>& phones = view->tier("Phonetic")->items();
    const std::vector<TierItem>& words = view->tier("Word")->items();
    ASSERT_FALSE(phones.empty());
    ASSERT_FALSE(words.empty());
    EXPECT_NEAR(words.front().start, phones.front().start, 1e-9);
    EXPECT_NEAR(words.back().end, phones.back().end, 1e-9);
    EXPECT_EQ(view->tier("Phonetic")->items().size(), 34u);
}

TEST_F(MainWindowTest, F0AndIntensityCurvesAreShownWithTheirTracks) {
    PROSODB_AE_CORPUS(ae);
    MainWindow w;
    ASSERT_TRUE(w.openCorpus(ae, false));
    ASSERT_TRUE(w.openBundleByName("msajc003"));
    const auto& tracks = w.signalView()->trackLayers();
    ASSERT_EQ(tracks.size(), 2u);
    EXPECT_EQ(tracks[0]->track().name, "f0");
    EXPECT_EQ(tracks[1]->track().name, "intensity");
    // A male speaker's F0 lies within 60..250 Hz.
    EXPECT_GT(tracks[0]->minimum(), 50.0);
    EXPECT_LT(tracks[0]->maximum(), 260.0);
    EXPECT_GT(w.signalView()->waveform()->pyramid()->samples(), 58000);
}

TEST_F(MainWindowTest, EmuWebAppKeysZoomScrollAndShowAll) {
    PROSODB_AE_CORPUS(ae);
    MainWindow w;
    ASSERT_TRUE(w.openCorpus(ae, false));
    ASSERT_TRUE(w.openBundleByName("msajc003"));
    SignalView* view = w.signalView();
    TimeAxis* axis = view->axis();
    const double all = axis->visible().length();
    const int phonesAll = view->tier("Phonetic")->itemsInView();
    testing::pressKey(view, Qt::Key_W, "w");
    EXPECT_NEAR(axis->visible().length(), all / 2, 1e-9);
    EXPECT_LT(view->tier("Phonetic")->itemsInView(), phonesAll);
    const double before = axis->visible().start;
    testing::pressKey(view, Qt::Key_D, "d");
    EXPECT_NEAR(axis->visible().start, before + all / 8, 1e-9);
    testing::pressKey(view, Qt::Key_A, "a");
    EXPECT_NEAR(axis->visible().start, before, 1e-9);
    testing::pressKey(view, Qt::Key_S, "s");
    testing::pressKey(view, Qt::Key_Q, "q");
    EXPECT_NEAR(axis->visible().length(), all, 1e-9);
    axis->setSelection(TimeSpan{0.5, 0.7});
    testing::pressKey(view, Qt::Key_E, "e");
    EXPECT_NEAR(axis->visible().start, 0.5, 1e-9);
    EXPECT_NEAR(axis->visible().end, 0.7, 1e-9);
}

TEST_F(MainWindowTest, SpectrogramTilesArriveFromTheBackground) {
    PROSODB_AE_CORPUS(ae);
    MainWindow w;
    w.resize(1200, 800);
    w.show();
    ASSERT_TRUE(w.openCorpus(ae, false));
    ASSERT_TRUE(w.openBundleByName("msajc003"));
    ASSERT_TRUE(w.signalView()->waitForTiles(20000));
    EXPECT_GT(w.signalView()->spectrogram()->cachedTiles(), 0);
    EXPECT_EQ(w.signalView()->spectrogram()->pendingTiles(), 0);
}

TEST_F(MainWindowTest, ScreenshotRendersThePanelsFilledAtTheRequestedSize) {
    PROSODB_AE_CORPUS(ae);
    testing::TempDir dir;
    StudioOptions o;
    o.corpus = QString::fromStdString(ae.string());
    o.query = "Phonetic == n";
    o.screenshot = QString::fromStdString((dir / "shot.png").string());
    o.size = QSize(900, 700);
    MainWindow w;
    QString error;
    ASSERT_TRUE(prepareWindow(w, o, &error)) << error.toStdString();
    ASSERT_TRUE(renderScreenshot(w, o, &error)) << error.toStdString();
    const QImage image(o.screenshot);
    ASSERT_FALSE(image.isNull());
    EXPECT_EQ(image.size(), QSize(900, 700));
    EXPECT_EQ(w.signalView()->bundle()->bundle.name, "msajc003");
}

TEST_F(MainWindowTest, CancelledAnalysisLeavesTheCorpusAsItWas) {
    PROSODB_SHARED_FILE(emu, "emu-ae/ae_emuDB");
    testing::TempDir dir;
    const std::filesystem::path file = dir / "fresh.prosodb";
    {
        db::Corpus c = db::Corpus::create(file);
        pipeline::EmuDbImportOptions options;
        options.tracks = false;
        pipeline::importEmuDb(c, emu, options);
    }
    MainWindow w;
    ASSERT_TRUE(w.openCorpus(file, false));
    bool ok = true;
    QString message;
    QObject::connect(w.job(), &BackgroundJob::finished, &w, [&](bool o, const QString& m) {
        ok = o;
        message = m;
    });
    ASSERT_TRUE(w.startAnalysis());
    w.job()->cancel();
    ASSERT_TRUE(w.job()->wait(60000));
    for (int i = 0; i < 500 && message.isEmpty(); ++i)
        QApplication::processEvents(QEventLoop::AllEvents, 10);
    EXPECT_FALSE(ok);
    EXPECT_TRUE(message.contains("cancelled")) << message.toStdString();
    db::Corpus c = db::Corpus::open(file, db::OpenMode::kReadOnly);
    EXPECT_TRUE(c.tracks().list().empty());
}

TEST_F(MainWindowTest, BackgroundAnalysisAddsTheF0LayerWhenItFinishes) {
    PROSODB_SHARED_FILE(emu, "emu-ae/ae_emuDB");
    testing::TempDir dir;
    const std::filesystem::path file = dir / "fresh.prosodb";
    {
        db::Corpus c = db::Corpus::create(file);
        pipeline::EmuDbImportOptions options;
        options.tracks = false;
        pipeline::importEmuDb(c, emu, options);
    }
    MainWindow w;
    ASSERT_TRUE(w.openCorpus(file, false));
    ASSERT_TRUE(w.openBundleByName("msajc003"));
    EXPECT_TRUE(w.signalView()->trackLayers().empty());
    bool done = false;
    QObject::connect(w.job(), &BackgroundJob::finished, &w,
                     [&](bool, const QString&) { done = true; });
    ASSERT_TRUE(w.startAnalysis());
    ASSERT_TRUE(w.job()->wait(60000));
    for (int i = 0; i < 500 && !done; ++i) QApplication::processEvents(QEventLoop::AllEvents, 10);
    ASSERT_TRUE(done);
    EXPECT_EQ(w.signalView()->trackLayers().size(), 2u);
}

}  // namespace
}  // namespace prosodb::studio
