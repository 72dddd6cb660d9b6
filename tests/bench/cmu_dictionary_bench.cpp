// tests/bench/cmu_dictionary_bench.cpp: reading Debian's Festival CMU dictionary (105,901 entries),
// and the coverage of a word list against it, the two costs of `prosodb lexicon` and `prosodb
// coverage`.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <benchmark/benchmark.h>

#include "app/analysis/phoneme_coverage.h"
#include "importers/cmu_dictionary.h"

namespace {

namespace fs = std::filesystem;
using namespace prosodb;

const fs::path kDebian = "/usr/share/festival/dicts/cmu/cmudict-0.4.out";

std::string dictionaryText() {
    std::ifstream in(kDebian, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

void BM_ParseFestivalDictionary(benchmark::State& state) {
    if (!fs::exists(kDebian)) {
        state.SkipWithError("needs Debian's festlex-cmu, which is not installed");
        return;
    }
    const std::string text = dictionaryText();
    std::size_t entries = 0;
    for (auto _ : state) {
        const auto d = importers::CmuDictionary::parse(text, kDebian.string());
        entries = d.entries().size();
        benchmark::DoNotOptimize(entries);
    }
    state.counters["entries"] = static_cast<double>(entries);
    state.counters["MB/s"] = benchmark::Counter(
        static_cast<double>(text.size()) * static_cast<double>(state.iterations()) / 1e6,
        benchmark::Counter::kIsRate);
}
BENCHMARK(BM_ParseFestivalDictionary)->Unit(benchmark::kMillisecond);

// 10,000 lines of eleven words each: the tokens per second of `prosodb coverage`
// once the dictionary is read.
void BM_CoverageOfSentences(benchmark::State& state) {
    if (!fs::exists(kDebian)) {
        state.SkipWithError("needs Debian's festlex-cmu, which is not installed");
        return;
    }
    const auto d = importers::CmuDictionary::parse(dictionaryText(), kDebian.string());
    std::string text;
    for (int i = 0; i < 10000; ++i)
        text += "Twinkle, twinkle, little star, how I wonder what you are\n";
    std::size_t tokens = 0;
    for (auto _ : state) {
        const auto c = analysis::phonemeCoverage(d, text);
        tokens = c.tokens;
        benchmark::DoNotOptimize(tokens);
    }
    state.counters["tokens/s"] =
        benchmark::Counter(static_cast<double>(tokens) * static_cast<double>(state.iterations()),
                           benchmark::Counter::kIsRate);
}
BENCHMARK(BM_CoverageOfSentences)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
