// tests/studio/dialogs/analyse_dialog_test.cpp: Analyse › F0, intensity and formants…, offscreen:
// Praat's formant defaults, the options it hands the job, and the job run from the menu writing
// fm tracks whose settings carry the chosen ceiling (fixed, or per speaker from its sex).
#include "app/studio/dialogs/analyse_dialog.h"

#include <QAction>
#include <QDialogButtonBox>
#include <QPushButton>

#include <gtest/gtest.h>

#include "app/pipeline/import_audio.h"
#include "app/studio/jobs/background_job.h"
#include "app/studio/main_window.h"
#include "db/corpus.h"
#include "db/session_store.h"
#include "db/track_store.h"
#include "tests/studio/qt_app.h"
#include "tests/support/signals.h"
#include "tests/support/vowel_synth.h"

namespace prosodb::studio {
namespace {

class AnalyseDialogTest : public ::testing::Test {
protected:
    void SetUp() override {
        testing::ensureQtApp();
        file = dir / "a.prosodb";
        // Half a second of /a/ at 16 kHz from speaker kal.
        const std::vector<double> vowel = testing::synthVowels(
            {{0.5, 110, 100, {{700, 80}, {1200, 90}, {2500, 120}, {3500, 150}}, {}}}, 16000, 40.0);
        testing::writeAudio(dir / "a.wav", std::vector<float>(vowel.begin(), vowel.end()), 16000,
                            1);
        db::Corpus c = db::Corpus::create(file);
        pipeline::AudioImportOptions o;
        o.speaker = "kal";
        pipeline::importAudio(c, {dir / "a.wav"}, o);
    }

    void setSex(const std::string& sex) {
        db::Corpus c = db::Corpus::open(file);
        schema::Speaker s;
        s.name = "kal";
        s.metadata = "{\"sex\":\"" + sex + "\"}";
        c.sessions().setSpeakerMetadata(std::span(&s, 1), false);
    }

    // Opens the dialog from the menu, lets `fill` set it, accepts it and waits for the job;
    // the fm track's settings JSON ("" when there is none).
    std::string analyseThroughMenu(const std::function<void(AnalyseDialog&)>& fill) {
        MainWindow w;
        if (!w.openCorpus(file, false)) return "cannot open";
        QAction* action = w.findChild<QAction*>(QStringLiteral("analyse"));
        if (!action || action->text() != "F0, intensity and &formants…") return "no action";
        action->trigger();
        auto* dialog = w.findChild<AnalyseDialog*>();
        if (!dialog) return "no dialog";
        fill(*dialog);
        dialog->accept();
        if (!w.job()->wait(60000)) return "job did not end";
        for (int i = 0; i < 500 && w.lastJobMessage().isEmpty(); ++i)
            QApplication::processEvents(QEventLoop::AllEvents, 10);
        if (!w.lastJobOk()) return "failed: " + w.lastJobMessage().toStdString();
        db::Corpus c = db::Corpus::open(file, db::OpenMode::kReadOnly);
        const auto bundles = c.sessions().bundles();
        const auto fm = c.tracks().find(bundles.at(0).id, "fm");
        return fm ? fm->settings : std::string();
    }

    testing::TempDir dir;
    std::filesystem::path file;
};

TEST_F(AnalyseDialogTest, FormantSettingsStartAtPraatsDefaultsAndPerSpeaker) {
    AnalyseDialog dialog;
    const pipeline::AnalyseOptions o = dialog.options();
    EXPECT_FALSE(o.formants);
    EXPECT_EQ(o.formantSettings.timeStep, 0.0);
    EXPECT_EQ(o.formantSettings.maxFormants, 5.0);
    EXPECT_EQ(o.formantSettings.ceiling, 5500.0);
    EXPECT_EQ(o.formantSettings.windowLength, 0.025);
    EXPECT_EQ(o.formantSettings.preEmphasisFrom, 50.0);
    EXPECT_TRUE(o.speakerSettings);
    EXPECT_FALSE(o.formantCeilingGiven);
    EXPECT_FALSE(o.pitchRangeGiven);
    EXPECT_FALSE(o.replaceOtherFormants);
}

TEST_F(AnalyseDialogTest, TheOptionsRoundTripAndFormantsAloneEnableOk) {
    AnalyseDialog dialog;
    pipeline::AnalyseOptions o;
    o.f0 = o.intensity = false;
    o.formants = true;
    o.formantSettings.timeStep = 0.005;
    o.formantSettings.maxFormants = 4.5;
    o.formantSettings.ceiling = 5000;
    o.formantSettings.windowLength = 0.03;
    o.formantSettings.preEmphasisFrom = 100;
    o.formantCeilingGiven = true;
    o.replaceOtherFormants = true;
    dialog.setOptions(o);
    const pipeline::AnalyseOptions back = dialog.options();
    EXPECT_TRUE(back.formants);
    EXPECT_FALSE(back.f0);
    EXPECT_EQ(back.formantSettings.toJson(), o.formantSettings.toJson());
    EXPECT_TRUE(back.formantCeilingGiven);
    EXPECT_TRUE(back.replaceOtherFormants);
    auto* buttons = dialog.findChild<QDialogButtonBox*>();
    EXPECT_TRUE(buttons->button(QDialogButtonBox::Ok)->isEnabled());
    o.formants = false;
    dialog.setOptions(o);
    EXPECT_FALSE(buttons->button(QDialogButtonBox::Ok)->isEnabled());
}

TEST_F(AnalyseDialogTest, TheJobWritesAnFmTrackWithTheChosenCeiling) {
    setSex("m");  // A fixed ceiling wins over the speaker's 5000 Hz.
    const std::string settings = analyseThroughMenu([](AnalyseDialog& d) {
        pipeline::AnalyseOptions o = d.options();
        o.formants = true;
        o.formantSettings.ceiling = 4800;
        o.formantCeilingGiven = true;
        d.setOptions(o);
    });
    EXPECT_NE(settings.find("\"formant_ceiling\":4800"), std::string::npos) << settings;
    EXPECT_NE(settings.find("\"max_number_of_formants\":5"), std::string::npos) << settings;
}

TEST_F(AnalyseDialogTest, PerSpeakerTheCeilingComesFromTheSpeakersSex) {
    setSex("m");
    const std::string settings = analyseThroughMenu([](AnalyseDialog& d) {
        pipeline::AnalyseOptions o = d.options();
        o.formants = true;
        d.setOptions(o);
    });
    EXPECT_NE(settings.find("\"formant_ceiling\":5000"), std::string::npos) << settings;
}

}  // namespace
}  // namespace prosodb::studio
