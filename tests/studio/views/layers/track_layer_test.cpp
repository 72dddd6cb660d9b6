// tests/studio/views/layers/track_layer_test.cpp: correcting F0 in the signal view, offscreen, on a
// private copy of the analysed ae corpus: frames selected by dragging and deleted with Delete, a
// point dragged to a new value, Edit › Undo and Redo through the shared edit log.
#include "app/studio/views/layers/track_layer.h"

#include <QMouseEvent>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "app/studio/main_window.h"
#include "app/studio/views/boundary_editor.h"
#include "app/studio/views/signal_view.h"
#include "db/corpus.h"
#include "db/edit_log.h"
#include "db/track_store.h"
#include "tests/studio/qt_app.h"

namespace prosodb::studio {
namespace {

namespace fs = std::filesystem;

class TrackLayerEditTest : public ::testing::Test {
protected:
    void SetUp() override {
        testing::ensureQtApp();
        corpus = testing::aeCorpusCopy("trackfix");
        if (corpus.empty())
            GTEST_SKIP() << "needs ../shared/data/emu-ae/ae_emuDB, which is not there";
        window = std::make_unique<MainWindow>();
        window->resize(1400, 900);
        window->show();
        ASSERT_TRUE(window->openCorpus(corpus, false)) << window->errorMessage().toStdString();
        ASSERT_TRUE(window->openBundleByName("msajc003"));
        view()->showSpan(0.60, 0.90);
        for (TrackLayer* layer : view()->trackLayers())
            if (layer->track().name == "f0") f0 = layer;
        ASSERT_NE(f0, nullptr) << "no f0 layer";
        original = f0->track().values;
    }

    void TearDown() override {
        window.reset();
        testing::removeCorpusCopy(corpus);
    }

    SignalView* view() const { return window->signalView(); }

    // The f0 track as stored now, read through a corpus of its own.
    schema::Track storedF0(std::optional<std::int64_t> version = std::nullopt) const {
        db::Corpus c = db::Corpus::open(corpus, db::OpenMode::kReadOnly);
        const schema::RowId bundle = view()->bundle()->bundle.id;
        return version ? *c.tracks().find(bundle, "f0", *version) : *c.tracks().find(bundle, "f0");
    }

    double xOf(double seconds) const { return view()->axis()->xAt(seconds, f0->width()); }

    static void mouse(QWidget* w, QEvent::Type type, QPointF at, Qt::MouseButtons buttons) {
        const Qt::MouseButton button = type == QEvent::MouseMove ? Qt::NoButton : Qt::LeftButton;
        QMouseEvent e(type, at, w->mapToGlobal(at), button, buttons, Qt::NoModifier);
        QApplication::sendEvent(w, &e);
    }

    // Drags along the layer's top edge, above every point, from one time to another.
    void selectFrames(double from, double to) {
        mouse(f0, QEvent::MouseButtonPress, {xOf(from), 0}, Qt::LeftButton);
        mouse(f0, QEvent::MouseMove, {xOf((from + to) / 2), 0}, Qt::LeftButton);
        mouse(f0, QEvent::MouseMove, {xOf(to), 0}, Qt::LeftButton);
        mouse(f0, QEvent::MouseButtonRelease, {xOf(to), 0}, Qt::NoButton);
    }

    // A voiced frame in view, well inside it.
    std::int64_t voicedFrame() const {
        const schema::Track& t = f0->track();
        for (std::int64_t k = 0; k < t.frames(); ++k) {
            const double time = t.startTime + static_cast<double>(k) / t.frameRate;
            if (time > 0.65 && time < 0.85 && t.values[static_cast<std::size_t>(k)] > 0) return k;
        }
        return -1;
    }

    fs::path corpus;
    std::unique_ptr<MainWindow> window;
    TrackLayer* f0 = nullptr;
    std::vector<double> original;
};

TEST_F(TrackLayerEditTest, SelectedFramesDeletedWithDeleteBecomeANewVersion) {
    selectFrames(0.70, 0.75);
    ASSERT_TRUE(f0->frameSelection().has_value());
    testing::pressKey(view(), Qt::Key_Delete);
    const schema::Track t = storedF0();
    EXPECT_EQ(t.version, 1);
    EXPECT_EQ(f0->track().version, 1);
    std::size_t deleted = 0;
    for (std::int64_t k = 0; k < t.frames(); ++k) {
        const double time = t.startTime + static_cast<double>(k) / t.frameRate;
        const auto i = static_cast<std::size_t>(k);
        if (time >= 0.7005 && time <= 0.7495) {
            EXPECT_EQ(t.values[i], 0.0) << "frame " << k;
            deleted += original[i] > 0;
        } else if (time < 0.699 || time > 0.751) {
            EXPECT_EQ(t.values[i], original[i]) << "frame " << k;
        }
    }
    EXPECT_GT(deleted, 0u) << "the range had no voiced frame to delete";
    EXPECT_EQ(storedF0(0).values, original);
    EXPECT_TRUE(f0->title().contains("corrected"));
}

TEST_F(TrackLayerEditTest, UndoRestoresTheTrackAndRedoTheCorrection) {
    selectFrames(0.70, 0.75);
    testing::pressKey(view(), Qt::Key_Delete);
    ASSERT_EQ(storedF0().version, 1);
    ASSERT_TRUE(view()->editor()->undo());
    EXPECT_EQ(storedF0().version, 0);
    EXPECT_EQ(f0->track().version, 0);
    EXPECT_EQ(f0->track().values, original);
    ASSERT_TRUE(view()->editor()->redo());
    EXPECT_EQ(f0->track().version, 1);
    EXPECT_NE(f0->track().values, original);
}

TEST_F(TrackLayerEditTest, ADraggedPointTakesTheValueWhereItIsDropped) {
    const std::int64_t k = voicedFrame();
    ASSERT_GE(k, 0) << "no voiced frame in view";
    const schema::Track& t = f0->track();
    const double time = t.startTime + static_cast<double>(k) / t.frameRate;
    const QPointF at(xOf(time), f0->yOf(t.values[static_cast<std::size_t>(k)]));
    ASSERT_EQ(f0->pointNear(at.x(), at.y()), k);
    const QPointF to(at.x(), at.y() - 12);
    const double expected = f0->valueAt(to.y());
    mouse(f0, QEvent::MouseButtonPress, at, Qt::LeftButton);
    mouse(f0, QEvent::MouseMove, {at.x(), at.y() - 6}, Qt::LeftButton);
    mouse(f0, QEvent::MouseMove, to, Qt::LeftButton);
    mouse(f0, QEvent::MouseButtonRelease, to, Qt::NoButton);
    const schema::Track stored = storedF0();
    EXPECT_EQ(stored.version, 1);
    EXPECT_NEAR(stored.values[static_cast<std::size_t>(k)], expected, 1e-9);
    EXPECT_GT(expected, original[static_cast<std::size_t>(k)]);
    EXPECT_EQ(f0->track().values[static_cast<std::size_t>(k)],
              stored.values[static_cast<std::size_t>(k)]);
    db::Corpus c = db::Corpus::open(corpus, db::OpenMode::kReadOnly);
    EXPECT_EQ(c.editLog().entries().back().operation, "track-set-value");
}

TEST_F(TrackLayerEditTest, DeleteWithoutASelectionInTheLayerEditsNoTrack) {
    testing::pressKey(view(), Qt::Key_Delete);
    EXPECT_EQ(storedF0().version, 0);
}

}  // namespace
}  // namespace prosodb::studio
