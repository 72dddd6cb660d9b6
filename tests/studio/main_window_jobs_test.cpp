// tests/studio/main_window_jobs_test.cpp: imports and fits started from the studio's menus,
// offscreen: the dialog, the background job, what the corpus and the browser hold afterwards,
// cancel and failure.
#include <QAction>
#include <QMessageBox>
#include <fstream>

#include <gtest/gtest.h>

#include "app/pipeline/import_audio.h"
#include "app/pipeline/import_mocap.h"
#include "app/pipeline/rig_lookup.h"
#include "app/pipeline/rig_render.h"
#include "app/studio/dialogs/fit_dialog.h"
#include "app/studio/dialogs/import_dialog.h"
#include "app/studio/jobs/background_job.h"
#include "app/studio/main_window.h"
#include "app/studio/models/corpus_tree_model.h"
#include "app/studio/panels/corpus_browser.h"
#include "app/studio/views/layers/track_layer.h"
#include "app/studio/views/signal_view.h"
#include "db/corpus.h"
#include "db/fit_store.h"
#include "db/session_store.h"
#include "db/take_store.h"
#include "db/track_store.h"
#include "fitting/face_rig.h"
#include "tests/fitting/rig_take_synth.h"
#include "tests/studio/qt_app.h"
#include "tests/support/signals.h"

namespace prosodb::studio {
namespace {

class MainWindowJobsTest : public ::testing::Test {
protected:
    void SetUp() override {
        testing::ensureQtApp();
        file = dir / "c.prosodb";
        db::Corpus::create(file);
    }

    // Triggers the menu action and returns the dialog it opened (not yet accepted).
    template <class Dialog>
    Dialog* openDialog(MainWindow& w, const char* action) {
        QAction* a = w.findChild<QAction*>(QLatin1String(action));
        if (!a || !a->isEnabled()) return nullptr;
        a->trigger();
        return w.findChild<Dialog*>();
    }

    // Waits for the job and for its finished() to reach the window; false when it did not end.
    static bool finish(MainWindow& w) {
        if (!w.job()->wait(60000)) return false;
        for (int i = 0; i < 500 && w.lastJobMessage().isEmpty(); ++i)
            QApplication::processEvents(QEventLoop::AllEvents, 10);
        return !w.lastJobMessage().isEmpty();
    }

    // Through File > Import: the dialog filled with `request`, accepted, and the job waited for.
    bool importThroughMenu(MainWindow& w, const char* action, const ImportRequest& request) {
        auto* dialog = openDialog<ImportDialog>(w, action);
        if (!dialog) return false;
        dialog->setRequest(request);
        if (!dialog->acceptable()) return false;
        dialog->accept();
        return finish(w);
    }

