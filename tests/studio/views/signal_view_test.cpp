// tests/studio/views/signal_view_test.cpp: the signal view's mouse handling and playback refusal.
#include "app/studio/views/signal_view.h"

#include <QMouseEvent>
#include <QWheelEvent>

#include <gtest/gtest.h>

#include "app/studio/audio_player.h"
#include "app/studio/main_window.h"
#include "app/studio/views/layers/waveform_layer.h"
#include "tests/studio/qt_app.h"

namespace prosodb::studio {
namespace {

class SignalViewTest : public ::testing::Test {
protected:
    void SetUp() override { testing::ensureQtApp(); }

    static void mouse(QWidget* w, QEvent::Type type, double x, Qt::MouseButtons buttons) {
        const QPointF at(x, w->height() / 2.0);
        QMouseEvent e(type, at, w->mapToGlobal(at), Qt::LeftButton, buttons, Qt::NoModifier);
        QApplication::sendEvent(w, &e);
    }
};

TEST_F(SignalViewTest, DraggingOnALayerSelectsTheTimesUnderThePointer) {
    PROSODB_AE_CORPUS(ae);
    MainWindow w;
    w.resize(1000, 800);
    w.show();
    ASSERT_TRUE(w.openCorpus(ae, false));
    ASSERT_TRUE(w.openBundleByName("msajc003"));
    WaveformLayer* layer = w.signalView()->waveform();
    const int width = layer->width();
    ASSERT_GT(width, 100);
    const double duration = w.signalView()->axis()->duration();
    mouse(layer, QEvent::MouseButtonPress, width * 0.25, Qt::LeftButton);
    mouse(layer, QEvent::MouseMove, width * 0.5, Qt::LeftButton);
    mouse(layer, QEvent::MouseButtonRelease, width * 0.5, Qt::NoButton);
    ASSERT_TRUE(w.signalView()->axis()->selection());
    EXPECT_NEAR(w.signalView()->axis()->selection()->start, duration * 0.25, duration / width);
    EXPECT_NEAR(w.signalView()->axis()->selection()->end, duration * 0.5, duration / width);
    // A click without dragging clears it and puts the cursor there.
    mouse(layer, QEvent::MouseButtonPress, width * 0.75, Qt::LeftButton);
    mouse(layer, QEvent::MouseButtonRelease, width * 0.75, Qt::NoButton);
    EXPECT_FALSE(w.signalView()->axis()->selection());
    ASSERT_TRUE(w.signalView()->axis()->cursor());
    EXPECT_NEAR(*w.signalView()->axis()->cursor(), duration * 0.75, duration / width);
}

TEST_F(SignalViewTest, TheWheelZoomsAroundThePointer) {
    PROSODB_AE_CORPUS(ae);
    MainWindow w;
    w.resize(1000, 800);
    w.show();
    ASSERT_TRUE(w.openCorpus(ae, false));
    ASSERT_TRUE(w.openBundleByName("msajc003"));
    WaveformLayer* layer = w.signalView()->waveform();
    TimeAxis* axis = w.signalView()->axis();
    const double x = layer->width() * 0.3;
    const double anchor = axis->timeAt(x, layer->width());
    const double before = axis->visible().length();
    const QPointF at(x, 10);
    QWheelEvent e(at, layer->mapToGlobal(at), QPoint(), QPoint(0, 120), Qt::NoButton,
                  Qt::NoModifier, Qt::NoScrollPhase, false);
    QApplication::sendEvent(layer, &e);
    EXPECT_NEAR(axis->visible().length(), before * 0.8, 1e-9);
    EXPECT_NEAR(axis->timeAt(x, layer->width()), anchor, 1e-9);
}

TEST_F(SignalViewTest, PlaybackWithoutAudioIsRefused) {
    AudioPlayer player;
    EXPECT_FALSE(player.play(0, 1));
    EXPECT_FALSE(player.playing());
    EXPECT_FALSE(player.position());
}

}  // namespace
}  // namespace prosodb::studio

namespace prosodb::studio {
namespace {

// A bundle of one second with F0, a lip-aperture measure and two fitted parameters.
BundleData bundleWithCurves() {
    BundleData d;
    d.bundle.name = "b";
    d.bundle.sessionName = "s";
    d.bundle.sampleRate = 16000;
    d.bundle.samples = 16000;
    d.mono.assign(16000, 0.0f);
    auto track = [](const std::string& name, const std::string& algorithm) {
        schema::Track t;
        t.name = name;
        t.algorithm = algorithm;
        t.frameRate = 100;
        t.values.assign(100, 1.0);
        return t;
    };
    d.tracks = {track("f0", "praat-ac"), track("take-aligned.lip_aperture", "mocap-distance"),
                track("param:OPEN_JAW", "rig-fit-lm"), track("param:L_ZYG", "rig-fit-lm")};
    return d;
}

TEST(SignalViewCurvesTest, TheDefaultCurvesShowF0TheMeasuresAndTheJawOpeningButNotEveryParameter) {
    testing::ensureQtApp();
    SignalView view;
    view.setBundle(bundleWithCurves());
    ASSERT_EQ(view.trackLayers().size(), 3u);  // f0, the lip aperture, OPEN_JAW; not L_ZYG.
}

TEST(SignalViewCurvesTest, ChosenPatternsReLayTheOpenBundle) {
    testing::ensureQtApp();
    SignalView view;
    view.setBundle(bundleWithCurves());
    view.setCurvePatterns({"param:*"});
    EXPECT_EQ(view.trackLayers().size(), 2u);
    view.setCurvePatterns({"nothing"});
    EXPECT_TRUE(view.trackLayers().empty());
}

}  // namespace
}  // namespace prosodb::studio
