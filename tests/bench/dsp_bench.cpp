// tests/bench/dsp_bench.cpp: our pitch, intensity and formants against Praat's on the same 60 s
// files (synthetic voice at 16 and 44.1 kHz). Praat is timed by its own stopwatch around the
// analysis only (after reading the file), so its start-up is excluded. Run pinned to one core:
//   taskset -c 0 build/<dir>/bench/dsp_bench
// Praat's rows are skipped when praat is not installed. The *Cpu rows give Praat's CPU time for
// the analysis, to set against the CPU column of ours when the machine is loaded.
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <memory>

#include <benchmark/benchmark.h>
#include <fmt/format.h>
#include <sys/resource.h>

#include "dsp/formant.h"
#include "dsp/intensity.h"
#include "dsp/pitch.h"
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

// 60 s of varied voice: sweeps, level changes and pauses, with light noise.
Corpus& corpus() {
    static Corpus* c = [] {
        auto* made = new Corpus;  // lives until exit, with its folder
        Corpus& out = *made;
        std::vector<testing::VoiceSegment> segments;
        for (int k = 0; segments.size() < 400; ++k) {
            const double base = 90.0 + 15.0 * (k % 11);
            segments.push_back({0.08 + 0.02 * (k % 5), 0, 0});
            segments.push_back(
                {0.35 + 0.05 * (k % 7), base, base * (k % 2 ? 1.6 : 0.7), 0.3 + 0.1 * (k % 8)});
        }
        double total = 0;
        std::vector<testing::VoiceSegment> sixty;
        for (const auto& s : segments) {
            if (total + s.seconds > 60.0) break;
            sixty.push_back(s);
            total += s.seconds;
        }
        sixty.push_back({60.0 - total, 0, 0});
        for (int rate : {16000, 44100}) {
            const auto voice = testing::synthVoice(sixty, rate, 30.0);
            const std::vector<float> samples(voice.samples.begin(), voice.samples.end());
            const auto path = out.dir / fmt::format("voice_{}.wav", rate);
            testing::writeAudio(path, samples, rate, 1);
            out.files[rate] = path;
            const auto data = testing::readWav(path);
            out.sounds.emplace(rate, dsp::Sound(data.samples, data.channels, data.rate));
        }
        return made;
    }();
    return *c;
}

void ourPitch(benchmark::State& state) {
    const dsp::Sound& sound = corpus().sounds.at(static_cast<int>(state.range(0)));
    for (auto _ : state) benchmark::DoNotOptimize(dsp::analysePitch(sound, {}));
    state.counters["audio_s"] = sound.duration();
}

void ourFilteredPitch(benchmark::State& state) {
    const dsp::Sound& sound = corpus().sounds.at(static_cast<int>(state.range(0)));
    dsp::PitchSettings s = dsp::PitchSettings::filteredAcDefaults();
    s.timeStep = 0.01;
    for (auto _ : state) benchmark::DoNotOptimize(dsp::analysePitch(sound, s));
}

void ourIntensity(benchmark::State& state) {
    const dsp::Sound& sound = corpus().sounds.at(static_cast<int>(state.range(0)));
    for (auto _ : state) benchmark::DoNotOptimize(dsp::analyseIntensity(sound, {}));
}

// Praat's defaults (5 formants, 5500 Hz, 25 ms, from 50 Hz): the resampling to 11 kHz included,
// as Praat's "To Formant (burg)..." includes it.
void ourFormants(benchmark::State& state) {
    const dsp::Sound& sound = corpus().sounds.at(static_cast<int>(state.range(0)));
    for (auto _ : state) benchmark::DoNotOptimize(dsp::analyseFormants(sound, {}));
    state.counters["audio_s"] = sound.duration();
}

void praatTimed(benchmark::State& state, const std::string& command) {
    const auto praat = testing::findPraat();
    if (!praat) {
        state.SkipWithError("praat is not installed");
        return;
    }
    const auto& file = corpus().files.at(static_cast<int>(state.range(0)));
    const std::string script = fmt::format(
        "Read from file: {}\nstopwatch\n{}\nt = stopwatch\nwriteFile: out$, fixed$(t, 9)\n",
        testing::praatQuoted(file), command);
    for (auto _ : state) {
        const auto rows = testing::runPraatTable(*praat, script, corpus().dir.path());
        state.SetIterationTime(rows.at(0).at(0));
    }
}