    testing::TempDir dir;
    std::filesystem::path file;
};

TEST_F(MainWindowJobsTest, EmuDbImportFromTheMenuFillsTheBrowserAndTheQueryVocabulary) {
    PROSODB_SHARED_FILE(emu, "emu-ae/ae_emuDB");
    MainWindow w;
    ASSERT_TRUE(w.openCorpus(file, false));
    EXPECT_EQ(w.browser()->model()->bundleCount(), 0u);
    ImportRequest r;
    r.kind = ImportKind::kEmuDb;
    r.files = {emu};
    r.tracks = false;
    ASSERT_TRUE(importThroughMenu(w, "importEmuDb", r));
    EXPECT_TRUE(w.lastJobOk()) << w.lastJobMessage().toStdString();
    EXPECT_TRUE(w.lastJobMessage().contains("7 bundle")) << w.lastJobMessage().toStdString();
    EXPECT_EQ(w.browser()->model()->bundleCount(), 7u);
    // The hierarchy became ae's, so the engine and the completion know its levels.
    EXPECT_EQ(w.runQuery("Phonetic == n"), 12);
}

TEST_F(MainWindowJobsTest, CancelledImportLeavesTheCorpusAndTheBrowserEmpty) {
    PROSODB_SHARED_FILE(emu, "emu-ae/ae_emuDB");
    MainWindow w;
    ASSERT_TRUE(w.openCorpus(file, false));
    // Cancel on the worker thread right after the first bundle, so the second one stops it
    // inside the import's transaction.
    int reports = 0;
    QObject::connect(
        w.job(), &BackgroundJob::progress, w.job(),
        [&](int, int, const QString&) {
            ++reports;
            w.job()->cancel();
        },
        Qt::DirectConnection);
    ImportRequest r;
    r.kind = ImportKind::kEmuDb;
    r.files = {emu};
    r.tracks = false;
    ASSERT_TRUE(importThroughMenu(w, "importEmuDb", r));
    EXPECT_EQ(reports, 1);
    EXPECT_FALSE(w.lastJobOk());
    EXPECT_TRUE(w.lastJobMessage().contains("cancelled")) << w.lastJobMessage().toStdString();
    EXPECT_EQ(w.findChild<QMessageBox*>(), nullptr);
    EXPECT_EQ(w.browser()->model()->bundleCount(), 0u);
    db::Corpus c = db::Corpus::open(file, db::OpenMode::kReadOnly);
    EXPECT_TRUE(c.sessions().bundles().empty());
    EXPECT_TRUE(c.sessions().sessions().empty());
}

TEST_F(MainWindowJobsTest, AFailedTextGridImportNamesTheFileAndLineAndChangesNothing) {
    testing::writeAudio(dir / "good.wav", testing::sine(200, 16000, 16000), 16000, 1);
    testing::writeAudio(dir / "bad.wav", testing::sine(200, 16000, 16000), 16000, 1);
    {
        std::ofstream good(dir / "good.TextGrid");
        good << "File type = \"ooTextFile\"\nObject class = \"TextGrid\"\n\nxmin = 0\nxmax = "
                "1\ntiers? <exists>\nsize = 1\n"
                "item []:\n    item [1]:\n        class = \"IntervalTier\"\n        name = "
                "\"Word\"\n        xmin = 0\n"
                "        xmax = 1\n        intervals: size = 1\n        intervals [1]:\n           "
                " xmin = 0\n"
                "            xmax = 1\n            text = \"hello\"\n";
        std::ofstream bad(dir / "bad.TextGrid");
        bad << "File type = \"ooTextFile\"\nObject class = \"TextGrid\"\n\nxmin = 0\nxmax = oops\n";
    }
    MainWindow w;
    ASSERT_TRUE(w.openCorpus(file, false));
    ImportRequest r;
    r.kind = ImportKind::kTextGrid;
    r.files = {dir / "good.TextGrid", dir / "bad.TextGrid"};
    ASSERT_TRUE(importThroughMenu(w, "importTextGrid", r));
    EXPECT_FALSE(w.lastJobOk());
    // The file ends after "xmax = oops", on line 6.
    EXPECT_TRUE(w.lastJobMessage().contains("bad.TextGrid:6: expected a number (xmax)"))
        << w.lastJobMessage().toStdString();
    const auto* box = w.findChild<QMessageBox*>();
    ASSERT_NE(box, nullptr);
    EXPECT_EQ(box->text(), w.lastJobMessage());
    db::Corpus c = db::Corpus::open(file, db::OpenMode::kReadOnly);
    EXPECT_TRUE(c.sessions().bundles().empty());
}

TEST_F(MainWindowJobsTest, MocapImportAndFitFromTheMenusStoreTheFitAndShowItsCurves) {
    testing::writeAudio(dir / "talk.wav", testing::sine(200, 16000, 16000 * 2), 16000, 1);
    {
        db::Corpus c = db::Corpus::open(file);
        pipeline::importAudio(c, {dir / "talk.wav"}, pipeline::AudioImportOptions{});
    }
    testing::RigTakeOptions o;
    o.frames = 120;
    o.restFrames = 30;
    const testing::RigTake s =
        testing::makeRigTake(fitting::FaceRig(pipeline::loadRig("default")), o);
    pipeline::writeMocapFile(dir / "take.c3d", s.take);
    MainWindow w;
    ASSERT_TRUE(w.openCorpus(file, false));
    ASSERT_TRUE(w.openBundleByName("talk"));
    ImportRequest r;
    r.kind = ImportKind::kMocap;
    r.files = {dir / "take.c3d"};
    r.bundle = "talk";
    r.session.clear();
    ASSERT_TRUE(importThroughMenu(w, "importMocap", r));
    ASSERT_TRUE(w.lastJobOk()) << w.lastJobMessage().toStdString();

    auto* dialog = openDialog<FitDialog>(w, "alignTakes");
    ASSERT_NE(dialog, nullptr);
    ASSERT_EQ(dialog->takeCount(), 1);
    FitRequest f = dialog->request();
    EXPECT_EQ(f.takes, std::vector<schema::RowId>{1});
    f.align = true;
    f.alignOptions.neutralEnd = 30;
    f.fit = true;
    f.fitOptions.smooth = 1;
    dialog->setRequest(f);
    dialog->accept();
    ASSERT_TRUE(finish(w));
    ASSERT_TRUE(w.lastJobOk()) << w.lastJobMessage().toStdString();
    db::Corpus c = db::Corpus::open(file, db::OpenMode::kReadOnly);
    ASSERT_EQ(c.takes().list().size(), 2u);
    ASSERT_EQ(c.fits().list().size(), 1u);
    EXPECT_EQ(c.fits().list()[0].takeId, 2);
    const auto jaw = c.tracks().find(c.takes().get(2).bundleId, "param:OPEN_JAW");
    ASSERT_TRUE(jaw.has_value());
    ASSERT_EQ(jaw->values.size(), 120u);
    EXPECT_NEAR(jaw->values[100], s.truth[100][0], 0.05);
    // The open bundle was read again: the default curves include the fitted OPEN_JAW.
    bool shown = false;
    for (const TrackLayer* t : w.signalView()->trackLayers())
        shown |= t->track().name == "param:OPEN_JAW";
    EXPECT_TRUE(shown);
}

TEST_F(MainWindowJobsTest, ACancelledFitStoresNeitherTheAlignedTakeNorAFit) {
    testing::writeAudio(dir / "talk.wav", testing::sine(200, 16000, 16000), 16000, 1);
    testing::RigTakeOptions o;
    o.frames = 60;
    o.restFrames = 20;
    const testing::RigTake s =
        testing::makeRigTake(fitting::FaceRig(pipeline::loadRig("default")), o);
    {
        db::Corpus c = db::Corpus::open(file);
        pipeline::importAudio(c, {dir / "talk.wav"}, pipeline::AudioImportOptions{});
        pipeline::writeMocapFile(dir / "take.c3d", s.take);
        pipeline::MocapImportOptions m;
        m.bundle = "talk";
        pipeline::importMocap(c, dir / "take.c3d", m);
    }
    MainWindow w;
    ASSERT_TRUE(w.openCorpus(file, false));
    QObject::connect(
        w.job(), &BackgroundJob::progress, w.job(),
        [&](int, int, const QString&) { w.job()->cancel(); }, Qt::DirectConnection);
    FitRequest f;
    f.takes = {1};
    f.align = true;
    f.alignOptions.neutralEnd = 20;
    ASSERT_TRUE(w.startFit(f));
    ASSERT_TRUE(finish(w));
    EXPECT_FALSE(w.lastJobOk());
    EXPECT_TRUE(w.lastJobMessage().contains("cancelled")) << w.lastJobMessage().toStdString();
    db::Corpus c = db::Corpus::open(file, db::OpenMode::kReadOnly);
    EXPECT_EQ(c.takes().list().size(), 1u);
    EXPECT_TRUE(c.fits().list().empty());
}

}  // namespace
}  // namespace prosodb::studio
