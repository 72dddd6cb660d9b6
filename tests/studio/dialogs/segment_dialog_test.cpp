// tests/studio/dialogs/segment_dialog_test.cpp: File › Segment…, offscreen: the dialog's rules
// (force only with replace, OK only with prompts), the job on two ae recordings imported with
// their prompts (progress per bundle, the summary, the Review panel filled in confidence
// order), cancel after the first bundle (it stays, the other is as it was), and a failure that
// changes nothing.
#include "app/studio/dialogs/segment_dialog.h"

#include <QAction>
#include <QCheckBox>
#include <QDialogButtonBox>
#include <QMessageBox>
#include <QPushButton>
#include <fstream>

#include <gtest/gtest.h>

#include "app/pipeline/festival_run.h"
#include "app/pipeline/import_audio.h"
#include "app/studio/jobs/background_job.h"
#include "app/studio/main_window.h"
#include "app/studio/panels/review_panel.h"
#include "app/studio/views/signal_view.h"
#include "db/corpus.h"
#include "db/hierarchy_store.h"
#include "db/session_store.h"
#include "importers/sphinx_model.h"
#include "schema/error.h"
#include "tests/studio/qt_app.h"

namespace prosodb::studio {
namespace {

namespace fs = std::filesystem;

class SegmentDialogTest : public ::testing::Test {
protected:
    void SetUp() override { testing::ensureQtApp(); }

    // Two ae recordings in a new corpus (thesis hierarchy) and their prompts in a TSV list;
    // false (the test skips) when Festival, the model or the shared data is missing.
    bool makeCorpus(std::string* missing) {
        const fs::path ses = testing::sharedData() / "emu-ae/ae_emuDB/0000_ses";
        if (testing::sharedData().empty() || !fs::exists(ses))
            return *missing = "../shared/data/emu-ae", false;
        if (!pipeline::findFestival()) return *missing = "festival", false;
        if (!importers::findSphinxModel()) return *missing = "pocketsphinx-en-us", false;
        file = dir / "seg.prosodb";
        db::Corpus c = db::Corpus::create(file);
        pipeline::importAudio(
            c, {ses / "msajc003_bndl/msajc003.wav", ses / "msajc010_bndl/msajc010.wav"}, {});
        prompts = dir / "prompts.tsv";
        std::ofstream(prompts) << "# ae's Word Text attributes\n"
                                  "msajc003\tamongst her friends she was considered beautiful\n"
                                  "msajc010\tit is futile to offer any further resistance\n"
                                  "msajc999\tno such recording\n";
        return true;
    }

    // File > Segment…: the dialog filled with `request`, accepted, and the job waited for.
    bool segmentThroughMenu(MainWindow& w, const SegmentRequest& request) {
        QAction* a = w.findChild<QAction*>(QStringLiteral("segment"));
        if (!a || !a->isEnabled()) return false;
        a->trigger();
        auto* dialog = w.findChild<SegmentDialog*>();
        if (!dialog) return false;
        dialog->setRequest(request);
        if (!dialog->acceptable()) return false;
        dialog->accept();
        if (!w.job()->wait(120000)) return false;
        for (int i = 0; i < 500 && w.lastJobMessage().isEmpty(); ++i)
            QApplication::processEvents(QEventLoop::AllEvents, 10);
        return !w.lastJobMessage().isEmpty();
    }

    static std::size_t itemCount(const fs::path& file, const std::string& bundle) {
        db::Corpus c = db::Corpus::open(file, db::OpenMode::kReadOnly);
        for (const schema::Bundle& b : c.sessions().bundles())
            if (b.name == bundle) return c.hierarchy().readAnnotation(b.id).items.size();
        return 0;
    }

