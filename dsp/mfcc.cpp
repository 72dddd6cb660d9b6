// dsp/mfcc.cpp: sphinxbase's fe_sigproc (pre-emphasis, Hamming, power spectrum, mel filters, log,
// DCT, lifter) in double precision, its filter bank in single precision as sphinxbase builds it.
#include "dsp/mfcc.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "dsp/internal/real_fft.h"
#include "schema/error.h"

namespace prosodb::dsp {

using schema::Error;
using schema::ErrorKind;

namespace {

constexpr double kMfccLogFloor = 1e-4;  // sphinxbase's LOG_FLOOR, added before the log.

float mfccMel(float hz) {
    return static_cast<float>(2595.0 * std::log10(1.0 + hz / 700.0));
}
float mfccMelInverse(float mel) {
    return static_cast<float>(700.0 * (std::pow(10.0, mel / 2595.0) - 1.0));
}

// sphinxbase's fe_noise.c: spectral subtraction on the mel power spectrum, the noise tracked as
// a lower envelope of the smoothed power, with temporal masking and gain smoothing.
class MfccNoiseRemover {
public:
    explicit MfccNoiseRemover(int filters)
        : m_power(static_cast<std::size_t>(filters)),
          m_noise(m_power.size()),
          m_floor(m_power.size()),
          m_peak(m_power.size()),
          m_signal(m_power.size()),
          m_gain(m_power.size()) {}

    void apply(std::vector<double>& mel) {
        constexpr double kMaxGain = 20.0, kLambdaPower = 0.7, kLambdaT = 0.85, kMuT = 0.2;
        constexpr int kSmooth = 4;
        const std::size_t n = mel.size();
        if (m_first) {
            for (std::size_t i = 0; i < n; ++i) {
                m_power[i] = mel[i];
                m_noise[i] = m_floor[i] = mel[i] / kMaxGain;
                m_peak[i] = 0.0;
            }
            m_first = false;
        }
        for (std::size_t i = 0; i < n; ++i)
            m_power[i] = kLambdaPower * m_power[i] + (1.0 - kLambdaPower) * mel[i];
        lowerEnvelope(m_power, m_noise);
        for (std::size_t i = 0; i < n; ++i) m_signal[i] = std::max(1.0, m_power[i] - m_noise[i]);
        lowerEnvelope(m_signal, m_floor);
        for (std::size_t i = 0; i < n; ++i) {  // Temporal masking.
            const double in = m_signal[i];
            m_peak[i] *= kLambdaT;
            if (m_signal[i] < kLambdaT * m_peak[i]) m_signal[i] = m_peak[i] * kMuT;
            if (in > m_peak[i]) m_peak[i] = in;
        }
        for (std::size_t i = 0; i < n; ++i) {
            m_signal[i] = std::max(m_signal[i], m_floor[i]);
            m_gain[i] = m_signal[i] < kMaxGain * m_power[i] ? m_signal[i] / m_power[i] : kMaxGain;
            m_gain[i] = std::max(m_gain[i], 1.0 / kMaxGain);
        }
        const int last = static_cast<int>(n) - 1;
        for (int i = 0; i <= last; ++i) {
            const int lo = std::max(0, i - kSmooth), hi = std::min(last, i + kSmooth);
            double coef = 0.0;
            for (int j = lo; j <= hi; ++j) coef += m_gain[static_cast<std::size_t>(j)];
            mel[static_cast<std::size_t>(i)] *= coef / (hi - lo + 1);
        }
    }

private:
    static void lowerEnvelope(const std::vector<double>& x, std::vector<double>& floor) {
        constexpr double kA = 0.995, kB = 0.5;
        for (std::size_t i = 0; i < x.size(); ++i)
            floor[i] = x[i] >= floor[i] ? kA * floor[i] + (1.0 - kA) * x[i]
                                        : kB * floor[i] + (1.0 - kB) * x[i];
    }

