// tests/bench/fit_bench.cpp: frames per second of the rig fits (lm and the thesis's grid) on a
// synthesised take, with their accuracy as counters.
#include <cmath>

#include <benchmark/benchmark.h>

#include "app/pipeline/rig_lookup.h"
#include "fitting/face_rig.h"
#include "fitting/grid_search.h"
#include "fitting/head_alignment.h"
#include "fitting/lm_solver.h"
#include "fitting/rig_fit.h"
#include "fitting/rigid_tracker.h"
#include "tests/fitting/rig_take_synth.h"

namespace {

using namespace prosodb;

// A 5-second take at 120 fps (0.2 mm noise, head motion, one dropout per marker), head-aligned.
struct Fixture {
    fitting::FaceRig rig{pipeline::loadRig("default")};
    testing::RigTake synthetic;
    fitting::RigObservations observations;
    double noiseMm;

    explicit Fixture(double noise) : noiseMm(noise) {
        testing::RigTakeOptions o;
        o.frames = 600;
        o.noiseMm = noiseMm;
        synthetic = testing::makeRigTake(rig, o);
        fitting::RigidTrackOptions track;
        track.neutralEnd = o.restFrames;
        const auto head = fitting::trackRigid(
            synthetic.take, fitting::markerIndices(synthetic.take, fitting::defaultHeadReference()),
            track);
        observations =
            fitting::observationsFromTake(rig, fitting::applyHeadTrack(synthetic.take, head));
    }
};

Fixture& fixture(double noise) {
    static Fixture low(0.1), mid(0.2), high(0.5);
    return noise < 0.15 ? low : (noise < 0.3 ? mid : high);
}

// The per-frame marker error against the noise floor (fitting::fitNoiseFloor at the noise the
// take was synthesised with).
void report(benchmark::State& state, const Fixture& f, const fitting::TakeFit& fit) {
    double worst = 0, sum = 0, err = 0;
    for (std::size_t j = 0; j < fitting::kRigParameters; ++j) {
        double s = 0;
        for (std::size_t t = 0; t < fit.values.size(); ++t)
            s += std::pow(fit.values[t][j] - f.synthetic.truth[t][j], 2);
        const double rms = std::sqrt(s / static_cast<double>(fit.values.size()));
        worst = std::max(worst, rms);
        sum += rms;
        state.counters["rms_" + fitting::rigParameterNames()[j]] = rms;
    }
    for (std::int64_t t = 0; t < fit.frames; ++t) err += fit.error(t, fit.stages - 1);
    state.counters["fps"] = benchmark::Counter(
        static_cast<double>(fit.frames) * static_cast<double>(state.iterations()),
        benchmark::Counter::kIsRate);
    state.counters["worst_param_rms"] = worst;
    state.counters["mean_param_rms"] = sum / fitting::kRigParameters;
    state.counters["mean_error_mm"] = err / static_cast<double>(fit.frames);
    const double floor = fitting::fitNoiseFloor(fit, f.observations, f.noiseMm);
    state.counters["floor_mm"] = floor;
    state.counters["error_over_floor"] = err / static_cast<double>(fit.frames) / floor;
}

// range(0): noise in tenths of a mm; range(1): 1 to fit the head pose with the parameters.
void BM_FitLm(benchmark::State& state) {
    const Fixture& f = fixture(static_cast<double>(state.range(0)) / 10.0);
    fitting::LmOptions options;
    options.headPose = state.range(1) != 0;
    const fitting::LmSolver solver(f.rig, options);
    fitting::TakeFit fit;
    for (auto _ : state) {
        fit = solver.fit(f.observations);
        benchmark::DoNotOptimize(fit.values.data());
    }
    report(state, f, fit);
    state.counters["iterations_per_frame"] =
        static_cast<double>(fit.iterations) / static_cast<double>(fit.frames);
}
BENCHMARK(BM_FitLm)->ArgsProduct({{1, 2, 5}, {1, 0}})->Unit(benchmark::kMillisecond);

void BM_FitGrid(benchmark::State& state) {
    const Fixture& f = fixture(static_cast<double>(state.range(0)) / 10.0);
    fitting::TakeFit fit;
    for (auto _ : state) {
        fit = fitting::fitGrid(f.rig, f.observations);
        benchmark::DoNotOptimize(fit.values.data());
    }
    report(state, f, fit);
}
BENCHMARK(BM_FitGrid)->Arg(1)->Arg(2)->Arg(5)->Unit(benchmark::kMillisecond)->Iterations(1);

void BM_RigEvaluateWithJacobian(benchmark::State& state) {
    const Fixture& f = fixture(0.2);
    Eigen::VectorXd p;
    Eigen::MatrixXd j;
    fitting::RigParameters k = f.synthetic.truth[300];
    for (auto _ : state) {
        f.rig.evaluate(k, p, j);
        benchmark::DoNotOptimize(j.data());
    }
}
BENCHMARK(BM_RigEvaluateWithJacobian);

}  // namespace

BENCHMARK_MAIN();
