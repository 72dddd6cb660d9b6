// tests/bench/studio_edit_bench.cpp: a boundary edit in the studio on a 10,000-bundle corpus,
// from the call to the store until the signal view has repainted, offscreen.
#include <QApplication>
#include <filesystem>
#include <memory>
#include <vector>

#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include "app/pipeline/media_check.h"
#include "app/studio/main_window.h"
#include "app/studio/panels/edit_history_panel.h"
#include "app/studio/views/boundary_editor.h"
#include "app/studio/views/signal_view.h"
#include "db/annotation_editor.h"
#include "db/corpus.h"
#include "db/hierarchy_store.h"
#include "db/session_store.h"
#include "db/transaction.h"
#include "schema/error.h"
#include "tests/support/annotation_generator.h"
#include "tests/support/signals.h"
#include "tests/support/voice.h"

namespace {

namespace fs = std::filesystem;
using namespace prosodb;

constexpr int kSessions = 100;
constexpr int kBundlesPerSession = 100;
// 150 items a bundle (64 Phonetic segments of 401 samples, 1.28 s of the 1.32 s of audio at 20
// kHz): 1.5 million items.
constexpr std::int64_t kItems = 150;
constexpr std::int64_t kSegmentSamples = 400;
constexpr double kRate = 20000;

// Cached under the system's temporary folder between runs: writing it takes about a minute.
fs::path cacheDir() {
    return fs::temp_directory_path() / "prosodb-studio-edit-bench";
}
fs::path corpusPath() {
    return cacheDir() / fmt::format("edit{}.prosodb", kSessions * kBundlesPerSession);
}

bool complete(const fs::path& path) {
    if (!fs::exists(path)) return false;
    try {
        db::Corpus corpus = db::Corpus::open(path, db::OpenMode::kReadOnly);
        return corpus.sessions().bundles().size() ==
               static_cast<std::size_t>(kSessions * kBundlesPerSession);
    } catch (const schema::Error&) {
        return false;
    }
}

// Every bundle refers to one synthetic recording (voiced stretches between pauses), so that
// the view draws a real waveform and spectrogram, and holds the thesis hierarchy's annotation.
void buildCorpus(const fs::path& path) {
    fs::create_directories(cacheDir());
    const schema::Annotation annotation = testing::thesisAnnotation(kItems, kSegmentSamples);
    std::vector<testing::VoiceSegment> parts;
    for (int i = 0; i < 8; ++i)
        parts.push_back({0.165, i % 2 ? 0.0 : 120.0, i % 2 ? 0.0 : 180.0, 1.0});
    const testing::Voice voice = testing::synthVoice(parts, kRate, 30.0);
    const fs::path wav = cacheDir() / "voice.wav";
    testing::writeAudio(wav, std::vector<float>(voice.samples.begin(), voice.samples.end()),
                        static_cast<int>(kRate), 1);
    std::vector<std::uint8_t> unused;
    const fs::path part = path.string() + ".part";
    fs::remove(part);
    {
        db::Corpus corpus = db::Corpus::create(part);
        const schema::Bundle media = pipeline::bundleFromMedia(wav, cacheDir(), false, unused);
        db::Transaction t = corpus.transaction();
        for (int s = 0; s < kSessions; ++s) {
            schema::Session session;
            session.name = fmt::format("{:03}", s);
            const schema::RowId sessionId = corpus.sessions().addSession(session);
            for (int b = 0; b < kBundlesPerSession; ++b) {
                schema::Bundle bundle = media;
                bundle.sessionId = sessionId;
                bundle.name = fmt::format("b{:03}_{:03}", s, b);
                corpus.hierarchy().writeAnnotation(corpus.sessions().addBundle(bundle), annotation);
            }
        }
        t.commit();
    }
    fs::rename(part, path);
}

struct Studio {
    std::unique_ptr<studio::MainWindow> window;
    studio::Boundary boundary;  // Between two Phonetic segments of the bundle shown.
};

// Deleted in main, before the QApplication.
std::unique_ptr<Studio> theStudio;

Studio* openStudio() {
    if (theStudio) return theStudio.get();
    if (!complete(corpusPath())) buildCorpus(corpusPath());
    theStudio = std::make_unique<Studio>();
    Studio* studio = theStudio.get();
    studio->window = std::make_unique<studio::MainWindow>();
    studio->window->resize(1600, 1000);
    studio->window->show();
    if (!studio->window->openCorpus(corpusPath(), false) ||
        !studio->window->openBundleByName("050/b050_050")) {
        return nullptr;
    }
    studio::SignalView* view = studio->window->signalView();
    // The end of the sixth segment: samples 6 * 401 = 2406 on.
    const auto b =
        view->editor()->nearest("Phonetic", (6 * (kSegmentSamples + 1) - 0.5) / kRate, 1e-3);
    if (!b || !b->left || !b->right) return nullptr;
    studio->boundary = *b;
    view->showSpan(0.0, 0.4);
    QCoreApplication::processEvents();
    return studio;
}

// Moves the boundary 40 samples and back, alternately: the edit (one transaction with its log
// entry), the tiers reading the bundle's annotation again and the repaint; with the argument 1
// the edit-history dock is shown and takes the new entry too.
void BM_StudioMoveBoundary(benchmark::State& state) {
    Studio* studio = openStudio();
    if (!studio) {
        state.SkipWithError("could not build or open the corpus");
        return;
    }
    studio->window->editHistory()->setVisible(state.range(0) == 1);
    studio::SignalView* view = studio->window->signalView();
    studio::BoundaryEditor* editor = view->editor();
    // The state the previous run or benchmark may have left.
    editor->moveBoundary(studio->boundary, studio->boundary.sample);
    const std::int64_t home = studio->boundary.sample;
    bool away = false;
    for (auto _ : state) {
        away = !away;
        if (!editor->moveBoundary(studio->boundary, away ? home + 40 : home)) {
            state.SkipWithError("the edit was refused");
            return;
        }
        view->repaint();
        QCoreApplication::processEvents();
    }
    state.counters["bundles"] = kSessions * kBundlesPerSession;
}
BENCHMARK(BM_StudioMoveBoundary)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

// The store's part alone, for comparison: db::AnnotationEditor::moveBoundary on the same bundle.
void BM_StoreMoveBoundary(benchmark::State& state) {
    if (!complete(corpusPath())) buildCorpus(corpusPath());
    db::Corpus corpus = db::Corpus::open(corpusPath());
    db::AnnotationEditor editor(corpus, "bench");
    const schema::RowId bundle = corpus.sessions().bundles()[50 * kBundlesPerSession + 50].id;
    const std::int64_t item = corpus.hierarchy().items(bundle, "Phonetic")[5].localId;
    const std::int64_t home = 6 * (kSegmentSamples + 1);
    bool away = false;
    for (auto _ : state) {
        away = !away;
        editor.moveBoundary(bundle, "Phonetic", item, db::BoundarySide::kEnd,
                            away ? home + 40 : home);
    }
    if (away) editor.moveBoundary(bundle, "Phonetic", item, db::BoundarySide::kEnd, home);
}
BENCHMARK(BM_StoreMoveBoundary)->Unit(benchmark::kMillisecond)->UseRealTime();

// Undo then redo of the newest edit, each with the re-read and the repaint.
void BM_StudioUndoRedo(benchmark::State& state) {
    Studio* studio = openStudio();
    if (!studio) {
        state.SkipWithError("could not build or open the corpus");
        return;
    }
    studio::SignalView* view = studio->window->signalView();
    studio::BoundaryEditor* editor = view->editor();
    studio->window->editHistory()->hide();
    if (!editor->moveBoundary(studio->boundary, studio->boundary.sample + 20)) {
        state.SkipWithError("the edit was refused");
        return;
    }
    for (auto _ : state) {
        if (!editor->undo() || !editor->redo()) {
            state.SkipWithError("undo or redo was refused");
            return;
        }
        view->repaint();
        QCoreApplication::processEvents();
    }
    editor->undo();
}
BENCHMARK(BM_StudioUndoRedo)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

int main(int argc, char** argv) {
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
    QApplication app(argc, argv);
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    theStudio.reset();
    return 0;
}