double childCpuSeconds() {
    rusage usage{};
    getrusage(RUSAGE_CHILDREN, &usage);
    auto seconds = [](const timeval& t) {
        return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec);
    };
    return seconds(usage.ru_utime) + seconds(usage.ru_stime);
}

// Praat's CPU time for the analysis, which a loaded machine inflates far less than the wall time
// its stopwatch measures: the CPU time of praat running the command kRuns times, less that of
// praat only reading the file, over kRuns (compare with our rows' CPU column).
void praatCpu(benchmark::State& state, const std::string& command) {
    const auto praat = testing::findPraat();
    if (!praat) {
        state.SkipWithError("praat is not installed");
        return;
    }
    constexpr int kRuns = 5;
    const auto& file = corpus().files.at(static_cast<int>(state.range(0)));
    const std::string read = fmt::format("Read from file: {}\n", testing::praatQuoted(file));
    std::string analyse =
        read +
        fmt::format("for i to {}\n  selectObject: 1\n  {}\n  Remove\nendfor\n", kRuns, command);
    for (auto _ : state) {
        double before = childCpuSeconds();
        testing::runPraatTable(*praat, read + "writeFile: out$, \"0\"\n", corpus().dir.path());
        const double readOnly = childCpuSeconds() - before;
        before = childCpuSeconds();
        testing::runPraatTable(*praat, analyse + "writeFile: out$, \"0\"\n", corpus().dir.path());
        const double withAnalyses = childCpuSeconds() - before;
        state.SetIterationTime(std::max(0.0, withAnalyses - readOnly) / kRuns);
    }
}

constexpr const char* kPraatPitch =
    "To Pitch (ac): 0, 75, 15, \"no\", 0.03, 0.45, 0.01, 0.35, 0.14, 600";
constexpr const char* kPraatIntensity = "To Intensity: 100, 0, \"yes\"";
constexpr const char* kPraatFormants = "To Formant (burg): 0, 5, 5500, 0.025, 50";

void praatPitch(benchmark::State& state) {
    praatTimed(state, kPraatPitch);
}
void praatIntensity(benchmark::State& state) {
    praatTimed(state, kPraatIntensity);
}
void praatFormants(benchmark::State& state) {
    praatTimed(state, kPraatFormants);
}
void praatFormantsCpu(benchmark::State& state) {
    praatCpu(state, kPraatFormants);
}
void praatPitchCpu(benchmark::State& state) {
    praatCpu(state, kPraatPitch);
}
void praatIntensityCpu(benchmark::State& state) {
    praatCpu(state, kPraatIntensity);
}

BENCHMARK(ourPitch)->Arg(16000)->Arg(44100)->Unit(benchmark::kMillisecond);
BENCHMARK(praatPitch)
    ->Arg(16000)
    ->Arg(44100)
    ->UseManualTime()
    ->Iterations(5)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(ourIntensity)->Arg(16000)->Arg(44100)->Unit(benchmark::kMillisecond);
BENCHMARK(praatIntensity)
    ->Arg(16000)
    ->Arg(44100)
    ->UseManualTime()
    ->Iterations(5)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(praatPitchCpu)
    ->Arg(16000)
    ->Arg(44100)
    ->UseManualTime()
    ->Iterations(3)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(praatIntensityCpu)
    ->Arg(16000)
    ->Arg(44100)
    ->UseManualTime()
    ->Iterations(3)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(ourFormants)->Arg(16000)->Arg(44100)->Unit(benchmark::kMillisecond);
BENCHMARK(praatFormants)
    ->Arg(16000)
    ->Arg(44100)
    ->UseManualTime()
    ->Iterations(5)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(praatFormantsCpu)
    ->Arg(16000)
    ->Arg(44100)
    ->UseManualTime()
    ->Iterations(3)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(ourFilteredPitch)->Arg(16000)->Arg(44100)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
