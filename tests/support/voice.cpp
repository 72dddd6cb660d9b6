// tests/support/voice.cpp: the glottal-pulse synthesiser.
#include "tests/support/voice.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

namespace prosodb::testing {

namespace {

// Rosenberg's pulse at phase p in [0, 1): opening over 40 % of the period, closing over 16 %.
double rosenberg(double p) {
    constexpr double kOpen = 0.40, kClose = 0.16;
    if (p < kOpen) return 0.5 * (1.0 - std::cos(std::numbers::pi * p / kOpen));
    if (p < kOpen + kClose) return std::cos(0.5 * std::numbers::pi * (p - kOpen) / kClose);
    return 0.0;
}

// A two-pole resonator normalised to unit gain at DC.
struct Resonator {
    Resonator(double hz, double bandwidth, double rate) {
        const double r = std::exp(-std::numbers::pi * bandwidth / rate);
        b1 = 2.0 * r * std::cos(2.0 * std::numbers::pi * hz / rate);
        b2 = -r * r;
        gain = 1.0 - b1 - b2;
    }
    double operator()(double x) {
        const double y = gain * x + b1 * y1 + b2 * y2;
        y2 = y1;
        y1 = y;
        return y;
    }
    double b1, b2, gain, y1 = 0.0, y2 = 0.0;
};

}  // namespace

double Voice::f0At(double t) const {
    const long i = std::lround(t * rateHz - 0.5);
    if (i < 0 || i >= static_cast<long>(f0.size())) return 0.0;
    return f0[static_cast<std::size_t>(i)];
}

bool Voice::steadyAround(double t, double halfWidth) const {
    const long from = std::lround((t - halfWidth) * rateHz),
               to = std::lround((t + halfWidth) * rateHz);
    if (from < 0 || to >= static_cast<long>(f0.size())) return false;
    const bool voiced = f0[static_cast<std::size_t>(from)] > 0.0;
    for (long i = from; i <= to; ++i)
        if ((f0[static_cast<std::size_t>(i)] > 0.0) != voiced) return false;
    return true;
}

Voice synthVoice(const std::vector<VoiceSegment>& segments,
                 double rateHz,
                 double snrDb,
                 unsigned seed) {
    Voice v;
    v.rateHz = rateHz;
    Resonator f1(600, 80, rateHz), f2(1200, 100, rateHz), f3(2500, 150, rateHz);
    double phase = 0.0, previous = 0.0;
    for (const auto& seg : segments) {
        const long n = std::lround(seg.seconds * rateHz);
        for (long i = 0; i < n; ++i) {
            double f = 0.0;
            if (seg.f0Start > 0.0)
                f = seg.f0Start * std::pow(seg.f0End / seg.f0Start,
                                           static_cast<double>(i) / static_cast<double>(n));
            const double pulse = f > 0.0 ? rosenberg(phase) * seg.level : 0.0;
            if (f > 0.0) {
                phase += f / rateHz;
                phase -= std::floor(phase);
            } else {
                phase = 0.0;
            }
            const double radiated = pulse - previous;  // lip radiation: a first difference
            previous = pulse;
            v.samples.push_back(f3(f2(f1(radiated))) * 4.0);
            v.f0.push_back(f);
        }
    }
    double peak = 0.0;
    for (double s : v.samples) peak = std::max(peak, std::fabs(s));
    if (peak > 0.0)
        for (double& s : v.samples) s *= 0.5 / peak;
    if (std::isfinite(snrDb)) {
        double power = 0.0;
        long voiced = 0;
        for (std::size_t i = 0; i < v.samples.size(); ++i)
            if (v.f0[i] > 0.0) {
                power += v.samples[i] * v.samples[i];
                ++voiced;
            }
        power /= static_cast<double>(std::max(1L, voiced));
        std::mt19937 rng(seed);
        std::normal_distribution<double> noise(0.0,
                                               std::sqrt(power / std::pow(10.0, snrDb / 10.0)));
        for (double& s : v.samples) s += noise(rng);
    }
    return v;
}

}  // namespace prosodb::testing
