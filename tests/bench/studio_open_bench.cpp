// tests/bench/studio_open_bench.cpp: the studio on 10,010 bundles (ae copied 1,430 times),
// offscreen at 1600×1000: opening the corpus with the browser filled, a query's rows painted in the
// results table, and sorting and filtering a 190,190-row result.
#include <QApplication>
#include <QTableView>
#include <QTreeView>
#include <memory>

#include <benchmark/benchmark.h>

#include "app/studio/main_window.h"
#include "app/studio/models/corpus_tree_model.h"
#include "app/studio/panels/corpus_browser.h"
#include "app/studio/panels/results_panel.h"
#include "tests/bench/ae_copies_corpus.h"

namespace {

using namespace prosodb;

constexpr const char* kLarge = "[Syllable == S ^ #Phonetic =~ .*]";

// Shared by the query benchmarks; deleted before the application.
std::unique_ptr<studio::MainWindow> window;

// The shown window with the corpus open; null (after telling the state) when the corpus cannot
// be had.
studio::MainWindow* openWindow(benchmark::State& state) {
    const std::filesystem::path* corpus = testing::aeCopiesCorpus();
    if (!corpus) {
        state.SkipWithError("needs ../shared/data/emu-ae/ae_emuDB");
        return nullptr;
    }
    if (!window) {
        window = std::make_unique<studio::MainWindow>();
        window->resize(1600, 1000);
        window->show();
        if (!window->openCorpus(*corpus, false)) {
            state.SkipWithError(window->errorMessage().toStdString().c_str());
            window.reset();
            return nullptr;
        }
        QApplication::processEvents();
    }
    return window.get();
}

// Paints what the table shows now, as the next frame would.
void paintTable(studio::MainWindow& w) {
    w.results()->view()->viewport()->repaint();
}

void BM_StudioOpen(benchmark::State& state) {
    const std::filesystem::path* corpus = testing::aeCopiesCorpus();
    if (!corpus) {
        state.SkipWithError("needs ../shared/data/emu-ae/ae_emuDB");
        return;
    }
    std::size_t bundles = 0;
    for (auto _ : state) {
        state.PauseTiming();
        auto w = std::make_unique<studio::MainWindow>();
        w->resize(1600, 1000);
        w->show();
        QApplication::processEvents();
        state.ResumeTiming();
        if (!w->openCorpus(*corpus, false)) {
            state.SkipWithError(w->errorMessage().toStdString().c_str());
            return;
        }
        w->browser()->view()->viewport()->repaint();
        bundles = w->browser()->model()->bundleCount();
        state.PauseTiming();
        w.reset();
        state.ResumeTiming();
    }
    state.counters["bundles"] = static_cast<double>(bundles);
}

// Engine, table model and the first paint of the rows, as after Enter in the query bar.
void BM_StudioQuery(benchmark::State& state, const char* eql) {
    studio::MainWindow* w = openWindow(state);
    if (!w) return;
    int rows = w->runQuery(eql);  // Warm the page cache and the catalog.
    double engine = 0, table = 0;
    for (auto _ : state) {
        rows = w->runQuery(eql);
        paintTable(*w);
        engine += w->lastEngineMs();
        table += w->lastQueryMs() - w->lastEngineMs();
    }
    const auto n = static_cast<double>(state.iterations());
    state.counters["rows"] = rows;
    state.counters["engine_ms"] = engine / n;
    state.counters["table_ms"] = table / n;
}

// Sorting the large result by a text column (labels) or a number column (start), and back.
void BM_StudioSortLarge(benchmark::State& state) {
    studio::MainWindow* w = openWindow(state);
    if (!w) return;
    const int rows = w->runQuery(kLarge);
    const int column = static_cast<int>(state.range(0));
    bool up = true;
    for (auto _ : state) {
        w->results()->sortByColumn(column, up ? Qt::AscendingOrder : Qt::DescendingOrder);
        paintTable(*w);
        up = !up;
    }
    w->results()->sortByColumn(-1, Qt::AscendingOrder);
    state.counters["rows"] = rows;
}

// Filtering the large result on every column, and clearing the filter again.
void BM_StudioFilterLarge(benchmark::State& state) {
    studio::MainWindow* w = openWindow(state);
    if (!w) return;
    const int rows = w->runQuery(kLarge);
    int shown = 0;
    for (auto _ : state) {
        w->results()->setFilter(QStringLiteral("msajc010"));
        paintTable(*w);
        shown = w->results()->visibleRows();
        w->results()->setFilter(QString());
    }
    state.counters["rows"] = rows;
    state.counters["shown"] = shown;
}

void registerBenchmarks() {
    benchmark::RegisterBenchmark("BM_StudioOpen", BM_StudioOpen)->Unit(benchmark::kMillisecond);
    // Issue 4's label, regex, sequence and domination queries, and the large domination.
    for (const testing::AeCopiesQuery& c : testing::kAeCopiesQueries) {
        const std::string name = c.name;
        if (name != "label" && name != "regex" && name != "sequence3_segment" &&
            name != "dominance_syllable_s")
            continue;
        benchmark::RegisterBenchmark(("BM_StudioQuery/" + name).c_str(), BM_StudioQuery, c.eql)
            ->Unit(benchmark::kMillisecond);
    }
    benchmark::RegisterBenchmark("BM_StudioQuery/dominance_190k", BM_StudioQuery, kLarge)
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark("BM_StudioSortLarge", BM_StudioSortLarge)
        ->Arg(0)
        ->Arg(1)
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark("BM_StudioFilterLarge", BM_StudioFilterLarge)
        ->Unit(benchmark::kMillisecond);
}

}  // namespace

int main(int argc, char** argv) {
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
    QApplication app(argc, argv);
    benchmark::Initialize(&argc, argv);
    registerBenchmarks();
    benchmark::RunSpecifiedBenchmarks();
    window.reset();
    benchmark::Shutdown();
    return 0;
}