    std::vector<double> m_power, m_noise, m_floor, m_peak, m_signal, m_gain;
    bool m_first = true;
};

struct MfccFilter {
    int firstBin = 0;
    std::vector<double> weights;
};

// fe_build_melfilters: triangles equally spaced on the mel scale, edges rounded to DFT bins,
// in float32 as sphinxbase computes them so that the rounding lands on the same bins.
std::vector<MfccFilter> mfccFilters(const MfccSettings& s, double rateHz) {
    const float melMin = mfccMel(static_cast<float>(s.lowerHz));
    const float melMax = mfccMel(static_cast<float>(s.upperHz));
    const float melStep = (melMax - melMin) / static_cast<float>(s.filters + 1);
    const float binHz = static_cast<float>(rateHz) / static_cast<float>(s.fftSize);
    std::vector<MfccFilter> filters(static_cast<std::size_t>(s.filters));
    for (int i = 0; i < s.filters; ++i) {
        float edges[3];
        for (int j = 0; j < 3; ++j) {
            edges[j] = mfccMelInverse(static_cast<float>(i + j) * melStep + melMin);
            if (s.roundFilters)
                edges[j] = static_cast<float>(static_cast<int>(edges[j] / binHz + 0.5f)) * binHz;
        }
        MfccFilter& f = filters[static_cast<std::size_t>(i)];
        f.firstBin = -1;
        for (int j = 0; j <= s.fftSize / 2; ++j) {
            const float hz = static_cast<float>(j) * binHz;
            if (hz < edges[0]) continue;
            if (hz > edges[2] || j == s.fftSize / 2) break;
            if (f.firstBin < 0) f.firstBin = j;
            float lo = (hz - edges[0]) / (edges[1] - edges[0]);
            float hi = (edges[2] - hz) / (edges[2] - edges[1]);
            if (s.unitArea) {
                lo *= 2.0f / (edges[2] - edges[0]);
                hi *= 2.0f / (edges[2] - edges[0]);
            }
            f.weights.push_back(static_cast<double>(lo < hi ? lo : hi));
        }
        if (f.firstBin < 0) f.firstBin = 0;
    }
    return filters;
}

void mfccValidate(const MfccSettings& s, double rateHz) {
    auto bad = [](const std::string& what) {
        throw Error(ErrorKind::kInvalidArgument, "MFCC settings", what);
    };
    if (!(rateHz > 0.0)) bad(fmt::format("sample rate {} Hz is not positive", rateHz));
    if (!(s.frameRateHz > 0.0) || s.frameRateHz > rateHz)
        bad(fmt::format("frame rate {} Hz is not in (0, {}]", s.frameRateHz, rateHz));
    if (!(s.windowSeconds > 0.0) || s.windowSeconds * rateHz < 2.0)
        bad(fmt::format("window {} s is under two samples", s.windowSeconds));
    const long window = std::lround(s.windowSeconds * rateHz);
    if (s.fftSize < window || s.fftSize < 4 || (s.fftSize & (s.fftSize - 1)) != 0)
        bad(fmt::format("FFT size {} is not a power of two >= the window's {} samples", s.fftSize,
                        window));
    if (s.filters < 1 || s.filters > s.fftSize / 2)
        bad(fmt::format("{} filters is not in [1, {}]", s.filters, s.fftSize / 2));
    if (s.cepstra < 1 || s.cepstra > s.filters)
        bad(fmt::format("{} cepstra is not in [1, {} filters]", s.cepstra, s.filters));
    if (!(s.lowerHz >= 0.0) || !(s.upperHz > s.lowerHz) || s.upperHz > rateHz / 2.0 + 1e-6)
        bad(fmt::format("filter bank {}-{} Hz is not within [0, {}] Hz", s.lowerHz, s.upperHz,
                        rateHz / 2.0));
    if (s.lifter < 0) bad(fmt::format("lifter {} is negative", s.lifter));
    if (!(s.inputScale > 0.0)) bad(fmt::format("input scale {} is not positive", s.inputScale));
}

}  // namespace

MfccSettings mfccSettingsFor(const schema::AcousticFrontEnd& fe) {
    MfccSettings s;
    s.frameRateHz = fe.frameRateHz;
    s.windowSeconds = fe.windowSeconds;
    s.fftSize = fe.fftSize;
    s.preEmphasis = fe.preEmphasis;
    s.lowerHz = fe.lowerHz;
    s.upperHz = fe.upperHz;
    s.filters = fe.filters;
    s.cepstra = fe.cepstra;
    if (fe.transform == "legacy")
        s.transform = CepstralTransform::kLegacy;
    else if (fe.transform == "dct")
        s.transform = CepstralTransform::kDct;
    else if (fe.transform == "htk")
        s.transform = CepstralTransform::kHtk;
    else
        throw Error(ErrorKind::kUnsupported, "feat.params",
                    "cepstral transform \"" + fe.transform + "\"");
    s.lifter = fe.lifter;
    s.unitArea = fe.unitArea;
    s.roundFilters = fe.roundFilters;
    s.removeDc = fe.removeDc;
    s.removeNoise = fe.removeNoise;
    return s;
}

FeatureMatrix computeMfcc(const Sound& sound, const MfccSettings& s) {
    const double rate = sound.rateHz();
    mfccValidate(s, rate);
    const int window = static_cast<int>(s.windowSeconds * rate + 0.5);
    const int shift = static_cast<int>(rate / s.frameRateHz + 0.5);
    const std::int64_t n = sound.channels() > 0 ? sound.frames() : 0;
    FeatureMatrix out;
    out.dims = s.cepstra;
    out.step = static_cast<double>(shift) / rate;
    out.firstTime = sound.firstSampleTime() + 0.5 * (window - 1) / rate;
    if (n < window) return out;
    std::int64_t frames = 1 + (n - window) / shift;
    if (n - frames * shift > 0) ++frames;  // sphinx_fe's last, zero-padded frame.
    out.frames = static_cast<int>(frames);
    out.values.assign(static_cast<std::size_t>(frames) * static_cast<std::size_t>(s.cepstra), 0.0f);

    const std::span<const double> x = sound.channel(0);
    std::vector<double> hamming(static_cast<std::size_t>(window));
    for (int i = 0; i < window; ++i)
        hamming[static_cast<std::size_t>(i)] =
            0.54 - 0.46 * std::cos(2.0 * std::numbers::pi * i / (window - 1.0));
    const std::vector<MfccFilter> filters = mfccFilters(s, rate);
    std::vector<std::vector<double>> cosines(
        static_cast<std::size_t>(s.cepstra),
        std::vector<double>(static_cast<std::size_t>(s.filters)));
    for (int i = 0; i < s.cepstra; ++i)
        for (int j = 0; j < s.filters; ++j)
            cosines[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)] =
                std::cos(std::numbers::pi / s.filters * i * (j + 0.5));
    std::vector<double> lifter(static_cast<std::size_t>(s.cepstra), 1.0);
    if (s.lifter > 0)
        for (int i = 0; i < s.cepstra; ++i)
            lifter[static_cast<std::size_t>(i)] =
                1.0 + s.lifter / 2.0 * std::sin(i * std::numbers::pi / s.lifter);