    testing::TempDir dir;
    fs::path file, prompts;
};

TEST_F(SegmentDialogTest, ForceIsOnlyOfferedWithReplaceAndOkNeedsPrompts) {
    SegmentDialog d;
    auto* ok = d.findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Ok);
    EXPECT_FALSE(d.acceptable());
    EXPECT_FALSE(ok->isEnabled());
    SegmentRequest r;
    r.prompts = "/data/prompts.tsv";
    r.aligner = pipeline::AlignerKind::kDtw;
    r.force = true;  // Without replace: dropped, as the CLI refuses it.
    d.setRequest(r);
    EXPECT_TRUE(ok->isEnabled());
    EXPECT_FALSE(d.request().force);
    EXPECT_EQ(d.request().aligner, pipeline::AlignerKind::kDtw);
    EXPECT_EQ(d.request().prompts, fs::path("/data/prompts.tsv"));
    r.replace = true;
    d.setRequest(r);
    EXPECT_TRUE(d.request().replace);
    EXPECT_TRUE(d.request().force);
    // Turning replace off clears force.
    for (QCheckBox* box : d.findChildren<QCheckBox*>())
        if (box->text().contains(QStringLiteral("already have"))) box->setChecked(false);
    EXPECT_FALSE(d.request().replace);
    EXPECT_FALSE(d.request().force);
}

TEST_F(SegmentDialogTest, SegmentingTwoAeRecordingsReportsEachBundleAndFillsTheReviewPanel) {
    std::string missing;
    if (!makeCorpus(&missing)) GTEST_SKIP() << "needs " << missing;
    MainWindow w;
    w.resize(1400, 900);
    w.show();
    ASSERT_TRUE(w.openCorpus(file, false));
    w.review()->show();
    EXPECT_EQ(w.review()->rowCount(), 0);
    ASSERT_TRUE(w.openBundleByName("msajc003"));
    ASSERT_TRUE(w.signalView()->tiers().empty());
    std::vector<std::pair<int, int>> reports;
    QObject::connect(
        w.job(), &BackgroundJob::progress, w.job(),
        [&](int done, int total, const QString&) { reports.emplace_back(done, total); },
        Qt::DirectConnection);
    SegmentRequest r;
    r.prompts = prompts;
    ASSERT_TRUE(segmentThroughMenu(w, r));
    ASSERT_TRUE(w.lastJobOk()) << w.lastJobMessage().toStdString();
    EXPECT_EQ(reports, (std::vector<std::pair<int, int>>{{1, 2}, {2, 2}}));
    // The prompt without a recording is reported with its reason, in the summary's details.
    const QStringList lines = w.lastJobMessage().split(u'\n');
    ASSERT_EQ(lines.size(), 2) << w.lastJobMessage().toStdString();
    EXPECT_EQ(lines[0], QStringLiteral("segmented 2 bundle(s) with the hmm aligner; 1 failed"));
    EXPECT_TRUE(lines[1].startsWith(QStringLiteral("msajc999: ")));
    EXPECT_TRUE(lines[1].contains(QStringLiteral("no bundle msajc999"))) << lines[1].toStdString();
    const auto* box = w.findChild<QMessageBox*>();
    ASSERT_NE(box, nullptr);
    EXPECT_EQ(box->text(), lines[0]);
    EXPECT_EQ(box->detailedText(), lines[1]);
    EXPECT_EQ(w.statusText(), lines[0]);
    EXPECT_GT(itemCount(file, "msajc003"), 40u);
    EXPECT_GT(itemCount(file, "msajc010"), 40u);
    // The shown bundle was read again, with its new tiers.
    EXPECT_NE(w.signalView()->tier(QStringLiteral("Phonetic")), nullptr);
    // Every boundary but each utterance's first has a confidence, least confident first.
    const int rows = w.review()->rowCount();
    ASSERT_GT(rows, 40);
    for (int i = 1; i < rows; ++i)
        EXPECT_LE(w.review()->boundary(i - 1).confidence, w.review()->boundary(i).confidence);
    // Choosing the least confident one shows it.
    ASSERT_TRUE(w.review()->choose(0));
    EXPECT_EQ(w.signalView()->bundle()->bundle.id, w.review()->boundary(0).bundleId);
    ASSERT_TRUE(w.signalView()->editor() != nullptr);
}

TEST_F(SegmentDialogTest, CancelAfterTheFirstBundleKeepsItAndLeavesTheOtherAsItWas) {
    std::string missing;
    if (!makeCorpus(&missing)) GTEST_SKIP() << "needs " << missing;
    MainWindow w;
    ASSERT_TRUE(w.openCorpus(file, false));
    int reports = 0;
    QObject::connect(
        w.job(), &BackgroundJob::progress, w.job(),
        [&](int, int, const QString&) {
            ++reports;
            w.job()->cancel();
        },
        Qt::DirectConnection);
    SegmentRequest r;
    r.prompts = prompts;
    ASSERT_TRUE(segmentThroughMenu(w, r));
    EXPECT_EQ(reports, 1);
    EXPECT_FALSE(w.lastJobOk());
    EXPECT_EQ(w.lastJobMessage(),
              QStringLiteral("Segment: cancelled; 1 bundle(s) written, 1 left as they were"));
    EXPECT_EQ(w.findChild<QMessageBox*>(), nullptr);
    EXPECT_GT(itemCount(file, "msajc003"), 40u);
    EXPECT_EQ(itemCount(file, "msajc010"), 0u);
}

TEST_F(SegmentDialogTest, ForceWithoutReplaceIsRefusedBeforeAnythingIsRead) {
    const fs::path corpusFile = dir / "c.prosodb";
    db::Corpus c = db::Corpus::create(corpusFile);
    SegmentRequest r;
    r.prompts = dir / "absent.tsv";
    r.force = true;
    std::atomic<bool> cancel{false};
    try {
        runSegmentRequest(
            c, r, [](std::size_t, std::size_t, const std::string&) {}, cancel);
        FAIL() << "force without replace was accepted";
    } catch (const schema::Error& e) {
        EXPECT_EQ(e.kind(), schema::ErrorKind::kInvalidArgument);
        EXPECT_EQ(e.where(), "segment, force");
    }
}

TEST_F(SegmentDialogTest, AMissingPromptListFailsAndChangesNothing) {
    std::string missing;
    if (!makeCorpus(&missing)) GTEST_SKIP() << "needs " << missing;
    MainWindow w;
    ASSERT_TRUE(w.openCorpus(file, false));
    SegmentRequest r;
    r.prompts = dir / "absent.tsv";
    ASSERT_TRUE(segmentThroughMenu(w, r));
    EXPECT_FALSE(w.lastJobOk());
    EXPECT_TRUE(w.lastJobMessage().contains("absent.tsv")) << w.lastJobMessage().toStdString();
    EXPECT_NE(w.findChild<QMessageBox*>(), nullptr);
    EXPECT_EQ(itemCount(file, "msajc003"), 0u);
    EXPECT_EQ(itemCount(file, "msajc010"), 0u);
}

}  // namespace
}  // namespace prosodb::studio
