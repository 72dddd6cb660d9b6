// tests/bench/hmm_align_bench.cpp: the HMM aligner on 30 s of real speech (the seven ae
// recordings, resampled to 16 kHz and repeated end to end) against pocketsphinx-en-us: features,
// scoring and Viterbi on one core.
#include <algorithm>
#include <cctype>

#include <benchmark/benchmark.h>

#include "dsp/hmm_aligner.h"
#include "dsp/resample.h"
#include "dsp/sphinx_features.h"
#include "importers/audio_file.h"
#include "importers/cmu_dictionary.h"
#include "importers/emudb.h"
#include "importers/sphinx_model.h"
#include "tests/support/temp_dir.h"

namespace prosodb {
namespace {

namespace fs = std::filesystem;

struct HmmBenchInput {
    schema::AcousticModel model;
    std::vector<double> samples;  // 16 kHz.
    std::vector<dsp::AlignmentWord> words;
    std::string missing;  // Why the input could not be built.
};

const HmmBenchInput& hmmBenchInput() {
    static const HmmBenchInput input = [] {
        HmmBenchInput in;
        const fs::path root = testing::sharedData() / "emu-ae/ae_emuDB";
        const fs::path dictFile = "/usr/share/festival/dicts/cmu/cmudict-0.4.out";
        const auto modelDir = importers::findSphinxModel();
        if (testing::sharedData().empty() || !fs::exists(root) || !modelDir ||
            !fs::exists(dictFile)) {
            in.missing = "needs ../shared/data/emu-ae, pocketsphinx-en-us and festlex-cmu";
            return in;
        }
        in.model = importers::readSphinxModel(*modelDir);
        const auto dict = importers::CmuDictionary::read(dictFile);
        const auto layout = importers::scanEmuDb(root);
        const auto config = importers::readEmuDbConfig(layout.configFile);
        while (in.samples.size() < 30 * 16000) {
            for (const auto& bundle : layout.bundles) {
                const auto annot = importers::readEmuAnnotation(
                    bundle.dir / (bundle.name + "_annot.json"), config.hierarchy);
                const auto audio = importers::readAudio(bundle.dir / annot.annotates);
                const dsp::Sound sound(std::span<const float>(audio.samples), audio.info.channels,
                                       audio.info.sampleRate);
                const dsp::Sound s16 = dsp::resample(sound, 16000.0);
                in.samples.insert(in.samples.end(), s16.channel(0).begin(), s16.channel(0).end());
                for (const auto& item : annot.annotation.items) {
                    const std::string* text = item.level == "Word" ? item.label("Text") : nullptr;
                    if (text == nullptr) continue;
                    dsp::AlignmentWord word;
                    const auto prons = dict.lookup(*text);
                    if (prons.empty()) {
                        word.phones = {"AY", "L"};  // "I'll", not in Festival's compiled lexicon.
                    } else {
                        for (const auto& p : prons.front()->phones()) {
                            std::string name = p.text();
                            name.erase(std::remove_if(name.begin(), name.end(), ::isdigit),
                                       name.end());
                            word.phones.push_back(name);
                        }
                    }
                    in.words.push_back(word);
                }
                if (in.samples.size() >= 30 * 16000) break;
            }
        }
        return in;
    }();
    return input;
}

// state.range(0): adaptation passes (the default, 1, and 0 for the unadapted alignment).
void BM_HmmAlign30s(benchmark::State& state) {
    const HmmBenchInput& in = hmmBenchInput();
    if (!in.missing.empty()) {
        state.SkipWithError(in.missing.c_str());
        return;
    }
    const dsp::Sound sound(in.samples, 16000.0);
    dsp::HmmAlignSettings settings;
    settings.adaptationPasses = static_cast<int>(state.range(0));
    for (auto _ : state) {
        const dsp::HmmAlignment a = dsp::alignHmm(in.model, sound, in.words, settings);
        benchmark::DoNotOptimize(a.logLikelihood);
    }
    state.counters["audio_s"] = sound.duration();
    state.counters["words"] = static_cast<double>(in.words.size());
    state.counters["x_realtime"] = benchmark::Counter(
        sound.duration() * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_HmmAlign30s)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_SphinxFeatures30s(benchmark::State& state) {
    const HmmBenchInput& in = hmmBenchInput();
    if (!in.missing.empty()) {
        state.SkipWithError(in.missing.c_str());
        return;
    }
    const dsp::Sound sound(in.samples, 16000.0);
    for (auto _ : state) {
        const dsp::FeatureMatrix f = dsp::computeSphinxFeatures(sound, in.model.frontEnd);
        benchmark::DoNotOptimize(f.values.data());
    }
}
BENCHMARK(BM_SphinxFeatures30s)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace prosodb

BENCHMARK_MAIN();