    RealFft fft(static_cast<std::size_t>(s.fftSize));
    std::vector<double> power(static_cast<std::size_t>(s.fftSize / 2 + 1));
    std::vector<double> mel(static_cast<std::size_t>(s.filters));
    MfccNoiseRemover noise(s.filters);
    for (std::int64_t f = 0; f < frames; ++f) {
        const std::int64_t start = f * shift;
        const int length = static_cast<int>(std::min<std::int64_t>(window, n - start));
        std::span<double> buf = fft.real();
        for (int i = 0; i < length; ++i) {
            const std::int64_t k = start + i;
            const double prior = k > 0 ? x[static_cast<std::size_t>(k - 1)] : 0.0;
            buf[static_cast<std::size_t>(i)] =
                s.inputScale * (x[static_cast<std::size_t>(k)] - s.preEmphasis * prior);
        }
        for (std::size_t i = static_cast<std::size_t>(length); i < buf.size(); ++i) buf[i] = 0.0;
        if (s.removeDc) {
            double mean = 0.0;
            for (int i = 0; i < window; ++i) mean += buf[static_cast<std::size_t>(i)];
            mean /= window;
            for (int i = 0; i < window; ++i) buf[static_cast<std::size_t>(i)] -= mean;
        }
        for (int i = 0; i < window; ++i)
            buf[static_cast<std::size_t>(i)] *= hamming[static_cast<std::size_t>(i)];
        fft.forward();
        const auto spectrum = fft.spectrum();
        for (std::size_t k = 0; k < power.size(); ++k) power[k] = std::norm(spectrum[k]);
        for (int j = 0; j < s.filters; ++j) {
            const MfccFilter& filter = filters[static_cast<std::size_t>(j)];
            double sum = 0.0;
            for (std::size_t k = 0; k < filter.weights.size(); ++k)
                sum += power[static_cast<std::size_t>(filter.firstBin) + k] * filter.weights[k];
            mel[static_cast<std::size_t>(j)] = sum;
        }
        if (s.removeNoise) noise.apply(mel);
        std::vector<double>& logMel = mel;
        for (double& v : logMel) v = std::log(v + kMfccLogFloor);
        std::span<float> cep = out.row(static_cast<int>(f));
        const double nf = s.filters;
        for (int i = 0; i < s.cepstra; ++i) {
            double c = 0.0;
            const auto& cosine = cosines[static_cast<std::size_t>(i)];
            switch (s.transform) {
                case CepstralTransform::kLegacy:
                    for (int j = 0; j < s.filters; ++j)
                        c += logMel[static_cast<std::size_t>(j)] *
                             cosine[static_cast<std::size_t>(j)] *
                             (j == 0 ? (i == 0 ? 0.5 : 1.0) : (i == 0 ? 1.0 : 2.0));
                    c /= i == 0 ? nf : 2.0 * nf;
                    break;
                case CepstralTransform::kDct:
                case CepstralTransform::kHtk:
                    for (int j = 0; j < s.filters; ++j)
                        c += logMel[static_cast<std::size_t>(j)] *
                             cosine[static_cast<std::size_t>(j)];
                    c *= (i == 0 && s.transform == CepstralTransform::kDct) ? std::sqrt(1.0 / nf)
                                                                            : std::sqrt(2.0 / nf);
                    break;
            }
            cep[static_cast<std::size_t>(i)] =
                static_cast<float>(c * lifter[static_cast<std::size_t>(i)]);
        }
    }
    return out;
}

}  // namespace prosodb::dsp
