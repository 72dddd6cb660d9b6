// tests/bench/emudb_import_bench.cpp: importing the ae emuDB copied 1,430 times (10,010 bundles,
// 1.05 million items), and the parts of that time: JSON reading alone, media checks alone.
#include <filesystem>
#include <map>

#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include "app/pipeline/import_emudb.h"
#include "db/corpus.h"
#include "importers/audio_file.h"
#include "importers/emudb.h"
#include "importers/file_hash.h"
#include "tests/support/temp_dir.h"

namespace {

namespace fs = std::filesystem;
using namespace prosodb;

constexpr int kCopies = 1430;

// An emuDB of `copies` copies of ae, built once per size from symbolic links to the ae files
// (one session per copy).
const fs::path& bigEmuDb(int copies = kCopies) {
    static testing::TempDir dir;
    static std::map<int, fs::path> roots;
    fs::path& root = roots[copies];
    if (!root.empty()) return root;
    const fs::path ae = testing::sharedData() / "emu-ae/ae_emuDB";
    root = dir / fmt::format("big{}_emuDB", copies);
    fs::create_directories(root);
    fs::copy_file(ae / "ae_DBconfig.json", root / fmt::format("big{}_DBconfig.json", copies));
    for (int c = 0; c < copies; ++c) {
        const fs::path session = root / fmt::format("{:04}_ses", c);
        for (const auto& b : fs::directory_iterator(ae / "0000_ses")) {
            const fs::path to = session / b.path().filename();
            fs::create_directories(to);
            const std::string name = b.path().filename().string().substr(0, 8);
            for (const std::string file : {name + ".wav", name + "_annot.json"})
                fs::create_symlink(b.path() / file, to / file);
        }
    }
    return root;
}

bool haveAe(benchmark::State& state) {
    if (fs::exists(testing::sharedData() / "emu-ae/ae_emuDB")) return true;
    state.SkipWithError("needs ../shared/data/emu-ae/ae_emuDB");
    return false;
}

void BM_ImportAeCopies(benchmark::State& state) {
    if (!haveAe(state)) return;
    const fs::path& root = bigEmuDb(static_cast<int>(state.range(0)));
    for (auto _ : state) {
        state.PauseTiming();
        testing::TempDir dir;
        db::Corpus corpus = db::Corpus::create(dir / "big.prosodb");
        state.ResumeTiming();
        pipeline::EmuDbImportOptions options;
        options.tracks = false;
        const auto summary = pipeline::importEmuDb(corpus, root, options);
        state.counters["bundles"] = static_cast<double>(summary.bundles);
        state.counters["items"] = static_cast<double>(summary.items);
        state.counters["links"] = static_cast<double>(summary.links);
    }
}
// 143 copies (1,001 bundles) for profiling; 1,430 copies is the figure.
BENCHMARK(BM_ImportAeCopies)
    ->Arg(143)
    ->Arg(kCopies)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

void BM_ReadAeCopiesAnnotationsOnly(benchmark::State& state) {
    if (!haveAe(state)) return;
    const fs::path& root = bigEmuDb();
    for (auto _ : state) {
        const importers::EmuDbLayout layout = importers::scanEmuDb(root);
        const importers::EmuDbConfig config = importers::readEmuDbConfig(layout.configFile);
        std::size_t items = 0;
        for (const auto& b : layout.bundles)
            items += importers::readEmuAnnotation(layout.annotFile(b), config.hierarchy)
                         .annotation.items.size();
        state.counters["items"] = static_cast<double>(items);
    }
}
BENCHMARK(BM_ReadAeCopiesAnnotationsOnly)->Unit(benchmark::kMillisecond)->Iterations(1);

void BM_CheckAeCopiesMediaOnly(benchmark::State& state) {
    if (!haveAe(state)) return;
    const fs::path& root = bigEmuDb();
    for (auto _ : state) {
        const importers::EmuDbLayout layout = importers::scanEmuDb(root);
        std::int64_t frames = 0;
        for (const auto& b : layout.bundles) {
            const fs::path wav = b.dir / (b.name + ".wav");
            frames += importers::readAudioInfo(wav).frames;
            benchmark::DoNotOptimize(importers::sha256File(wav));
        }
        state.counters["frames"] = static_cast<double>(frames);
    }
}
BENCHMARK(BM_CheckAeCopiesMediaOnly)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
