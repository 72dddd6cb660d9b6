// tests/bench/textgrid_import_bench.cpp: importing 10,000 generated TextGrid bundles (Word,
// Syllable, Phoneme and Phonetic tiers, 75 items each) into a new corpus, the hierarchy built from
// times.
#include <array>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include "app/pipeline/import_textgrid.h"
#include "db/corpus.h"
#include "importers/textgrid.h"
#include "tests/support/signals.h"
#include "tests/support/temp_dir.h"

namespace {

namespace fs = std::filesystem;
using namespace prosodb;

constexpr int kBundles = 10000;
constexpr int kRateHz = 16000;
constexpr double kSeconds = 1.0;
// Per bundle: 5 words of 2 syllables of 3 phonemes, each phoneme one phonetic segment.
constexpr int kWords = 5, kSyllablesPerWord = 2, kPhonesPerSyllable = 3;

importers::TextGridTier tier(const std::string& name,
                             int count,
                             const std::vector<std::string>& labels) {
    importers::TextGridTier t;
    t.name = name;
    t.xmax = kSeconds;
    for (int i = 0; i < count; ++i) {
        t.intervals.push_back({kSeconds * i / count, kSeconds * (i + 1) / count,
                               labels[static_cast<std::size_t>(i) % labels.size()]});
    }
    return t;
}

// One TextGrid of the thesis hierarchy's tiers, labels varied by bundle so that no two files are
// alike.
importers::TextGrid grid(int bundle) {
    static const std::array<std::string, 8> kPhones{"p", "a", "t", "i", "k", "u", "s", "@"};
    importers::TextGrid g;
    g.xmax = kSeconds;
    std::vector<std::string> words, syllables, phones;
    for (int w = 0; w < kWords; ++w)
        words.push_back(fmt::format("word{}", (bundle * kWords + w) % 997));
    for (int s = 0; s < kWords * kSyllablesPerWord; ++s) syllables.push_back(s % 2 ? "S" : "W");
    const int phoneCount = kWords * kSyllablesPerWord * kPhonesPerSyllable;
    for (int p = 0; p < phoneCount; ++p)
        phones.push_back(kPhones[static_cast<std::size_t>(bundle + p) % kPhones.size()]);
    g.tiers = {tier("Word", kWords, words), tier("Syllable", kWords * kSyllablesPerWord, syllables),
               tier("Phoneme", phoneCount, phones), tier("Phonetic", phoneCount, phones)};
    return g;
}

// The TextGrids, written once per run with importers::writeTextGrid, each with its <stem>.wav
// beside it (a symbolic link to one second of a sine).
const std::vector<fs::path>& textGrids() {
    static testing::TempDir dir;
    static std::vector<fs::path> files;
    if (!files.empty()) return files;
    const fs::path wav = dir / "tone.wav";
    testing::writeAudio(wav, testing::sine(220, kRateHz, static_cast<long>(kSeconds * kRateHz)),
                        kRateHz, 1);
    for (int b = 0; b < kBundles; ++b) {
        const fs::path file = dir / fmt::format("b{:05}.TextGrid", b);
        importers::writeTextGrid(file, grid(b));
        fs::create_symlink(wav, dir / fmt::format("b{:05}.wav", b));
        files.push_back(file);
    }
    return files;
}

void BM_ImportTextGrids(benchmark::State& state) {
    const std::vector<fs::path>& all = textGrids();
    const std::vector<fs::path> files(all.begin(), all.begin() + state.range(0));
    for (auto _ : state) {
        state.PauseTiming();
        testing::TempDir dir;
        db::Corpus corpus = db::Corpus::create(dir / "tg.prosodb");
        state.ResumeTiming();
        const auto summary = pipeline::importTextGrids(corpus, files, {});
        state.counters["bundles"] = static_cast<double>(summary.bundles);
        state.counters["items"] = static_cast<double>(summary.items);
        state.counters["links"] = static_cast<double>(summary.links);
    }
}
// 1,000 for profiling; 10,000 is the issue's figure.
BENCHMARK(BM_ImportTextGrids)
    ->Arg(1000)
    ->Arg(kBundles)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

void BM_ReadTextGridsOnly(benchmark::State& state) {
    const std::vector<fs::path>& files = textGrids();
    for (auto _ : state) {
        std::size_t intervals = 0;
        for (const fs::path& f : files) {
            for (const auto& t : importers::readTextGrid(f).tiers) intervals += t.intervals.size();
        }
        state.counters["intervals"] = static_cast<double>(intervals);
    }
}
BENCHMARK(BM_ReadTextGridsOnly)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
