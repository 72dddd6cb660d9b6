// tests/bench/synth_bench.cpp: frames synthesised per second: the coarticulation alone, and the
// whole synthesiser.
#include <random>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "app/pipeline/rig_lookup.h"
#include "app/pipeline/synth_mocap.h"

namespace {

using namespace prosodb;

// A minute of speech-like timings: words of 2-6 phonemes of 50-150 ms with vowels stressed at
// random, separated by 0.2-0.5 s silences, drawn from the default table's phonemes.
std::vector<fitting::PhoneSegment> minuteOfSpeech(const fitting::VisemeTable& table) {
    std::vector<std::string> phonemes;
    for (const auto& entry : table.phonemes) phonemes.push_back(entry.first);
    std::mt19937 random(7);
    std::uniform_int_distribution<std::size_t> pick(0, phonemes.size() - 1);
    std::uniform_int_distribution<int> length(2, 6), stress(0, 2);
    std::uniform_real_distribution<double> duration(0.05, 0.15), pause(0.2, 0.5);
    std::vector<fitting::PhoneSegment> out;
    double t = 0;
    while (t < 60) {
        const double p = pause(random);
        out.push_back({"sil", t, t + p, -1});
        t += p;
        for (int i = length(random); i > 0; --i) {
            const std::string& label = phonemes[pick(random)];
            const bool vowel = label.find_first_of("AEIOU") == 0;
            const double d = duration(random);
            out.push_back({label, t, t + d, vowel ? stress(random) : -1});
            t += d;
        }
    }
    out.push_back({"sil", t, t + 0.3, -1});
    return out;
}

struct Setup {
    fitting::FaceRig rig{pipeline::loadRig("default")};
    fitting::Coarticulation model{pipeline::loadVisemeTargets("default")};
    std::vector<fitting::PhoneSegment> segments = minuteOfSpeech(model.table());
};

const Setup& setup() {
    static const Setup s;
    return s;
}

void BM_Coarticulation(benchmark::State& state) {
    const Setup& s = setup();
    std::size_t frames = 0;
    for (auto _ : state) {
        const fitting::Trajectory t = s.model.trajectory(s.segments);
        frames += t.values.size();
        benchmark::DoNotOptimize(t.values.data());
    }
    state.counters["frames_per_s"] =
        benchmark::Counter(static_cast<double>(frames), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Coarticulation)->Unit(benchmark::kMillisecond);

// Coarticulation, the 75-marker rig, head motion, the object, noise and dropouts.
void BM_SynthesiseTake(benchmark::State& state) {
    const Setup& s = setup();
    std::size_t frames = 0;
    for (auto _ : state) {
        const pipeline::SynthMocap synth = pipeline::synthesiseMocap(s.rig, s.model, s.segments);
        frames += static_cast<std::size_t>(synth.take.frames);
        benchmark::DoNotOptimize(synth.take.positions.data());
    }
    state.counters["frames_per_s"] =
        benchmark::Counter(static_cast<double>(frames), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_SynthesiseTake)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
