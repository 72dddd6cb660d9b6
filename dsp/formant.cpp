// dsp/formant.cpp: Praat 6.3's Sound_to_Formant_burg (fon/Sound_to_Formant.cpp). Praat finds
// the roots as eigenvalues of the companion matrix (LAPACK's dhseqr) and polishes them; we
// find them by Aberth's iteration, seeded from the previous frame's roots, and polish them the
// same way, which lands on the same roots to rounding.
#include "dsp/formant.h"

#include <algorithm>
#include <complex>
#include <limits>
#include <numbers>
#include <thread>

#include <fmt/format.h>

#include "dsp/internal/burg.h"
#include "dsp/internal/polynomial_roots.h"
#include "dsp/resample.h"
#include "schema/error.h"

namespace prosodb::dsp {

using schema::Error;
using schema::ErrorKind;

void FormantSettings::validate() const {
    auto fail = [](const std::string& what) {
        throw Error(ErrorKind::kInvalidArgument, "formant settings", what);
    };
    if (!(timeStep >= 0.0) || !std::isfinite(timeStep))
        fail(fmt::format("time step {} s is negative", timeStep));
    if (!(maxFormants > 0.0) || !std::isfinite(maxFormants))
        fail(fmt::format("maximum number of formants {} is not positive", maxFormants));
    if (order() < 1 || order() > 100)
        fail(fmt::format("maximum number of formants {} gives an LPC order of {}, not in [1, 100]",
                         maxFormants, order()));
    if (!(ceiling > 0.0) || !std::isfinite(ceiling))
        fail(fmt::format("formant ceiling {} Hz is not positive", ceiling));
    if (!(windowLength > 0.0) || !std::isfinite(windowLength))
        fail(fmt::format("window length {} s is not positive", windowLength));
    if (!(preEmphasisFrom > 0.0) || !std::isfinite(preEmphasisFrom))
        fail(fmt::format("pre-emphasis frequency {} Hz is not positive", preEmphasisFrom));
}

std::string FormantSettings::toJson() const {
    return fmt::format(
        R"({{"method":"burg","time_step":{},"max_number_of_formants":{},"formant_ceiling":{},)"
        R"("window_length":{},"pre_emphasis_from":{}}})",
        timeStep, maxFormants, ceiling, windowLength, preEmphasisFrom);
}

namespace {

// Praat's safety margin: roots nearer than this to 0 Hz or to the Nyquist frequency are no
// formants.
constexpr double kFormantSafetyMargin = 50.0;
// Frames are analysed in blocks of this many; each block's first frame starts Aberth's
// iteration afresh, so that the roots (to rounding) do not depend on how threads split the work.
constexpr std::int64_t kFormantBlock = 64;

struct FormantSetup {
    std::vector<double> samples;  // Mono, resampled, pre-emphasised.
    double x1 = 0.0, dx = 0.0;
    double nyquist = 0.0;
    long halfWindow = 0;
    std::vector<double> window;
    int order = 0;
};

// The channels' mean, as Praat's Sound_LEVEL_MONO reads a sample.
std::vector<double> formantMono(const Sound& sound) {
    std::vector<double> mono(sound.channel(0).begin(), sound.channel(0).end());
    if (sound.channels() == 1) return mono;
    for (int c = 1; c < sound.channels(); ++c) {
        const auto row = sound.channel(c);
        for (std::size_t i = 0; i < mono.size(); ++i) mono[i] += row[i];
    }
    const double n = sound.channels();
    for (double& v : mono) v /= n;
    return mono;
}

struct FormantWorker {
    BurgWorkspace burg;
    std::vector<double> frame, a, c;
    std::vector<std::complex<double>> roots;
    std::vector<std::pair<double, double>> found;
    bool haveSeeds = false;
};

void analyseFormantFrame(
    const FormantSetup& s, double t, FormantWorker& w, FormantTrack& track, std::int64_t f) {
    const long nx = static_cast<long>(s.samples.size());
    const long leftSample = static_cast<long>(std::floor((t - s.x1) / s.dx + 1.0));
    const long startSample = std::max(1L, leftSample + 1 - s.halfWindow);
    const long endSample = std::min(nx, leftSample + s.halfWindow);
    double maximumIntensity = 0.0;
    for (long i = startSample; i <= endSample; ++i) {
        const double v = s.samples[static_cast<std::size_t>(i - 1)];
        maximumIntensity = std::max(maximumIntensity, v * v);
    }
    const auto fi = static_cast<std::size_t>(f);
    track.intensity[fi] = maximumIntensity;
    if (maximumIntensity == 0.0) {
        w.haveSeeds = false;
        return;  // Burg cannot stand all zeros.
    }
    const long length = endSample - startSample + 1;
    w.frame.resize(static_cast<std::size_t>(length));
    for (long i = 0; i < length; ++i)
        w.frame[static_cast<std::size_t>(i)] =
            s.samples[static_cast<std::size_t>(startSample - 1 + i)] *
            s.window[static_cast<std::size_t>(i)];
    burgLpc(w.frame, w.a, w.burg);
    // Praat's polynomial: z^m - a1 z^(m-1) - ... - am, coefficients from the constant term.
    const int m = s.order;
    bool allZero = true;
    for (int k = 0; k < m; ++k) {
        w.c[static_cast<std::size_t>(k)] = -w.a[static_cast<std::size_t>(m - 1 - k)];
        allZero = allZero && w.c[static_cast<std::size_t>(k)] == 0.0;
    }
    w.c[static_cast<std::size_t>(m)] = 1.0;
    if (allZero) {  // Every root is 0: none is a formant.
        w.haveSeeds = false;
        return;
    }
    if (!aberthRoots(w.c, w.roots, w.haveSeeds) && w.haveSeeds) aberthRoots(w.c, w.roots, false);
    w.haveSeeds = true;
    w.found.clear();
    const double toHz = s.nyquist / std::numbers::pi;
    for (const auto& root : w.roots) {
        // A pair's lower member would give the same formant; a real root (Praat gets those
        // with a zero imaginary part) lies at 0 Hz or at the Nyquist, outside the margins.
        if (!(root.imag() > 0.0)) continue;
        std::complex<double> z = polishComplexRoot(w.c, root);
        if (std::abs(z) > 1.0) z = 1.0 / std::conj(z);
        const double hz = std::fabs(std::atan2(z.imag(), z.real())) * toHz;
        if (hz >= kFormantSafetyMargin && hz <= s.nyquist - kFormantSafetyMargin)
            w.found.emplace_back(hz, -std::log(std::norm(z)) * toHz);
    }
    std::sort(w.found.begin(), w.found.end());
    const int count = std::min<int>(static_cast<int>(w.found.size()), track.maxFormants);
    track.counts[fi] = count;
    const std::size_t base = fi * static_cast<std::size_t>(track.maxFormants);
    for (int k = 0; k < count; ++k) {
        track.frequencies[base + static_cast<std::size_t>(k)] =
            w.found[static_cast<std::size_t>(k)].first;
        track.bandwidths[base + static_cast<std::size_t>(k)] =
            w.found[static_cast<std::size_t>(k)].second;
    }
}

}  // namespace

FormantTrack analyseFormants(const Sound& sound, const FormantSettings& settings, int threads) {
    settings.validate();
    if (sound.frames() < 1 || sound.channels() < 1)
        throw Error(ErrorKind::kInvalidArgument, "formants", "the sound has no samples");
    // Praat's Sound_to_Formant_any: resampled to twice the ceiling unless that is the rate.
    Sound mixed;
    if (sound.channels() > 1)
        mixed =
            Sound(formantMono(sound), 1, sound.rateHz(), sound.firstSampleTime(), sound.endTime());
    const Sound& mono = sound.channels() > 1 ? mixed : sound;
    const double nyquist = 0.5 / mono.samplePeriod();
    const bool keep = std::fabs(settings.ceiling / nyquist - 1.0) < 1.0e-12;
    const Sound resampled = keep ? Sound() : resample(mono, 2.0 * settings.ceiling, 50);
    const Sound& analysed = keep ? mono : resampled;
    FormantSetup s;
    s.order = settings.order();
    s.dx = analysed.samplePeriod();
    s.x1 = analysed.firstSampleTime();
    s.nyquist = 0.5 / s.dx;
    const auto in = analysed.channel(0);
    s.samples.assign(in.begin(), in.end());
    const long nx = static_cast<long>(s.samples.size());

    const double dt = settings.timeStep > 0.0 ? settings.timeStep : settings.windowLength / 4.0;
    const double physicalDuration = static_cast<double>(nx) * s.dx;
    double dtWindow = 2.0 * settings.windowLength;
    long frames = 1 + static_cast<long>(std::floor((physicalDuration - dtWindow) / dt));
    long windowSamples = static_cast<long>(std::floor(dtWindow / s.dx));
    s.halfWindow = windowSamples / 2;
    if (windowSamples < s.order + 1)
        throw Error(ErrorKind::kInvalidArgument, "formants",
                    fmt::format("the {} s window holds {} samples at {} Hz, fewer than the LPC "
                                "order {} + 1 (Praat: window too short)",
                                dtWindow, windowSamples, 2.0 * s.nyquist, s.order));
    double t1 = s.x1 + 0.5 * (physicalDuration - s.dx - static_cast<double>(frames - 1) * dt);
    if (frames < 1) {
        frames = 1;
        t1 = s.x1 + 0.5 * physicalDuration;
        windowSamples = nx;
    }
    // Pre-emphasis, from the end so that each sample uses its predecessor's original value.
    const double preEmphasis = std::exp(-2.0 * std::numbers::pi * settings.preEmphasisFrom * s.dx);
    for (long i = nx - 1; i >= 1; --i)
        s.samples[static_cast<std::size_t>(i)] -=
            preEmphasis * s.samples[static_cast<std::size_t>(i - 1)];
    // Praat's Gaussian window, zero at the edges.
    s.window.resize(static_cast<std::size_t>(windowSamples));
    const double imid = 0.5 * static_cast<double>(windowSamples + 1), edge = std::exp(-12.0);
    for (long i = 1; i <= windowSamples; ++i) {
        const double d = static_cast<double>(i) - imid;
        s.window[static_cast<std::size_t>(i - 1)] =
            (std::exp(-48.0 * d * d / static_cast<double>(windowSamples + 1) /
                      static_cast<double>(windowSamples + 1)) -
             edge) /
            (1.0 - edge);
    }

    FormantTrack track;
    track.firstTime = t1;
    track.timeStep = dt;
    track.maxFormants = (s.order + 1) / 2;
    const auto n = static_cast<std::size_t>(frames);
    track.counts.assign(n, 0);
    track.intensity.assign(n, 0.0);
    const std::size_t cells = n * static_cast<std::size_t>(track.maxFormants);
    track.frequencies.assign(cells, std::numeric_limits<double>::quiet_NaN());
    track.bandwidths.assign(cells, std::numeric_limits<double>::quiet_NaN());

    const std::int64_t blocks = (frames + kFormantBlock - 1) / kFormantBlock;
    auto run = [&](std::int64_t firstBlock, std::int64_t endBlock) {
        FormantWorker w;
        w.a.resize(static_cast<std::size_t>(s.order));
        w.c.resize(static_cast<std::size_t>(s.order) + 1);
        w.roots.resize(static_cast<std::size_t>(s.order));
        for (std::int64_t b = firstBlock; b < endBlock; ++b) {
            w.haveSeeds = false;
            const std::int64_t end = std::min<std::int64_t>(frames, (b + 1) * kFormantBlock);
            for (std::int64_t f = b * kFormantBlock; f < end; ++f)
                analyseFormantFrame(s, t1 + static_cast<double>(f) * dt, w, track, f);
        }
    };
    const std::int64_t workers = std::clamp<std::int64_t>(threads, 1, blocks);
    if (workers <= 1) {
        run(0, blocks);
    } else {
        std::vector<std::thread> pool;
        for (std::int64_t k = 0; k < workers; ++k)
            pool.emplace_back(run, blocks * k / workers, blocks * (k + 1) / workers);
        for (auto& th : pool) th.join();
    }
    return track;
}

}  // namespace prosodb::dsp
