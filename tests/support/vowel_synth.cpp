// tests/support/vowel_synth.cpp: Klatt-style cascade resonators driven by a smoothed pulse
// train; each resonator's coefficients follow the formant glide sample by sample.
#include "tests/support/vowel_synth.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

namespace prosodb::testing {

std::vector<double> synthVowels(const std::vector<VowelSpec>& vowels,
                                double rateHz,
                                double snrDb,
                                unsigned seed) {
    std::mt19937 rng(seed);
    std::normal_distribution<double> gauss(0.0, 1.0);
    std::vector<double> out;
    const double dt = 1.0 / rateHz, pi = std::numbers::pi;
    double phase = 0.0;
    double jitter = 0.0;
    for (const auto& v : vowels) {
        const long n = static_cast<long>(v.seconds * rateHz);
        const std::size_t k = v.start.size();
        std::vector<double> y1(k, 0.0), y2(k, 0.0);
        double source1 = 0.0;
        for (long i = 0; i < n; ++i) {
            const double u = n > 1 ? static_cast<double>(i) / static_cast<double>(n - 1) : 0.0;
            const double f0 = v.f0Start * std::pow(v.f0End / v.f0Start, u) * (1.0 + jitter);
            phase += f0 * dt;
            double source = 0.0;
            if (phase >= 1.0) {
                phase -= 1.0;
                source = 1.0;
                jitter = 0.01 * gauss(rng);
            }
            // A one-pole low-pass gives the pulses a glottal-like -6 dB/octave tilt.
            source1 = 0.9 * source1 + source;
            double x = source1;
            for (std::size_t r = 0; r < k; ++r) {
                const FormantSpec& a = v.start[r];
                const FormantSpec& b = v.end.empty() ? a : v.end[r];
                const double f = a.frequency + u * (b.frequency - a.frequency);
                const double bw = a.bandwidth + u * (b.bandwidth - a.bandwidth);
                const double c = -std::exp(-2.0 * pi * bw * dt);
                const double bb = 2.0 * std::exp(-pi * bw * dt) * std::cos(2.0 * pi * f * dt);
                const double aa = 1.0 - bb - c;
                const double y = aa * x + bb * y1[r] + c * y2[r];
                y2[r] = y1[r];
                y1[r] = y;
                x = y;
            }
            out.push_back(x);
        }
    }
    double peak = 0.0, power = 0.0;
    for (double s : out) {
        peak = std::max(peak, std::fabs(s));
        power += s * s;
    }
    if (peak > 0.0)
        for (double& s : out) s *= 0.5 / peak;
    power = out.empty() ? 0.0 : power / static_cast<double>(out.size()) * (0.25 / (peak * peak));
    if (std::isfinite(snrDb) && power > 0.0) {
        const double sd = std::sqrt(power / std::pow(10.0, snrDb / 10.0));
        for (double& s : out) s += sd * gauss(rng);
    }
    return out;
}

}  // namespace prosodb::testing
