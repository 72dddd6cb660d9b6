// tests/support/pink_noise.cpp: Paul Kellet's pink-noise filter ("refined" version, 1999).
#include "tests/support/pink_noise.h"

#include <algorithm>
#include <cmath>
#include <random>

namespace prosodb::testing {

std::vector<double> pinkNoise(std::size_t n, unsigned seed) {
    std::mt19937 random(seed);
    std::normal_distribution<double> white(0.0, 1.0);
    double b0 = 0, b1 = 0, b2 = 0, b3 = 0, b4 = 0, b5 = 0, b6 = 0;
    std::vector<double> out(n);
    double power = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        const double w = white(random);
        b0 = 0.99886 * b0 + w * 0.0555179;
        b1 = 0.99332 * b1 + w * 0.0750759;
        b2 = 0.96900 * b2 + w * 0.1538520;
        b3 = 0.86650 * b3 + w * 0.3104856;
        b4 = 0.55000 * b4 + w * 0.5329522;
        b5 = -0.7616 * b5 - w * 0.0168980;
        out[i] = b0 + b1 + b2 + b3 + b4 + b5 + b6 + w * 0.5362;
        b6 = w * 0.115926;
        power += out[i] * out[i];
    }
    const double rms = n > 0 ? std::sqrt(power / static_cast<double>(n)) : 1.0;
    for (double& v : out) v /= rms;
    return out;
}

std::vector<double> addPinkNoise(const std::vector<double>& signal, double snrDb, unsigned seed) {
    double power = 0.0;
    for (double v : signal) power += v * v;
    power /= std::max<std::size_t>(1, signal.size());
    const double gain = std::sqrt(power / std::pow(10.0, snrDb / 10.0));
    std::vector<double> noise = pinkNoise(signal.size(), seed);
    for (std::size_t i = 0; i < signal.size(); ++i) noise[i] = signal[i] + gain * noise[i];
    return noise;
}

}  // namespace prosodb::testing
