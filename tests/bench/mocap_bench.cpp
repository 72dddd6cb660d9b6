// tests/bench/mocap_bench.cpp: reading and aligning a 10-minute, 90-marker take at 120 fps.
#include <benchmark/benchmark.h>

#include "fitting/gap_filling.h"
#include "fitting/head_alignment.h"
#include "fitting/lowpass_filter.h"
#include "fitting/noise_estimate.h"
#include "fitting/rigid_tracker.h"
#include "importers/c3d_reader.h"
#include "importers/c3d_writer.h"
#include "tests/support/mocap_synth.h"
#include "tests/support/temp_dir.h"

namespace {

using namespace prosodb;

// 7 jig + 79 face + 4 object markers, 72,000 frames, with 1% of the face samples missing.
const testing::SyntheticTake& tenMinutes() {
    static const testing::SyntheticTake take = [] {
        testing::SyntheticTakeOptions o;
        o.frames = 10 * 60 * 120;
        o.faceMarkers = 79;
        o.noiseMm = 0.1;
        testing::SyntheticTake s = testing::makeSyntheticTake(o);
        const std::size_t m = s.take.markerCount();
        for (std::size_t f = 0; f < static_cast<std::size_t>(o.frames); f += 97) {
            for (std::size_t g = f; g < f + 5 && g < static_cast<std::size_t>(o.frames); ++g)
                s.take.valid[g * m + 7 + f % 79] = 0;
        }
        return s;
    }();
    return take;
}

void BM_ReadC3d(benchmark::State& state) {
    const testing::SyntheticTake& s = tenMinutes();
    importers::C3dData d;
    d.frameRate = s.take.frameRate;
    d.frames = s.take.frames;
    d.labels = s.take.markerNames;
    d.positions = s.take.positions;
    d.valid = s.take.valid;
    testing::TempDir dir;
    const auto path = dir / "ten_minutes.c3d";
    importers::writeC3d(path, d, {importers::C3dProcessor::kIntel, state.range(0) != 0, 0.0f});
    for (auto _ : state) {
        const importers::C3dData back = importers::readC3d(path);
        benchmark::DoNotOptimize(back.positions.data());
    }
    state.SetItemsProcessed(state.iterations() * s.take.frames);
    state.SetLabel(state.range(0) ? "float storage" : "integer storage");
}
BENCHMARK(BM_ReadC3d)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond);

void BM_AlignHead(benchmark::State& state) {
    const schema::MocapTake& take = tenMinutes().take;
    const auto jig = fitting::markerIndices(take, fitting::defaultHeadReference());
    for (auto _ : state) {
        const fitting::RigidTrack track = fitting::trackRigid(take, jig);
        const schema::MocapTake aligned = fitting::applyHeadTrack(take, track);
        benchmark::DoNotOptimize(aligned.positions.data());
    }
    state.SetItemsProcessed(state.iterations() * take.frames);
}
BENCHMARK(BM_AlignHead)->Unit(benchmark::kMillisecond);

// What `prosodb align --noise-object ... --fill-gaps 10 --lowpass 12` computes, without the corpus.
void BM_AlignNoiseGapsLowpass(benchmark::State& state) {
    const testing::SyntheticTake& s = tenMinutes();
    const auto jig = fitting::markerIndices(s.take, fitting::defaultHeadReference());
    const auto object = fitting::markerIndices(s.take, s.object);
    for (auto _ : state) {
        const fitting::RigidTrack track = fitting::trackRigid(s.take, jig);
        const fitting::NoiseEstimate noise =
            fitting::estimateNoise(fitting::trackRigid(s.take, object));
        schema::MocapTake aligned = fitting::applyHeadTrack(s.take, track);
        fitting::fillGaps(aligned, 10);
        fitting::lowpassTake(aligned, 12.0);
        benchmark::DoNotOptimize(noise.rms);
        benchmark::DoNotOptimize(aligned.positions.data());
    }
    state.SetItemsProcessed(state.iterations() * s.take.frames);
}
BENCHMARK(BM_AlignNoiseGapsLowpass)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
