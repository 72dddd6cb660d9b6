// tests/bench/visemes_bench.cpp: viseme library, leave-one-word-out evaluation and parameter impact
// on synthesised corpora of growing size.
#include <map>
#include <memory>

#include <benchmark/benchmark.h>

#include "app/analysis/parameter_impact.h"
#include "app/analysis/viseme_evaluation.h"
#include "app/analysis/viseme_library.h"
#include "tests/app/analysis/viseme_corpus.h"
#include "tests/support/temp_dir.h"

namespace {

using namespace prosodb;

// Corpora of the test words (6 words, 40 phoneme hits per three sessions), `repetitions` × 3
// sessions, built once per size.
const std::filesystem::path& corpus(int repetitions) {
    static testing::TempDir dir;
    static std::map<int, std::filesystem::path> paths;
    auto it = paths.find(repetitions);
    if (it == paths.end()) {
        const auto path = dir / ("v" + std::to_string(repetitions) + ".prosodb");
        testing::VisemeCorpusOptions o;
        o.repetitions = repetitions;
        testing::buildVisemeCorpus(path, o);
        it = paths.emplace(repetitions, path).first;
    }
    return it->second;
}

void BM_VisemeLibrary(benchmark::State& state) {
    const auto& path = corpus(static_cast<int>(state.range(0)));
    analysis::VisemeLibraryOptions o;
    o.grouping = analysis::VisemeGrouping::kPhonemeStress;
    std::size_t hits = 0;
    for (auto _ : state) {
        const auto lib = analysis::buildVisemeLibrary(path, o);
        hits = lib.hits;
        benchmark::DoNotOptimize(lib.groups.data());
    }
    state.counters["hits"] = static_cast<double>(hits);
    state.counters["hits_per_s"] = benchmark::Counter(
        static_cast<double>(hits), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_VisemeLibrary)->Arg(1)->Arg(4)->Arg(16)->Unit(benchmark::kMillisecond);

void BM_VisemeEvaluation(benchmark::State& state) {
    const auto& path = corpus(static_cast<int>(state.range(0)));
    analysis::VisemeLibraryOptions lib;
    lib.grouping = analysis::VisemeGrouping::kPhonemeStress;
    analysis::VisemeEvaluationOptions o;
    o.targets = testing::visemeTestTable();
    std::size_t frames = 0;
    for (auto _ : state) {
        const auto e = analysis::evaluateVisemeLibrary(path, lib, o);
        frames = e.overall.frames;
        benchmark::DoNotOptimize(e.words.data());
    }
    state.counters["frames"] = static_cast<double>(frames);
    state.counters["frames_per_s"] = benchmark::Counter(
        static_cast<double>(frames), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_VisemeEvaluation)->Arg(1)->Arg(4)->Arg(16)->Unit(benchmark::kMillisecond);

void BM_ParameterImpact(benchmark::State& state) {
    const auto& path = corpus(static_cast<int>(state.range(0)));
    std::size_t frames = 0;
    for (auto _ : state) {
        const auto r = analysis::parameterImpact(path, "Word =~ .*");
        frames = r.frames;
        benchmark::DoNotOptimize(r.parameters.data());
    }
    state.counters["frames"] = static_cast<double>(frames);
    state.counters["frames_per_s"] = benchmark::Counter(
        static_cast<double>(frames), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_ParameterImpact)->Arg(1)->Arg(4)->Arg(16)->Unit(benchmark::kMillisecond);

}  // namespace
BENCHMARK_MAIN();
