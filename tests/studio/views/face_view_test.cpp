// tests/studio/views/face_view_test.cpp: the face view in the main window, offscreen: it follows
// the cursor and playback, and paints measured and fitted markers.
#include "app/studio/views/face_view.h"

#include <QAction>
#include <QDockWidget>
#include <QImage>
#include <QMenu>
#include <QMenuBar>
#include <memory>

#include <gtest/gtest.h>

#include "app/studio/audio_player.h"
#include "app/studio/main_window.h"
#include "app/studio/models/time_axis.h"
#include "app/studio/panels/synthetic_banner.h"
#include "app/studio/views/signal_view.h"
#include "db/take_store.h"
#include "tests/studio/face_corpus.h"
#include "tests/studio/qt_app.h"

namespace prosodb::studio {
namespace {

class FaceViewTest : public ::testing::Test {
protected:
    void SetUp() override {
        testing::ensureQtApp();
        window = std::make_unique<MainWindow>();
        ASSERT_TRUE(window->openCorpus(testing::faceCorpus().file, false))
            << window->errorMessage().toStdString();
    }

    std::unique_ptr<MainWindow> window;
};

// Pixels of the colour (within `tolerance` per channel, 40 so that antialiased edges count) in
// the view as painted, in its rows [0, rows) (all when rows < 0).
int pixelsOf(FaceView* view, const QColor& colour, int rows = -1, int tolerance = 40) {
    const QImage image = view->grab().toImage();
    int count = 0;
    for (int y = 0; y < (rows < 0 ? image.height() : rows); ++y) {
        for (int x = 0; x < image.width(); ++x) {
            const QColor c = image.pixelColor(x, y);
            if (std::abs(c.red() - colour.red()) < tolerance &&
                std::abs(c.green() - colour.green()) < tolerance &&
                std::abs(c.blue() - colour.blue()) < tolerance)
                ++count;
        }
    }
    return count;
}

TEST_F(FaceViewTest, TheDockIsShownForACorpusWithMotionCaptureAndTheViewMenuTogglesIt) {
    window->show();
    EXPECT_TRUE(window->faceDock()->isVisible());
    EXPECT_TRUE(window->faceDock()->toggleViewAction()->isChecked());
    EXPECT_FALSE(window->faceDock()->isHidden());
    QAction* toggle = nullptr;
    for (QAction* menu : window->menuBar()->actions()) {
        if (!menu->menu()) continue;
        for (QAction* a : menu->menu()->actions()) {
            if (a == window->faceDock()->toggleViewAction()) toggle = a;
        }
    }
    ASSERT_NE(toggle, nullptr);
    toggle->trigger();
    EXPECT_FALSE(window->faceDock()->isVisible());
    toggle->trigger();
    EXPECT_TRUE(window->faceDock()->isVisible());
}

TEST_F(FaceViewTest, TheViewFollowsTheSignalViewsCursor) {
    ASSERT_TRUE(window->openBundle(testing::faceCorpus().talk));
    FaceView* face = window->faceView();
    ASSERT_TRUE(face->frames().hasFit());
    EXPECT_EQ(face->current().frame, 0);  // No cursor and no selection: the first frame.
    window->signalView()->axis()->setCursor(0.15);
    EXPECT_EQ(face->current().frame, *face->frames().frameAt(0.15));
    window->signalView()->axis()->setCursor(0.48);
    EXPECT_EQ(face->current().frame, *face->frames().frameAt(0.48));
    EXPECT_NE(*face->frames().frameAt(0.48), *face->frames().frameAt(0.15));
    EXPECT_TRUE(face->caption().contains(QStringLiteral("frame %1 ").arg(face->current().frame)))
        << face->caption().toStdString();
    EXPECT_TRUE(face->caption().contains(QStringLiteral("marker error")))
        << face->caption().toStdString();
    EXPECT_TRUE(face->caption().contains(QStringLiteral("head-pose correction undone")))
        << face->caption().toStdString();
}

TEST_F(FaceViewTest, WithoutACursorTheViewShowsTheMiddleOfTheSelection) {
    ASSERT_TRUE(window->openBundle(testing::faceCorpus().talk));
    window->signalView()->showSpan(0.38, 0.58);
    EXPECT_EQ(window->faceView()->current().frame, *window->faceView()->frames().frameAt(0.48));
}

TEST_F(FaceViewTest, TheViewFollowsThePlaybackPosition) {
    ASSERT_TRUE(window->openBundle(testing::faceCorpus().talk));
    FaceView* face = window->faceView();
    // What the player reports while it plays (its positionChanged), without an audio device.
    emit window->signalView()->player()->positionChanged(0.62);
    EXPECT_EQ(face->current().frame, *face->frames().frameAt(0.62));
    emit window->signalView()->player()->positionChanged(0.2);
    EXPECT_EQ(face->current().frame, *face->frames().frameAt(0.2));
}

TEST_F(FaceViewTest, ACursorOutsideTheTakeShowsNoFrameAndSaysWhere) {
    ASSERT_TRUE(window->openBundle(testing::faceCorpus().talk));
    FaceView* face = window->faceView();
    face->setTime(face->frames().endTime() + 1.0);
    EXPECT_FALSE(face->current().valid());
    EXPECT_TRUE(face->caption().contains(QStringLiteral("outside the take")))
        << face->caption().toStdString();
}

TEST_F(FaceViewTest, ThePaintedViewHasMeasuredAndFittedMarkers) {
    ASSERT_TRUE(window->openBundle(testing::faceCorpus().talk));
    FaceView* face = window->faceView();
    face->resize(480, 760);
    face->setTime(0.48);
    // The upper half holds the whole-face panels only (the parameter bars are at the bottom).
    EXPECT_GT(pixelsOf(face, FaceView::kMeasuredColour, 380), 300);
    EXPECT_GT(pixelsOf(face, FaceView::kFittedColour, 380), 300);
}

TEST_F(FaceViewTest, ABundleWithoutAFitPaintsNoFittedMarkers) {
    ASSERT_TRUE(window->openBundle(testing::faceCorpus().aligned));
    FaceView* face = window->faceView();
    face->resize(480, 760);
    face->setTime(0.48);
    EXPECT_GT(pixelsOf(face, FaceView::kMeasuredColour), 300);
    // The legend's hollow square is the only fitted colour left.
    EXPECT_LT(pixelsOf(face, FaceView::kFittedColour), 60);
    EXPECT_TRUE(face->caption().contains(QStringLiteral("no fit")))
        << face->caption().toStdString();
}

TEST_F(FaceViewTest, ABundleWithoutATakeSaysSo) {
    ASSERT_TRUE(window->openBundle(testing::faceCorpus().silent));
    EXPECT_TRUE(window->faceView()->caption().contains(QStringLiteral("no motion capture")))
        << window->faceView()->caption().toStdString();
    EXPECT_FALSE(window->faceView()->current().valid());
}

TEST_F(FaceViewTest, AFitOfASynthesisedTakeIsShownUnderTheSyntheticBanner) {
    ASSERT_TRUE(window->openBundle(testing::faceCorpus().talk));
    FaceView* face = window->faceView();
    ASSERT_TRUE(face->frames().hasFit());
    EXPECT_TRUE(face->syntheticBanner().startsWith(kSyntheticMarker))
        << face->syntheticBanner().toStdString();
    EXPECT_TRUE(face->syntheticBanner().contains("prosodb synth-mocap"))
        << face->syntheticBanner().toStdString();
    face->resize(480, 760);
    EXPECT_GT(pixelsOf(face, kSyntheticBackground, 60, 4), 4000);
}

TEST_F(FaceViewTest, AnAlignedSynthesisedTakeWithoutAFitIsShownUnderTheBannerToo) {
    ASSERT_TRUE(window->openBundle(testing::faceCorpus().aligned));
    EXPECT_FALSE(window->faceView()->frames().hasFit());
    EXPECT_TRUE(window->faceView()->syntheticBanner().startsWith(kSyntheticMarker))
        << window->faceView()->syntheticBanner().toStdString();
}

TEST(FaceViewCaptureTest, ATakeWithoutTheSyntheticMarkHasNoBanner) {
    testing::ensureQtApp();
    testing::TempDir dir;
    db::Corpus corpus = db::Corpus::create(dir / "c.prosodb");
    testing::writeAudio(dir / "capture.wav", testing::sine(200, 16000, 16000 * 9 / 10), 16000, 1);
    const schema::Bundle bundle =
        pipeline::importAudio(corpus, {dir / "capture.wav"}, pipeline::AudioImportOptions{})
            .front();
    // The face corpus's raw take as a capture system would have stored it: without the mark.
    db::Corpus face = db::Corpus::open(testing::faceCorpus().file, db::OpenMode::kReadOnly);
    schema::MocapTake take =
        face.takes().get(*face.takes().get(testing::faceCorpus().alignedTake).sourceTakeId);
    take.bundleId = bundle.id;
    take.settings = "{}";
    corpus.takes().add(take);
    FaceView view;
    view.setBundle(corpus, bundle.id);
    view.resize(480, 760);
    ASSERT_TRUE(view.frames().hasTake());
    EXPECT_TRUE(view.syntheticBanner().isEmpty()) << view.syntheticBanner().toStdString();
    EXPECT_EQ(pixelsOf(&view, kSyntheticBackground, 60, 4), 0);
}

}  // namespace
}  // namespace prosodb::studio
