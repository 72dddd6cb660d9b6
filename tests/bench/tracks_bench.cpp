// tests/bench/tracks_bench.cpp: track extraction (emuR's get_trackdata) for queries on the ae
// database with its SSFF tracks: every Phonetic segment's formant frames, cut points,
// time-normalised points and the 257-bin spectrum.
#include <filesystem>
#include <memory>
#include <optional>

#include <benchmark/benchmark.h>

#include "app/analysis/track_extraction.h"
#include "app/pipeline/import_emudb.h"
#include "db/corpus.h"
#include "db/eql/query_engine.h"
#include "tests/support/temp_dir.h"

namespace {

namespace fs = std::filesystem;
using namespace prosodb;

struct Ae {
    std::unique_ptr<testing::TempDir> dir;
    fs::path path;
};

const Ae* ae() {
    static std::optional<Ae> corpus;
    static bool tried = false;
    if (!tried) {
        tried = true;
        const fs::path source = testing::sharedData() / "emu-ae/ae_emuDB";
        if (testing::sharedData().empty() || !fs::exists(source)) return nullptr;
        Ae a;
        a.dir = std::make_unique<testing::TempDir>();
        a.path = *a.dir / "ae.prosodb";
        db::Corpus c = db::Corpus::create(a.path);
        pipeline::importEmuDb(c, source);
        corpus = std::move(a);
    }
    return corpus ? &*corpus : nullptr;
}

// A fresh TrackSource each iteration, so the figure includes reading the tracks from the corpus.
void run(benchmark::State& state,
         const char* eql,
         const char* track,
         const analysis::ExtractionOptions& options) {
    const Ae* corpus = ae();
    if (!corpus) {
        state.SkipWithError("needs ../shared/data/emu-ae/ae_emuDB");
        return;
    }
    db::eql::QueryEngine engine(corpus->path);
    const db::eql::ResultList rows = engine.query(eql);
    db::Corpus c = db::Corpus::open(corpus->path, db::OpenMode::kReadOnly);
    std::size_t frames = 0;
    for (auto _ : state) {
        analysis::TrackSource source(c);
        const analysis::TrackData data = analysis::extractTrack(source, rows, track, options);
        frames = data.frames();
        benchmark::DoNotOptimize(data.values.data());
    }
    state.counters["rows"] = static_cast<double>(rows.size());
    state.counters["frames"] = static_cast<double>(frames);
    state.counters["rows/s"] = benchmark::Counter(static_cast<double>(rows.size()),
                                                  benchmark::Counter::kIsIterationInvariantRate);
}

void BM_FormantFramesOfEveryPhone(benchmark::State& state) {
    run(state, "Phonetic =~ .*", "fm", {});
}
BENCHMARK(BM_FormantFramesOfEveryPhone)->Unit(benchmark::kMillisecond);

void BM_FormantAtTheMidpoint(benchmark::State& state) {
    analysis::ExtractionOptions o;
    o.cut = 0.5;
    o.npoints = 3;
    run(state, "Phonetic =~ .*", "fm:1", o);
}
BENCHMARK(BM_FormantAtTheMidpoint)->Unit(benchmark::kMillisecond);

void BM_FormantNormalisedTo21Points(benchmark::State& state) {
    analysis::ExtractionOptions o;
    o.normalise = 21;
    run(state, "Phonetic =~ .*", "fm", o);
}
BENCHMARK(BM_FormantNormalisedTo21Points)->Unit(benchmark::kMillisecond);

void BM_SpectrumFramesOfVowels(benchmark::State& state) {
    run(state, "Phonetic == vowel", "dft", {});
}
BENCHMARK(BM_SpectrumFramesOfVowels)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
