// tests/studio/views/boundary_editor_test.cpp: editing in the signal view, offscreen, on a private
// copy of the ae corpus: drags, snaps, keys, refusals, undo/redo across a reopen, the history dock,
// and the same edits by the CLI giving the same corpus.
#include "app/studio/views/boundary_editor.h"

#include <QAction>
#include <QMenuBar>
#include <QMouseEvent>
#include <QTreeWidget>
#include <atomic>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "app/studio/main_window.h"
#include "app/studio/panels/edit_history_panel.h"
#include "app/studio/views/layers/tier_layer.h"
#include "app/studio/views/signal_view.h"
#include "db/corpus.h"
#include "db/edit_log.h"
#include "db/hierarchy_store.h"
#include "db/session_store.h"
#include "tests/studio/qt_app.h"
#include "tests/support/cli_runner.h"

namespace prosodb::studio {
namespace {

namespace fs = std::filesystem;
using testing::pressKey;

// From msajc003_annot.json: Phonetic 147 "V", the first phone, spans samples 3749..5138 and
// 148 "m" follows at 5139; Word "amongst" starts with 147; Tone 181 "H*" is at sample 8382.
constexpr std::int64_t kV = 147;
constexpr std::int64_t kVStart = 3749;

class BoundaryEditorTest : public ::testing::Test {
protected:
    void SetUp() override {
        testing::ensureQtApp();
        corpus = testing::aeCorpusCopy("edit");
        if (corpus.empty())
            GTEST_SKIP() << "needs ../shared/data/emu-ae/ae_emuDB, which is not there";
        window = std::make_unique<MainWindow>();
        openWindow();
    }

    void TearDown() override {
        window.reset();
        testing::removeCorpusCopy(corpus);
    }

    void openWindow() {
        window->resize(1400, 900);
        window->show();
        ASSERT_TRUE(window->openCorpus(corpus, false)) << window->errorMessage().toStdString();
        ASSERT_TRUE(window->openBundleByName("msajc003"));
        view()->showSpan(0.15, 0.30);
    }

    void reopen() {
        window = std::make_unique<MainWindow>();
        openWindow();
    }

    SignalView* view() const { return window->signalView(); }
    BoundaryEditor* editor() const { return view()->editor(); }
    TierLayer* tier(const char* level) const { return view()->tier(QString::fromLatin1(level)); }

    double xOf(TierLayer* t, double seconds) const {
        return view()->axis()->xAt(seconds, t->width());
    }
    double secondsAtX(TierLayer* t, double x) const {
        return view()->axis()->timeAt(x, t->width());
    }

    static void mouse(QWidget* w,
                      QEvent::Type type,
                      double x,
                      Qt::MouseButtons buttons,
                      Qt::KeyboardModifiers modifiers = Qt::NoModifier) {
        const QPointF at(x, w->height() / 2.0);
        const Qt::MouseButton button = type == QEvent::MouseMove ? Qt::NoButton : Qt::LeftButton;
        QMouseEvent e(type, at, w->mapToGlobal(at), button, buttons, modifiers);
        QApplication::sendEvent(w, &e);
    }

    // Hovers over the boundary at `seconds` on the tier, then drags it to x + dx pixels.
    void drag(TierLayer* t,
              double seconds,
              double dx,
              Qt::KeyboardModifiers modifiers = Qt::NoModifier) {
        const double x = xOf(t, seconds);
        mouse(t, QEvent::MouseMove, x + 1, Qt::NoButton);
        mouse(t, QEvent::MouseButtonPress, x + 1, Qt::LeftButton);
        mouse(t, QEvent::MouseMove, x + dx / 2, Qt::LeftButton);
        mouse(t, QEvent::MouseMove, x + dx, Qt::LeftButton);
        mouse(t, QEvent::MouseButtonRelease, x + dx, Qt::NoButton, modifiers);
    }

