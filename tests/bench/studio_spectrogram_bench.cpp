// tests/bench/studio_spectrogram_bench.cpp: the studio spectrogram's two costs: a tile of 256
// columns (computed on the thread pool) at level 0 (one frame a column) and level 4 (16 frames
// averaged), and a view's picture from cached columns at 1100×130 pixels (on the UI thread, every
// paint), zoomed in (columns interpolated) and out (columns averaged). 20 kHz, as ae. Run:
//   build/release/bench/studio_spectrogram_bench
#include <algorithm>
#include <cmath>

#include <benchmark/benchmark.h>

#include "app/studio/models/spectrogram_raster.h"
#include "app/studio/models/spectrogram_tile.h"
#include "tests/support/vowel_synth.h"

namespace {

namespace studio = prosodb::studio;
namespace testing = prosodb::testing;

constexpr double kBenchRate = 20000.0;

const std::vector<float>& benchVowel() {
    static const std::vector<float> samples = [] {
        testing::VowelSpec v;
        v.seconds = 3.0;
        v.f0Start = 130;
        v.f0End = 100;
        v.start = {{700, 80}, {1220, 90}, {2600, 120}};
        const std::vector<double> s = testing::synthVowels({v}, kBenchRate, 30.0);
        return std::vector<float>(s.begin(), s.end());
    }();
    return samples;
}

void tile(benchmark::State& state) {
    const int level = static_cast<int>(state.range(0));
    const studio::SpectrogramSettings settings;
    const studio::SpectrogramGrid grid = studio::spectrogramGrid(
        static_cast<std::int64_t>(benchVowel().size()), kBenchRate, settings);
    for (auto _ : state) {
        studio::SpectrogramTile t =
            studio::computeSpectrogramTile(benchVowel(), kBenchRate, settings, grid, level, 0, 256);
        benchmark::DoNotOptimize(t.db.data());
    }
    state.counters["frames"] = 256.0 * std::min(1 << level, 16);
}

// The view's columns at `level`, all computed, as the layer holds them once its tiles are in.
void render(benchmark::State& state) {
    const int level = static_cast<int>(state.range(0));
    const double seconds = static_cast<double>(state.range(1)) / 1000.0;
    const studio::SpectrogramSettings settings;
    const studio::SpectrogramGrid grid = studio::spectrogramGrid(
        static_cast<std::int64_t>(benchVowel().size()), kBenchRate, settings);
    const double span = std::ldexp(1.0, level);
    const int columns = static_cast<int>(static_cast<double>(grid.count) / span) + 1;
    const studio::SpectrogramTile t =
        studio::computeSpectrogramTile(benchVowel(), kBenchRate, settings, grid, level, 0, columns);
    studio::SpectrogramColumns c;
    c.firstTime = t.firstTime;
    c.step = t.columnStep;
    c.minColumn = 0;
    c.maxColumn = t.columns - 1;
    c.bins = t.bins;
    c.firstHz = t.firstHz;
    c.binHz = t.binHz;
    c.column = [&t](std::int64_t k) {
        return t.db.data() + static_cast<std::size_t>(k) * static_cast<std::size_t>(t.bins);
    };
    for (auto _ : state) {
        studio::SpectrogramRaster r =
            studio::renderSpectrogram(c, settings, 1.0, 1.0 + seconds, 1100, 130);
        benchmark::DoNotOptimize(r.grey.data());
    }
}

}  // namespace

BENCHMARK(tile)->Arg(0)->Arg(4)->Unit(benchmark::kMillisecond);
// 0.2 s in view: 0.18 ms a pixel, level 0 (0.35 ms columns, interpolated); 0.73 s (the ae
// screenshot's zoom): 0.66 ms a pixel, level 0, one or two columns a pixel; 3 s: 2.7 ms, level 2.
BENCHMARK(render)->Args({0, 200})->Args({0, 730})->Args({2, 3000})->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
