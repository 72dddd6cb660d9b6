// tests/bench/spectrogram_bench.cpp: our spectrogram against Praat's "To Spectrogram..." (its
// defaults: Gaussian 5 ms, 5000 Hz, 2 ms, 20 Hz) on the same 60 s synthetic voice at 16 and
// 44.1 kHz, and the per-frame cost of a studio tile. Praat is timed by its own stopwatch around
// the analysis only. Run pinned to one core:
//   taskset -c 0 build/<dir>/bench/spectrogram_bench
// Praat's rows are skipped when praat is not installed.
#include <map>

#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include "dsp/spectrogram.h"
#include "tests/support/praat.h"
#include "tests/support/signals.h"
#include "tests/support/temp_dir.h"
#include "tests/support/voice.h"

namespace {

using namespace prosodb;

struct Corpus {
    testing::TempDir dir;
    std::map<int, std::filesystem::path> files;
    std::map<int, dsp::Sound> sounds;
};

// 60 s of voice in 0.5 s stretches (rising and falling sweeps) with short pauses and noise.
Corpus& corpus() {
    static Corpus* c = [] {
        auto* made = new Corpus;  // lives until exit, with its folder
        std::vector<testing::VoiceSegment> segments;
        for (int k = 0; k < 100; ++k) {
            const double base = 90.0 + 20.0 * (k % 9);
            segments.push_back({0.1, 0, 0});
            segments.push_back({0.5, base, base * (k % 2 ? 1.5 : 0.75), 0.4 + 0.1 * (k % 6)});
        }
        for (int rate : {16000, 44100}) {
            const auto voice = testing::synthVoice(segments, rate, 30.0);
            const std::vector<float> samples(voice.samples.begin(), voice.samples.end());
            const auto path = made->dir / fmt::format("voice_{}.wav", rate);
            testing::writeAudio(path, samples, rate, 1);
            made->files[rate] = path;
            const auto data = testing::readWav(path);
            made->sounds.emplace(rate, dsp::Sound(data.samples, data.channels, data.rate));
        }
        return made;
    }();
    return *c;
}

void ourSpectrogram(benchmark::State& state) {
    const dsp::Sound& sound = corpus().sounds.at(static_cast<int>(state.range(0)));
    std::int64_t frames = 0;
    for (auto _ : state) {
        const dsp::Spectrogram s = dsp::analyseSpectrogram(sound, {});
        frames = s.frames;
        benchmark::DoNotOptimize(s.power.data());
    }
    state.counters["audio_s"] = sound.duration();
    state.counters["frames/s"] = benchmark::Counter(static_cast<double>(frames),
                                                    benchmark::Counter::kIsIterationInvariantRate);
}

// A studio tile: 512 frames through one analyser from float samples (the studio's type).
void ourTileFrames(benchmark::State& state) {
    const dsp::Sound& sound = corpus().sounds.at(static_cast<int>(state.range(0)));
    const std::vector<float> samples(sound.channel(0).begin(), sound.channel(0).end());
    dsp::SpectrogramAnalyser analyser(sound.rateHz(), {});
    std::vector<double> bands(static_cast<std::size_t>(analyser.layout().bands));
    constexpr int kFrames = 512;
    for (auto _ : state) {
        for (int f = 0; f < kFrames; ++f) {
            analyser.frame(std::span<const float>(samples), 1.0 + 0.002 * f, bands);
            benchmark::DoNotOptimize(bands.data());
        }
    }
    state.counters["frames/s"] =
        benchmark::Counter(kFrames, benchmark::Counter::kIsIterationInvariantRate);
}

void praatSpectrogram(benchmark::State& state) {
    const auto praat = testing::findPraat();
    if (!praat) {
        state.SkipWithError("praat is not installed");
        return;
    }
    const auto& file = corpus().files.at(static_cast<int>(state.range(0)));
    const std::string script = fmt::format(
        "Read from file: {}\nstopwatch\nTo Spectrogram: 0.005, 5000, 0.002, 20, \"Gaussian\"\nt = "
        "stopwatch\n"
        "writeFile: out$, fixed$(t, 9)\n",
        testing::praatQuoted(file));
    for (auto _ : state) {
        const auto rows = testing::runPraatTable(*praat, script, corpus().dir.path());
        state.SetIterationTime(rows.at(0).at(0));
    }
}

BENCHMARK(ourSpectrogram)->Arg(16000)->Arg(44100)->Unit(benchmark::kMillisecond);
BENCHMARK(praatSpectrogram)
    ->Arg(16000)
    ->Arg(44100)
    ->UseManualTime()
    ->Iterations(5)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(ourTileFrames)->Arg(16000)->Arg(44100)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