    // The item as stored, read through a corpus of its own (not the studio's connection).
    schema::Item stored(const std::string& level, std::int64_t localId) const {
        db::Corpus c = db::Corpus::open(corpus, db::OpenMode::kReadOnly);
        const schema::RowId bundle = view()->bundle()->bundle.id;
        for (const schema::Item& i : c.hierarchy().items(bundle, level)) {
            if (i.localId == localId) return i;
        }
        ADD_FAILURE() << "no " << level << " item " << localId;
        return {};
    }

    std::size_t logSize() const {
        return db::Corpus::open(corpus, db::OpenMode::kReadOnly).editLog().entries().size();
    }

    static double boundarySeconds(std::int64_t sample) {
        return (static_cast<double>(sample) - 0.5) / 20000.0;
    }

    QAction* editAction(const QString& text) const {
        for (QAction* menu : window->menuBar()->actions()) {
            if (!menu->menu()) continue;
            for (QAction* a : menu->menu()->actions()) {
                if (a->text() == text) return a;
            }
        }
        ADD_FAILURE() << "no action " << text.toStdString();
        return nullptr;
    }

    fs::path corpus;
    std::unique_ptr<MainWindow> window;
};

TEST_F(BoundaryEditorTest, TheBoundaryNearestTheMouseIsPreselected) {
    TierLayer* phonetic = tier("Phonetic");
    ASSERT_NE(phonetic, nullptr);
    mouse(phonetic, QEvent::MouseMove, xOf(phonetic, boundarySeconds(kVStart)) + 2, Qt::NoButton);
    ASSERT_TRUE(editor()->preselected());
    EXPECT_EQ(editor()->preselected()->sample, kVStart);
    EXPECT_EQ(editor()->preselected()->right, kV);
    EXPECT_FALSE(editor()->preselected()->left);  // The silence before V is no segment.
    // Its end is shared with m.
    mouse(phonetic, QEvent::MouseMove, xOf(phonetic, boundarySeconds(5139)) - 2, Qt::NoButton);
    ASSERT_TRUE(editor()->preselected());
    EXPECT_EQ(editor()->preselected()->left, kV);
    EXPECT_EQ(editor()->preselected()->right, kV + 1);
    // Far from any boundary (mid-segment), nothing is.
    mouse(phonetic, QEvent::MouseMove, xOf(phonetic, boundarySeconds(4400)), Qt::NoButton);
    EXPECT_FALSE(editor()->preselected());
}

TEST_F(BoundaryEditorTest, DraggingABoundaryStoresItAndTheWordAndTheTiersFollow) {
    TierLayer* phonetic = tier("Phonetic");
    const double x = xOf(phonetic, boundarySeconds(kVStart));
    const std::int64_t expected =
        editor()->sampleAt(schema::LevelType::kSegment, secondsAtX(phonetic, x + 40));
    drag(phonetic, boundarySeconds(kVStart), 40);
    ASSERT_GT(expected, kVStart + 100);  // 40 pixels at about 4 samples a pixel.
    EXPECT_EQ(*stored("Phonetic", kV).sampleStart, expected);
    EXPECT_EQ(*stored("Phonetic", kV).sampleStart + *stored("Phonetic", kV).sampleDur,
              5138);  // Its end stays.
    // The view shows the store: the Phonetic and Word tiers took their times again.
    auto shownStart = [](TierLayer* t, const QString& label) {
        for (const TierItem& i : t->items()) {
            if (i.label == label) return i.start;
        }
        return -1.0;
    };
    EXPECT_NEAR(shownStart(phonetic, "V"), boundarySeconds(expected), 1e-9);
    const auto word =
        tier("Word")->itemAt(boundarySeconds(expected) + 1e-4);  // "amongst", labelled C.
    ASSERT_TRUE(word);
    EXPECT_NEAR(word->start, boundarySeconds(expected), 1e-9);
    EXPECT_FALSE(tier("Word")->itemAt(boundarySeconds(kVStart) + 1e-4));
    EXPECT_EQ(logSize(), 1u);
}

TEST_F(BoundaryEditorTest, ACtrlDragSnapsToTheNearestZeroCrossing) {
    TierLayer* phonetic = tier("Phonetic");
    ASSERT_FALSE(view()->bundle()->mono.empty());
    const double x = xOf(phonetic, boundarySeconds(kVStart));
    const std::int64_t raw =
        editor()->sampleAt(schema::LevelType::kSegment, secondsAtX(phonetic, x + 30));
    drag(phonetic, boundarySeconds(kVStart), 30, Qt::ControlModifier);
    const std::int64_t s = *stored("Phonetic", kV).sampleStart;
    const auto& mono = view()->bundle()->mono;
    EXPECT_NE(mono[static_cast<std::size_t>(s - 1)] < 0, mono[static_cast<std::size_t>(s)] < 0);
    // No crossing lies nearer the released position.
    for (std::int64_t i = std::min(s, raw) + 1; i < std::max(s, raw); ++i) {
        if (std::abs(i - raw) < std::abs(s - raw)) {
            EXPECT_EQ(mono[static_cast<std::size_t>(i - 1)] < 0,
                      mono[static_cast<std::size_t>(i)] < 0)
                << i;
        }
    }
}

TEST_F(BoundaryEditorTest, TSnapsAToneToTheNearestPhoneticBoundaryAbove) {
    view()->showSpan(0.40, 0.44);
    TierLayer* tone = tier("Tone");
    ASSERT_NE(tone, nullptr);
    mouse(tone, QEvent::MouseMove, xOf(tone, 8382 / 20000.0), Qt::NoButton);
    ASSERT_TRUE(editor()->preselected());
    pressKey(view(), Qt::Key_T, QStringLiteral("t"));
    // The nearest Phonetic boundary, worked out from the stored segments.
    db::Corpus c = db::Corpus::open(corpus, db::OpenMode::kReadOnly);
    std::int64_t nearest = -1;
    for (const schema::Item& i : c.hierarchy().items(view()->bundle()->bundle.id, "Phonetic")) {
        for (std::int64_t b : {*i.sampleStart, *i.sampleStart + *i.sampleDur + 1}) {
            if (nearest < 0 || std::abs(b - 8382) < std::abs(nearest - 8382)) nearest = b;
        }
    }
    EXPECT_EQ(*stored("Tone", 181).samplePoint, nearest);
}

TEST_F(BoundaryEditorTest, ARefusedDragShowsWhyAndChangesNothing) {
    TierLayer* phonetic = tier("Phonetic");
    // Past the end of V (sample 5138): 1,600 samples at about 4 a pixel.
    drag(phonetic, boundarySeconds(kVStart), 420);
    EXPECT_TRUE(window->statusText().startsWith("Refused")) << window->statusText().toStdString();
    EXPECT_TRUE(window->statusText().contains("would cross or empty item 147"))
        << window->statusText().toStdString();
    EXPECT_EQ(*stored("Phonetic", kV).sampleStart, kVStart);
    EXPECT_EQ(logSize(), 0u);
}

TEST_F(BoundaryEditorTest, ArrowKeysMoveByASampleAndWithShiftByAMillisecond) {
    TierLayer* phonetic = tier("Phonetic");
    mouse(phonetic, QEvent::MouseMove, xOf(phonetic, boundarySeconds(kVStart)), Qt::NoButton);
    pressKey(view(), Qt::Key_Right);
    EXPECT_EQ(*stored("Phonetic", kV).sampleStart, kVStart + 1);
    pressKey(view(), Qt::Key_Left, {}, Qt::ShiftModifier);
    EXPECT_EQ(*stored("Phonetic", kV).sampleStart, kVStart + 1 - 20);  // 1 ms at 20 kHz.
}

TEST_F(BoundaryEditorTest, EnterSplitsAtTheCursorAndBackspaceMergesAgain) {
    editor()->setLabelPrompt(
        [](const QString&, const QStringList&, const QString&) { return QStringLiteral("zz"); });
    TierLayer* phonetic = tier("Phonetic");
    const double at = boundarySeconds(4400);
    mouse(phonetic, QEvent::MouseMove, xOf(phonetic, at),
          Qt::NoButton);  // Makes Phonetic the current level.
    view()->axis()->setCursor(at);
    pressKey(view(), Qt::Key_Return);
    EXPECT_EQ(*stored("Phonetic", kV).sampleDur, 4399 - kVStart);
    ASSERT_TRUE(editor()->preselected());
    EXPECT_EQ(editor()->preselected()->sample, 4400);
    pressKey(view(), Qt::Key_Backspace);
    EXPECT_EQ(*stored("Phonetic", kV).sampleDur, 5138 - kVStart);
    EXPECT_EQ(*stored("Phonetic", kV).label("Phonetic"), "Vzz");
    EXPECT_EQ(logSize(), 2u);
}

TEST_F(BoundaryEditorTest, UndoAndRedoFromTheEditMenuSurviveReopeningTheCorpus) {
    drag(tier("Phonetic"), boundarySeconds(kVStart), 40);
    const std::int64_t moved = *stored("Phonetic", kV).sampleStart;
    ASSERT_NE(moved, kVStart);
    reopen();
    editAction("&Undo")->trigger();
    EXPECT_EQ(*stored("Phonetic", kV).sampleStart, kVStart);
    EXPECT_NEAR(tier("Phonetic")->itemAt(boundarySeconds(kVStart) + 1e-4)->start,
                boundarySeconds(kVStart), 1e-9);
    reopen();
    editAction("&Redo")->trigger();
    EXPECT_EQ(*stored("Phonetic", kV).sampleStart, moved);
    editAction("&Redo")->trigger();
    EXPECT_TRUE(window->statusText().contains("no undone edit"))
        << window->statusText().toStdString();
}

TEST_F(BoundaryEditorTest, TheHistoryDockListsWhoChangedWhat) {
    window->editHistory()->show();
    drag(tier("Phonetic"), boundarySeconds(kVStart), 40);
    QTreeWidget* list = window->editHistory()->list();
    ASSERT_EQ(list->topLevelItemCount(), 1);
    QTreeWidgetItem* row = list->topLevelItem(0);
    EXPECT_EQ(row->text(2), qEnvironmentVariable("USER", "studio"));
    EXPECT_EQ(row->text(3), "0000/msajc003");
    EXPECT_EQ(row->text(4), "move-boundary");
    EXPECT_TRUE(row->text(5).startsWith(
        QString("Phonetic 147: start 3749 -> %1").arg(*stored("Phonetic", kV).sampleStart)))
        << row->text(5).toStdString();
    editAction("&Undo")->trigger();
    EXPECT_EQ(list->topLevelItem(0)->text(4), "move-boundary (undone)");
    // A new edit drops the undone one from the log, and from the list.
    ASSERT_TRUE(editor()->setLabel("Phonetic", kV, "W"));
    ASSERT_EQ(list->topLevelItemCount(), 1);
    EXPECT_EQ(list->topLevelItem(0)->text(4), "set-label");
}

TEST_F(BoundaryEditorTest, AHiddenHistoryDockReadsTheLogWhenShown) {
    ASSERT_FALSE(window->editHistory()->isVisible());
    drag(tier("Phonetic"), boundarySeconds(kVStart), 40);
    EXPECT_EQ(window->editHistory()->list()->topLevelItemCount(), 0);
    window->editHistory()->show();
    EXPECT_EQ(window->editHistory()->list()->topLevelItemCount(), 1);
}

// The studio's edits and the CLI's with the same samples leave the two copies alike.
TEST_F(BoundaryEditorTest, TheSameEditsByTheCliGiveTheSameCorpus) {
    // studio_tests does not depend on the CLI target, so a build of it alone lacks the program.
    if (!fs::exists(PROSODB_CLI))
        GTEST_SKIP() << "needs the prosodb program, " << PROSODB_CLI << ", which is not built";
    const fs::path twin = corpus.string() + ".cli.prosodb";
    fs::copy_file(testing::aeCorpus(), twin, fs::copy_options::overwrite_existing);
    drag(tier("Phonetic"), boundarySeconds(kVStart), 40);
    const std::int64_t moved = *stored("Phonetic", kV).sampleStart;
    ASSERT_TRUE(editor()->addBoundary("Phonetic", 4600, "zz"));
    ASSERT_TRUE(editor()->setLabel("Phonetic", kV, "W"));

    auto cli = [&](std::vector<std::string> args) {
        args.insert(args.begin(), {"edit", twin.string()});
        const auto r = testing::runCli(args);
        EXPECT_EQ(r.exitCode, 0) << r.err;
    };
    const std::vector<std::string> item{"--bundle", "msajc003", "--level",
                                        "Phonetic", "--item",   std::to_string(kV)};
    auto with = [&](std::vector<std::string> head, std::vector<std::string> tail) {
        head.insert(head.end(), item.begin(), item.end());
        head.insert(head.end(), tail.begin(), tail.end());
        return head;
    };
    cli(with({"move-boundary"}, {"--side", "start", "--to-sample", std::to_string(moved)}));
    cli(with({"split"}, {"--to-sample", "4600", "zz"}));
    cli(with({"set-label"}, {"W"}));

    db::Corpus a = db::Corpus::open(corpus, db::OpenMode::kReadOnly);
    db::Corpus b = db::Corpus::open(twin, db::OpenMode::kReadOnly);
    const auto bundles = a.sessions().bundles();
    for (const schema::Bundle& bundle : bundles) {
        const schema::Annotation x = a.hierarchy().readAnnotation(bundle.id);
        const schema::Annotation y = b.hierarchy().readAnnotation(bundle.id);
        ASSERT_EQ(x.items.size(), y.items.size()) << bundle.name;
        for (std::size_t i = 0; i < x.items.size(); ++i) {
            const schema::Item& p = x.items[i];
            const schema::Item& q = y.items[i];
            EXPECT_TRUE(p.localId == q.localId && p.level == q.level && p.seqIdx == q.seqIdx &&
                        p.sampleStart == q.sampleStart && p.sampleDur == q.sampleDur &&
                        p.samplePoint == q.samplePoint && p.derivedStart == q.derivedStart &&
                        p.derivedEnd == q.derivedEnd && p.labels.size() == q.labels.size())
                << bundle.name << " item " << p.localId;
            for (std::size_t l = 0; l < p.labels.size() && l < q.labels.size(); ++l) {
                EXPECT_EQ(p.labels[l].value, q.labels[l].value)
                    << bundle.name << " item " << p.localId;
            }
        }
        ASSERT_EQ(x.links.size(), y.links.size()) << bundle.name;
        for (std::size_t i = 0; i < x.links.size(); ++i) {
            EXPECT_TRUE(x.links[i].fromId == y.links[i].fromId &&
                        x.links[i].toId == y.links[i].toId)
                << bundle.name;
        }
    }
    std::vector<std::string> ops;
    for (const auto& e : b.editLog().entries()) ops.push_back(e.operation);
    EXPECT_EQ(ops, (std::vector<std::string>{"move-boundary", "split", "set-label"}));
    for (const char* suffix : {"", "-wal", "-shm"}) fs::remove(twin.string() + suffix);
}

TEST(BoundaryEditorAloneTest, EditsWithoutACorpusAreRefused) {
    testing::ensureQtApp();
    BoundaryEditor editor;
    QString message;
    QObject::connect(&editor, &BoundaryEditor::refused, [&](const QString& m) { message = m; });
    EXPECT_FALSE(editor.undo());
    EXPECT_FALSE(message.isEmpty());
    EXPECT_FALSE(editor.moveBoundary(
        Boundary{"Phonetic", schema::LevelType::kSegment, 10, std::nullopt, 1}, 20));
}

}  // namespace
}  // namespace prosodb::studio
