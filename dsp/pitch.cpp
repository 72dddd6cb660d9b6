// dsp/pitch.cpp: Praat's autocorrelation pitch analysis (fon/Sound_to_Pitch.cpp), on FFTW.
// Indices mirror Praat's 1-based ones where that keeps the frame arithmetic identical.
#include "dsp/pitch.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <thread>

#include <fmt/format.h>

#include "dsp/internal/peak_interpolation.h"
#include "dsp/internal/pitch_path.h"
#include "dsp/internal/real_fft.h"
#include "schema/error.h"

namespace prosodb::dsp {

using schema::Error;
using schema::ErrorKind;

PitchSettings PitchSettings::filteredAcDefaults() {
    PitchSettings s;
    s.method = PitchMethod::kFilteredAc;
    s.pitchFloor = 50.0;
    s.pitchCeiling = 800.0;
    s.silenceThreshold = 0.09;
    s.voicingThreshold = 0.50;
    s.octaveCost = 0.055;
    return s;
}

void PitchSettings::validate() const {
    auto fail = [](const std::string& what) {
        throw Error(ErrorKind::kInvalidArgument, "pitch settings", what);
    };
    if (!(timeStep >= 0.0) || !std::isfinite(timeStep))
        fail(fmt::format("time step {} s is negative", timeStep));
    if (!(pitchFloor > 0.0) || !std::isfinite(pitchFloor))
        fail(fmt::format("pitch floor {} Hz is not positive", pitchFloor));
    if (!(pitchCeiling > pitchFloor) || !std::isfinite(pitchCeiling))
        fail(fmt::format("pitch ceiling {} Hz is not above the floor {} Hz", pitchCeiling,
                         pitchFloor));
    if (maxCandidates < 2 || maxCandidates > 1000)
        fail(fmt::format("max candidates {} is not in [2, 1000]", maxCandidates));
    auto unit = [&](double v, const char* name) {
        if (!(v >= 0.0 && v <= 1.0)) fail(fmt::format("{} {} is not in [0, 1]", name, v));
    };
    unit(silenceThreshold, "silence threshold");
    unit(voicingThreshold, "voicing threshold");
    auto cost = [&](double v, const char* name) {
        if (!(v >= 0.0) || !std::isfinite(v)) fail(fmt::format("{} {} is negative", name, v));
    };
    cost(octaveCost, "octave cost");
    cost(octaveJumpCost, "octave-jump cost");
    cost(voicedUnvoicedCost, "voiced/unvoiced cost");
    if (method == PitchMethod::kFilteredAc && !(attenuationAtTop > 0.0 && attenuationAtTop < 1.0))
        fail(fmt::format("attenuation at top {} is not in (0, 1)", attenuationAtTop));
}

std::string PitchSettings::toJson() const {
    std::string json = fmt::format(
        R"({{"method":"{}","time_step":{},"pitch_floor":{},"pitch_ceiling":{},"max_candidates":{},)"
        R"("very_accurate":{},"silence_threshold":{},"voicing_threshold":{},"octave_cost":{},)"
        R"("octave_jump_cost":{},"voiced_unvoiced_cost":{})",
        method == PitchMethod::kRawAc ? "ac" : "filtered-ac", timeStep, pitchFloor, pitchCeiling,
        maxCandidates, veryAccurate, silenceThreshold, voicingThreshold, octaveCost, octaveJumpCost,
        voicedUnvoicedCost);
    if (method == PitchMethod::kFilteredAc)
        json += fmt::format(R"(,"attenuation_at_top":{})", attenuationAtTop);
    return json + "}";
}

namespace {

constexpr int kSinc70 = 70, kSinc700 = 700;

// Everything that is the same for every frame of one analysis.
struct Setup {
    double dx = 0.0, x1 = 0.0;
    double floor = 0.0, ceiling = 0.0;
    int maxCandidates = 0;
    double voicingThreshold = 0.0, octaveCost = 0.0;
    long nsampPeriod = 0, halfnsampPeriod = 0;
    long nsampWindow = 0, halfnsampWindow = 0;
    long maximumLag = 0, brentIxmax = 0;
    // The lags the candidates and their sinc-30/70 refinements read (at most maximumLag + 71), and
    // two FFT sizes: nsampFft >= window + exactLags, used for every frame, and fullFft >= window +
    // brentIxmax (Praat's range), used only for frames with a sinc-700 refinement, which reads up
    // to brentIxmax. Lags up to N - window come out exact from an N-point FFT; beyond, they wrap.
    long exactLags = 0, nsampFft = 0, fullFft = 0;
    int brentDepth = kSinc70;
    double globalPeak = 0.0;
    std::vector<double> window;   // nsampWindow values.
    std::vector<double> windowR;  // Normalised autocorrelation of the window, lags 0..brentIxmax.
    std::vector<double> inverseWindowR;  // 1 / windowR, so frames multiply instead of divide.
};

// Per-thread buffers; nothing here is allocated per frame.
struct Worker {
    explicit Worker(const Setup& s)
        : fft(static_cast<std::size_t>(s.nsampFft)),
          r(static_cast<std::size_t>(2 * s.brentIxmax + 1)),
          imax(static_cast<std::size_t>(s.maxCandidates) + 1),
          localStrength(static_cast<std::size_t>(s.maxCandidates) + 1) {}
    RealFft fft;
    std::unique_ptr<RealFft> full;  // Made at the first frame that needs it, once per worker.
    std::vector<double> r;          // Lags -brentIxmax..brentIxmax; r[brentIxmax] is lag 0.
    std::vector<long> imax;
    std::vector<double>
        localStrength;  // Per candidate (1-based), its strength less the octave cost.
};

// The frame's element-wise loops, compiled for AVX2 as well and chosen at load time (by the
// CPU's features: "arch=haswell" would test for that very model and miss AMD's). Each
// output is made by the same operations in the same order as in a plain loop, and the AVX2
// clones do not enable FMA, so nothing is fused: results do not depend on the CPU.
using Vec4 = double __attribute__((vector_size(32)));
using Bits4 = long long __attribute__((vector_size(32)));
constexpr Bits4 kAbsoluteBits = {0x7fffffffffffffffLL, 0x7fffffffffffffffLL, 0x7fffffffffffffffLL,
                                 0x7fffffffffffffffLL};

// Four partial sums instead of Praat's one: the mean differs in its last bits only, and the
// additions no longer wait for each other (for the whole sound's mean, 4× faster).
__attribute__((target_clones("avx2", "default"))) double meanOf(const double* z, long count) {
    double partial[4] = {0.0, 0.0, 0.0, 0.0};
    long k = 0;
    for (; k + 4 <= count; k += 4)
        for (int lane = 0; lane < 4; ++lane) partial[lane] += z[k + lane];
    for (; k < count; ++k) partial[0] += z[k];
    return ((partial[0] + partial[1]) + (partial[2] + partial[3])) / static_cast<double>(count);
}

__attribute__((target_clones("avx2", "default"))) void applyWindow(
    const double* in, const double* window, double mean, long count, double* out) {
    for (long j = 0; j < count; ++j) out[j] = (in[j] - mean) * window[j];
}

// max |x[j]| over j < count, starting from `start`; exact in any order.
__attribute__((target_clones("avx2", "default"))) double absoluteMaximum(const double* x,
                                                                         long count,
                                                                         double start) {
    Vec4 m = {start, start, start, start};
    long j = 0;
    for (; j + 4 <= count; j += 4) {
        Bits4 v;
        __builtin_memcpy(&v, x + j, sizeof v);
        const Vec4 a = reinterpret_cast<Vec4>(v & kAbsoluteBits);  // |x|: the sign bit cleared
        m = m < a ? a : m;
    }
    double best = std::max(std::max(m[0], m[1]), std::max(m[2], m[3]));
    for (; j < count; ++j) best = std::max(best, std::fabs(x[j]));
    return best;
}

// max |x[j] - mean| over j < count, starting from `start`; exact in any order.
__attribute__((target_clones("avx2", "default"))) double absoluteDeviationMaximum(const double* x,
                                                                                  long count,
                                                                                  double mean,
                                                                                  double start) {
    Vec4 m = {start, start, start, start};
    long j = 0;
    for (; j + 4 <= count; j += 4) {
        Vec4 v;
        __builtin_memcpy(&v, x + j, sizeof v);
        const Vec4 a = reinterpret_cast<Vec4>(reinterpret_cast<Bits4>(v - mean) & kAbsoluteBits);
        m = m < a ? a : m;
    }
    double best = std::max(std::max(m[0], m[1]), std::max(m[2], m[3]));
    for (; j < count; ++j) best = std::max(best, std::fabs(x[j] - mean));
    return best;
}

// Spectrum bins (re, im) pairs replaced by (re² + im², 0).
__attribute__((target_clones("avx2", "default"))) void powerInPlace(double* bins, long count) {
    for (long b = 0; b < count; ++b) {
        const double re = bins[2 * b], im = bins[2 * b + 1];
        bins[2 * b] = re * re + im * im;
        bins[2 * b + 1] = 0.0;
    }
}

// r[i] = ac[i] / ac[0] / windowR[i] for 1 <= i <= count, by multiplications.
__attribute__((target_clones("avx2", "default"))) void normalise(
    const double* ac, const double* inverseWindowR, double inverseAc0, long count, double* r) {
    for (long i = 1; i <= count; ++i) r[i] = ac[i] * inverseAc0 * inverseWindowR[i];
}

// The frame's windowed autocorrelation, pooled over channels, normalised by the window's into
// w.r for lags 0..brentIxmax (exact up to fft.size() - nsampWindow); returns the local peak.
double autocorrelate(
    const Sound& sound, const Setup& s, Worker& w, RealFft& fft, long rightSample) {
    const long n = static_cast<long>(fft.size());
    double intensity = 0.0;
    for (int c = 0; c < sound.channels(); ++c) {
        const double* z = sound.channel(c).data() - 1;  // 1-based
        const double localMean = meanOf(z + (rightSample - s.nsampPeriod), 2 * s.nsampPeriod);
        double* frame = fft.real().data();
        applyWindow(z + (rightSample - s.halfnsampWindow), s.window.data(), localMean,
                    s.nsampWindow, frame);
        std::fill(frame + s.nsampWindow, frame + n, 0.0);
        const long peakStart = std::max(1L, s.halfnsampWindow + 1 - s.halfnsampPeriod);
        const long peakEnd = std::min(s.nsampWindow, s.halfnsampWindow + s.halfnsampPeriod);
        if (peakEnd >= peakStart)
            intensity =
                absoluteMaximum(frame + (peakStart - 1), peakEnd - peakStart + 1, intensity);
        fft.forward();
        auto spectrum = fft.spectrum();
        // Channels pool their power spectra; the sum is kept in the real parts of a second
        // pass's spectrum, so a mono sound needs no extra buffer.
        if (sound.channels() == 1) {
            powerInPlace(reinterpret_cast<double*>(spectrum.data()),
                         static_cast<long>(spectrum.size()));
        } else {
            static thread_local std::vector<double> sum;
            if (c == 0) sum.assign(spectrum.size(), 0.0);
            for (std::size_t b = 0; b < spectrum.size(); ++b) sum[b] += std::norm(spectrum[b]);
            if (c + 1 == sound.channels())
                for (std::size_t b = 0; b < spectrum.size(); ++b) spectrum[b] = sum[b];
        }
    }
    fft.backward();
    const double* ac = fft.real().data();
    double* r = w.r.data() + s.brentIxmax;  // r[-brentIxmax..brentIxmax]
    r[0] = 1.0;
    const double inverseAc0 = 1.0 / ac[0];
    normalise(ac, s.inverseWindowR.data(), inverseAc0, s.brentIxmax, r);
    for (long i = 1; i <= s.brentIxmax; ++i) r[-i] = r[i];
    return intensity;
}

void analyseFrame(const Sound& sound,
                  const Setup& s,
                  Worker& w,
                  double t,
                  pitch_detail::Candidate* cands,
                  int& count,
                  double& intensity) {
    const long leftSample = static_cast<long>(std::floor((t - s.x1) / s.dx + 1.0));
    const long rightSample = leftSample + 1;
    const double localPeak = autocorrelate(sound, s, w, w.fft, rightSample);
    intensity = localPeak > s.globalPeak ? 1.0 : localPeak / s.globalPeak;
    const double* r = w.r.data() + s.brentIxmax;

    count = 1;
    cands[0] = {0.0, 0.0};
    if (localPeak == 0.0) return;

    const std::span<const double> y(w.r);
    const long offset = -s.brentIxmax - 1;  // y position = lag - offset
    long* imax = w.imax.data();             // 1-based like the candidates
    imax[1] = 0;
    for (long i = 2; i < s.maximumLag && i < s.brentIxmax; ++i) {
        if (!(r[i] > 0.5 * s.voicingThreshold && r[i] > r[i - 1] && r[i] >= r[i + 1])) continue;
        const double dr = 0.5 * (r[i + 1] - r[i - 1]), d2r = 2.0 * r[i] - r[i - 1] - r[i + 1];
        const double frequencyOfMaximum = 1.0 / s.dx / (static_cast<double>(i) + dr / d2r);
        double strengthOfMaximum =
            interpolateSinc(y, 1.0 / s.dx / frequencyOfMaximum - static_cast<double>(offset), 30);
        if (strengthOfMaximum > 1.0) strengthOfMaximum = 1.0 / strengthOfMaximum;
        // Praat's strength with the octave cost, kept per candidate rather than recomputed
        // (with a logarithm) for every candidate each time a peak competes for a full list.
        const double localStrength =
            strengthOfMaximum - s.octaveCost * std::log2(s.floor / frequencyOfMaximum);
        int place = 0;
        if (count < s.maxCandidates) {
            place = ++count;
        } else {
            double weakest = 2.0;
            for (int iweak = 2; iweak <= s.maxCandidates; ++iweak) {
                if (w.localStrength[static_cast<std::size_t>(iweak)] < weakest) {
                    weakest = w.localStrength[static_cast<std::size_t>(iweak)];
                    place = iweak;
                }
            }
            if (localStrength <= weakest) place = 0;
        }
        if (place != 0) {
            cands[place - 1] = {frequencyOfMaximum, strengthOfMaximum};
            imax[place] = i;
            w.localStrength[static_cast<std::size_t>(place)] = localStrength;
        }
    }
    bool wide = false;
    for (int i = 2; i <= count; ++i) wide = wide || cands[i - 1].frequency > 0.3 / s.dx;
    if (wide && s.fullFft != s.nsampFft) {
        // A sinc-700 refinement reads lags up to brentIxmax: the frame again at Praat's size.
        if (!w.full) w.full = std::make_unique<RealFft>(static_cast<std::size_t>(s.fullFft));
        autocorrelate(sound, s, w, *w.full, rightSample);
    }
    for (int i = 2; i <= count; ++i) {
        auto& cand = cands[i - 1];
        const int depth = cand.frequency > 0.3 / s.dx ? kSinc700 : s.brentDepth;
        const Peak peak = refineMaximum(y, imax[i] - offset, depth);
        const double lag = peak.position + static_cast<double>(offset);
        cand.frequency = 1.0 / s.dx / lag;
        cand.strength = peak.value > 1.0 ? 1.0 / peak.value : peak.value;
    }
}

// The smallest of 2^k, 3 · 2^(k-2) and 5 · 2^(k-3) at or above `atLeast` (2^k the power of
// two at or above it).
long fftSizeAtLeast(double atLeast) {
    long power = 8;
    while (static_cast<double>(power) < atLeast) power *= 2;
    long best = power;
    for (long candidate : {power / 4 * 3, power / 8 * 5})
        if (static_cast<double>(candidate) >= atLeast) best = std::min(best, candidate);
    return best;
}

Setup makeSetup(const Sound& sound,
                const PitchSettings& settings,
                double& timeStep,
                FrameGrid& grid) {
    Setup s;
    s.dx = sound.samplePeriod();
    s.x1 = sound.firstSampleTime();
    s.floor = settings.pitchFloor;
    s.voicingThreshold = settings.voicingThreshold;
    s.octaveCost = settings.octaveCost;
    double periodsPerWindow = 3.0;
    s.maxCandidates = settings.maxCandidates;
    if (s.maxCandidates < settings.pitchCeiling / settings.pitchFloor)
        s.maxCandidates = static_cast<int>(std::floor(settings.pitchCeiling / settings.pitchFloor));
    timeStep =
        settings.timeStep > 0.0 ? settings.timeStep : periodsPerWindow / settings.pitchFloor / 4.0;
    double interpolationDepth = 0.5;
    if (settings.veryAccurate) {
        periodsPerWindow *= 2;
        s.brentDepth = kSinc700;
        interpolationDepth = 0.25;
    }
    const double duration = s.dx * static_cast<double>(sound.frames());
    if (settings.pitchFloor < periodsPerWindow / duration)
        throw Error(ErrorKind::kInvalidArgument, "pitch",
                    fmt::format("the pitch floor must not be less than {} Hz for this {} s sound",
                                periodsPerWindow / duration, duration));
    s.nsampPeriod = static_cast<long>(std::floor(1.0 / s.dx / settings.pitchFloor));
    s.halfnsampPeriod = s.nsampPeriod / 2 + 1;
    s.ceiling = std::min(settings.pitchCeiling, 0.5 / s.dx);
    const double dtWindow = periodsPerWindow / settings.pitchFloor;
    s.nsampWindow = static_cast<long>(std::floor(dtWindow / s.dx));
    s.halfnsampWindow = s.nsampWindow / 2 - 1;
    if (s.halfnsampWindow < 2)
        throw Error(ErrorKind::kInvalidArgument, "pitch", "the analysis window is too short");
    s.nsampWindow = s.halfnsampWindow * 2;
    s.maximumLag = std::min(
        static_cast<long>(std::floor(static_cast<double>(s.nsampWindow) / periodsPerWindow)) + 2,
        s.nsampWindow);
    grid = shortTermFrames(sound, dtWindow, timeStep);
    if (grid.count < 1)
        throw Error(ErrorKind::kInvalidArgument, "pitch",
                    "the sound is shorter than one analysis window");
    for (int c = 0; c < sound.channels(); ++c) {
        const auto z = sound.channel(c);
        if (z.empty()) continue;
        const double mean = meanOf(z.data(), static_cast<long>(z.size()));
        s.globalPeak =
            absoluteDeviationMaximum(z.data(), static_cast<long>(z.size()), mean, s.globalPeak);
    }
    // Praat takes the power of two at or above window × (1 + interpolation depth) and reads lags up
    // to brentIxmax. Any size from window + (the largest lag read) up gives the same
    // autocorrelation at those lags (no circular wrap reaches them); the frames use the smallest
    // that covers the lags they read, and FFTW transforms 5 · 2^k and 3 · 2^k points faster than
    // the next power of two (at 44.1 kHz and 75 Hz: 2560 points instead of Praat's 4096).
    s.brentIxmax =
        static_cast<long>(std::floor(static_cast<double>(s.nsampWindow) * interpolationDepth));
    s.exactLags = std::min(s.brentIxmax, s.maximumLag + std::max(30, s.brentDepth) + 1);
    s.fullFft = fftSizeAtLeast(static_cast<double>(s.nsampWindow) * (1 + interpolationDepth));
    s.nsampFft =
        std::min(s.fullFft, fftSizeAtLeast(static_cast<double>(s.nsampWindow + s.exactLags)));
    s.window.resize(static_cast<std::size_t>(s.nsampWindow));
    const double nw = static_cast<double>(s.nsampWindow);
    if (settings.veryAccurate) {
        const double imid = 0.5 * (nw + 1), edge = std::exp(-12.0);
        for (long i = 1; i <= s.nsampWindow; ++i) {
            const double d = static_cast<double>(i) - imid;
            s.window[static_cast<std::size_t>(i - 1)] =
                (std::exp(-48.0 * d * d / (nw + 1) / (nw + 1)) - edge) / (1.0 - edge);
        }
    } else {
        for (long i = 1; i <= s.nsampWindow; ++i)
            s.window[static_cast<std::size_t>(i - 1)] =
                0.5 - 0.5 * std::cos(static_cast<double>(i) * 2 * std::numbers::pi / (nw + 1));
    }
    RealFft fft(static_cast<std::size_t>(s.fullFft));
    auto in = fft.real();
    std::fill(in.begin(), in.end(), 0.0);
    std::copy(s.window.begin(), s.window.end(), in.begin());
    fft.forward();
    for (auto& v : fft.spectrum()) v = std::norm(v);
    fft.backward();
    s.windowR.assign(static_cast<std::size_t>(s.brentIxmax) + 1, 0.0);
    for (long i = 1; i <= s.brentIxmax; ++i)
        s.windowR[static_cast<std::size_t>(i)] = in[static_cast<std::size_t>(i)] / in[0];
    s.windowR[0] = 1.0;
    s.inverseWindowR.resize(s.windowR.size());
    for (std::size_t i = 0; i < s.windowR.size(); ++i) s.inverseWindowR[i] = 1.0 / s.windowR[i];
    return s;
}

// Praat's filtered-ac pre-processing: the whole sound (zero-padded to a power of two) through
// a Gaussian low-pass whose gain at the pitch top is `attenuationAtTop`.
Sound lowPass(const Sound& sound, double top, double attenuationAtTop) {
    const double cutoff = top / std::sqrt(-2.0 * std::log(attenuationAtTop));
    std::size_t n = 2;
    while (n < static_cast<std::size_t>(sound.frames())) n *= 2;
    RealFft fft(n);
    Sound out = sound;
    const double df = sound.rateHz() / static_cast<double>(n);
    for (int c = 0; c < sound.channels(); ++c) {
        auto in = fft.real();
        const auto z = sound.channel(c);
        std::fill(in.begin(), in.end(), 0.0);
        std::copy(z.begin(), z.end(), in.begin());
        fft.forward();
        auto spectrum = fft.spectrum();
        for (std::size_t k = 0; k < spectrum.size(); ++k) {
            const double f = static_cast<double>(k) * df / cutoff;
            spectrum[k] *= std::exp(-0.5 * f * f);
        }
        fft.backward();
        auto dst = out.channel(c);
        for (std::size_t i = 0; i < dst.size(); ++i) dst[i] = in[i] / static_cast<double>(n);
    }
    return out;
}

PitchTrack analyseRaw(const Sound& sound, const PitchSettings& settings, int threads) {
    double timeStep = 0.0;
    FrameGrid grid;
    const Setup s = makeSetup(sound, settings, timeStep, grid);
    PitchTrack track;
    track.firstTime = grid.firstTime;
    track.timeStep = timeStep;
    track.ceiling = s.ceiling;
    const auto frames = static_cast<std::size_t>(grid.count);
    pitch_detail::CandidateTable table;
    table.stride = s.maxCandidates;
    table.count.assign(frames, 1);
    table.candidates.assign(frames * static_cast<std::size_t>(s.maxCandidates), {});
    table.intensity.assign(frames, 0.0);
    if (s.globalPeak == 0.0) {
        track.frequency.assign(frames, 0.0);
        track.strength.assign(frames, 0.0);
        return track;
    }
    auto run = [&](std::size_t from, std::size_t to) {
        Worker w(s);
        for (std::size_t i = from; i < to; ++i)
            analyseFrame(sound, s, w, grid.time(static_cast<std::int64_t>(i)),
                         &table.candidates[i * static_cast<std::size_t>(table.stride)],
                         table.count[i], table.intensity[i]);
    };
    const std::size_t parts = std::clamp<std::size_t>(
        static_cast<std::size_t>(std::max(threads, 1)), 1, std::max<std::size_t>(1, frames / 20));
    if (parts <= 1) {
        run(0, frames);
    } else {
        std::vector<std::thread> pool;
        const std::size_t per = (frames + parts - 1) / parts;
        for (std::size_t p = 0; p < parts; ++p)
            pool.emplace_back(run, std::min(frames, p * per), std::min(frames, (p + 1) * per));
        for (auto& t : pool) t.join();
    }
    pitch_detail::findPath(table, timeStep, s.ceiling, settings, track);
    return track;
}

}  // namespace

PitchTrack analysePitch(const Sound& sound, const PitchSettings& settings, int threads) {
    settings.validate();
    if (sound.frames() == 0)
        throw Error(ErrorKind::kInvalidArgument, "pitch", "the sound has no samples");
    if (settings.method == PitchMethod::kFilteredAc)
        return analyseRaw(lowPass(sound, settings.pitchCeiling, settings.attenuationAtTop),
                          settings, threads);
    return analyseRaw(sound, settings, threads);
}

}  // namespace prosodb::dsp
