// tests/studio/dialogs/spectrogram_dialog_test.cpp: the spectrogram settings dialog's checks, its
// presets, the settings kept in QSettings, and View › Spectrogram settings… reaching the layer.
#include "app/studio/dialogs/spectrogram_dialog.h"

#include <QAction>
#include <QCheckBox>
#include <QLabel>
#include <QLineEdit>
#include <QMenuBar>
#include <QPushButton>
#include <QSettings>

#include <gtest/gtest.h>

#include "app/studio/main_window.h"
#include "app/studio/views/layers/spectrogram_layer.h"
#include "app/studio/views/signal_view.h"
#include "tests/studio/qt_app.h"
#include "tests/support/temp_dir.h"

namespace prosodb::studio {
namespace {

class SpectrogramDialogTest : public ::testing::Test {
protected:
    void SetUp() override { testing::ensureQtApp(); }

    static QLineEdit* field(QDialog& d, const char* name) {
        auto* e = d.findChild<QLineEdit*>(QString::fromLatin1(name));
        EXPECT_NE(e, nullptr) << name;
        return e;
    }
};

TEST_F(SpectrogramDialogTest, ShowsTheCurrentSettingsAndReturnsTheEditedOnes) {
    SpectrogramSettings current;
    current.viewToHz = 8000;
    SpectrogramDialog d(current);
    EXPECT_EQ(field(d, "viewToHz")->text(), QStringLiteral("8000"));
    EXPECT_EQ(field(d, "windowSeconds")->text(), QStringLiteral("0.005"));
    EXPECT_EQ(field(d, "dynamicRangeDb")->text(), QStringLiteral("70"));
    EXPECT_EQ(field(d, "preEmphasisDb")->text(), QStringLiteral("6"));
    EXPECT_FALSE(field(d, "maximumDb")->isEnabled()) << "autoscaling is on";
    field(d, "dynamicRangeDb")->setText(QStringLiteral("50"));
    d.findChild<QCheckBox*>(QStringLiteral("autoscaling"))->setChecked(false);
    EXPECT_TRUE(field(d, "maximumDb")->isEnabled());
    field(d, "maximumDb")->setText(QStringLiteral("90"));
    d.findChild<QPushButton*>(QStringLiteral("narrowBand"))->click();
    EXPECT_EQ(field(d, "windowSeconds")->text(), QStringLiteral("0.03"));
    d.accept();
    EXPECT_EQ(d.result(), QDialog::Accepted);
    EXPECT_EQ(d.settings().viewToHz, 8000);
    EXPECT_EQ(d.settings().windowSeconds, 0.03);
    EXPECT_EQ(d.settings().dynamicRangeDb, 50);
    EXPECT_FALSE(d.settings().autoscaling);
    EXPECT_EQ(d.settings().maximumDb, 90);
    d.findChild<QPushButton*>(QStringLiteral("wideBand"))->click();
    EXPECT_EQ(field(d, "windowSeconds")->text(), QStringLiteral("0.005"));
}

TEST_F(SpectrogramDialogTest, InvalidValuesAreRefusedWithAMessageAndTheDialogStaysOpen) {
    const std::pair<const char*, const char*> bad[] = {
        {"windowSeconds", "0"},  {"windowSeconds", "abc"}, {"viewToHz", "-5000"},
        {"dynamicRangeDb", "0"}, {"preEmphasisDb", "100"}, {"maximumDb", "nan"}};
    for (const auto& [name, text] : bad) {
        SpectrogramDialog d{SpectrogramSettings{}};
        d.show();
        field(d, name)->setText(QString::fromLatin1(text));
        d.accept();
        EXPECT_TRUE(d.isVisible()) << name << " = " << text;
        EXPECT_NE(d.result(), QDialog::Accepted) << name << " = " << text;
        EXPECT_FALSE(d.errorText().isEmpty()) << name << " = " << text;
        EXPECT_EQ(d.settings(), SpectrogramSettings{}) << "nothing taken from a refused OK";
    }
    SpectrogramDialog d{SpectrogramSettings{}};
    field(d, "windowSeconds")->setText(QStringLiteral("0"));
    d.accept();
    EXPECT_TRUE(d.errorText().contains(QStringLiteral("window length 0 s")))
        << d.errorText().toStdString();
}

TEST_F(SpectrogramDialogTest, SettingsAreKeptAndReadBackAndBadStoredOnesFallBackToTheDefaults) {
    testing::TempDir dir;
    const QString file = QString::fromStdString((dir / "studio.ini").string());
    SpectrogramSettings s;
    s.viewToHz = 6500;
    s.windowSeconds = 0.03;
    s.dynamicRangeDb = 55;
    s.autoscaling = false;
    s.maximumDb = 95;
    s.preEmphasisDb = 3;
    {
        QSettings store(file, QSettings::IniFormat);
        saveSpectrogramSettings(store, s);
    }
    QSettings store(file, QSettings::IniFormat);
    EXPECT_EQ(loadSpectrogramSettings(store), s);
    store.setValue(QStringLiteral("spectrogram/windowSeconds"), -1.0);
    EXPECT_EQ(loadSpectrogramSettings(store), SpectrogramSettings{});
    QSettings empty(QString::fromStdString((dir / "none.ini").string()), QSettings::IniFormat);
    EXPECT_EQ(loadSpectrogramSettings(empty), SpectrogramSettings{});
}

TEST_F(SpectrogramDialogTest, TheViewMenuDialogAppliesToTheOpenBundleAtOnce) {
    PROSODB_AE_CORPUS(ae);
    // The user's settings are not touched: QSettings' user scope moves to a folder of the test
    // run (for the rest of it; QSettings caches its paths, so QStandardPaths' test mode comes
    // too late once another test has read a setting).
    static testing::TempDir settingsDir;
    QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope,
                       QString::fromStdString(settingsDir.path().string()));
    MainWindow w;
    w.resize(1000, 800);
    w.show();
    ASSERT_TRUE(w.openCorpus(ae, false));
    ASSERT_TRUE(w.openBundleByName("msajc003"));
    QAction* action = nullptr;
    for (QAction* menu : w.menuBar()->actions()) {
        if (!menu->menu()) continue;
        for (QAction* a : menu->menu()->actions())
            if (a->text().startsWith(QStringLiteral("&Spectrogram settings"))) action = a;
    }
    ASSERT_NE(action, nullptr);
    action->trigger();
    auto* d = w.findChild<SpectrogramDialog*>();
    ASSERT_NE(d, nullptr);
    d->findChild<QPushButton*>(QStringLiteral("narrowBand"))->click();
    field(*d, "viewToHz")->setText(QStringLiteral("4000"));
    d->accept();
    SpectrogramLayer* layer = w.signalView()->spectrogram();
    ASSERT_NE(layer, nullptr);
    EXPECT_EQ(layer->settings().windowSeconds, 0.03);
    EXPECT_EQ(layer->settings().viewToHz, 4000);
    EXPECT_TRUE(layer->hasFormants()) << "ae's bundles have fm";
    EXPECT_TRUE(layer->showFormants());
    // The next bundle gets them too, and so does the next session.
    ASSERT_TRUE(w.openBundleByName("msajc010"));
    EXPECT_EQ(w.signalView()->spectrogram()->settings().windowSeconds, 0.03);
    QSettings store(kSettingsOrganisation, kSettingsApplication);
    EXPECT_EQ(loadSpectrogramSettings(store).viewToHz, 4000);
    store.sync();
    EXPECT_TRUE(std::filesystem::exists(settingsDir / "prosodb/prosodb-studio.conf"));
}

}  // namespace
}  // namespace prosodb::studio
