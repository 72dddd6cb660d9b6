// fitting/lowpass_filter.cpp: Butterworth biquads and forward-backward filtering.
#include "fitting/lowpass_filter.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "schema/error.h"

namespace prosodb::fitting {

ButterworthLowpass::ButterworthLowpass(double cutoffHz, double rateHz, int order)
    : m_cutoff(cutoffHz), m_rate(rateHz), m_order(order) {
    if (!(rateHz > 0) || !(cutoffHz > 0) || !(cutoffHz < rateHz / 2) || order < 2 || order > 8 ||
        order % 2 != 0) {
        throw schema::Error(schema::ErrorKind::kInvalidArgument, "low-pass filter",
                            fmt::format("cut-off {} Hz at {} Hz, order {}: needs 0 < cut-off < "
                                        "rate/2 and an even order 2-8",
                                        cutoffHz, rateHz, order));
    }
    const double k = std::tan(std::numbers::pi * cutoffHz / rateHz);
    for (int s = 0; s < order / 2; ++s) {
        // Each pole pair of the analogue prototype, with its quality factor, through the
        // bilinear transform.
        const double theta = std::numbers::pi * (2.0 * s + 1.0) / (2.0 * order);
        const double q = 1.0 / (2.0 * std::cos(theta));
        const double norm = 1.0 / (1.0 + k / q + k * k);
        Biquad b{};
        b.b0 = k * k * norm;
        b.b1 = 2 * b.b0;
        b.b2 = b.b0;
        b.a1 = 2 * (k * k - 1) * norm;
        b.a2 = (1 - k / q + k * k) * norm;
        m_sections.push_back(b);
    }
}

double ButterworthLowpass::zeroPhaseGain(double hz) const {
    const double ratio =
        std::tan(std::numbers::pi * hz / m_rate) / std::tan(std::numbers::pi * m_cutoff / m_rate);
    return 1.0 / (1.0 + std::pow(ratio, 2.0 * m_order));
}

void ButterworthLowpass::pass(std::vector<double>& x) const {
    for (const Biquad& s : m_sections) {
        // Transposed direct form II, started in the steady state of the first sample.
        const double u = x.front();
        double z2 = (s.b2 - s.a2) * u;
        double z1 = (s.b1 - s.a1) * u + z2;
        for (double& v : x) {
            const double y = s.b0 * v + z1;
            z1 = s.b1 * v - s.a1 * y + z2;
            z2 = s.b2 * v - s.a2 * y;
            v = y;
        }
    }
}

void ButterworthLowpass::filtfilt(std::span<double> signal) const {
    const std::size_t n = signal.size();
    if (n < 3) return;
    const auto wanted = static_cast<std::size_t>(std::ceil(3.0 * m_rate / m_cutoff));
    const std::size_t pad = std::min(wanted, n - 1);
    std::vector<double> x;
    x.reserve(n + 2 * pad);
    for (std::size_t i = pad; i >= 1; --i) x.push_back(2 * signal[0] - signal[i]);
    x.insert(x.end(), signal.begin(), signal.end());
    for (std::size_t i = 1; i <= pad; ++i) x.push_back(2 * signal[n - 1] - signal[n - 1 - i]);
    pass(x);
    std::reverse(x.begin(), x.end());
    pass(x);
    std::reverse(x.begin(), x.end());
    std::copy(x.begin() + static_cast<std::ptrdiff_t>(pad),
              x.begin() + static_cast<std::ptrdiff_t>(pad + n), signal.begin());
}

void lowpassTake(schema::MocapTake& take, double cutoffHz, int order) {
    const ButterworthLowpass filter(cutoffHz, take.frameRate, order);
    const std::size_t m = take.markerCount();
    const auto frames = static_cast<std::size_t>(take.frames);
    std::vector<double> run;
    for (std::size_t j = 0; j < m; ++j) {
        std::size_t f = 0;
        while (f < frames) {
            if (!take.valid[f * m + j]) {
                ++f;
                continue;
            }
            const std::size_t start = f;
            while (f < frames && take.valid[f * m + j]) ++f;
            for (std::size_t k = 0; k < 3; ++k) {
                run.clear();
                for (std::size_t g = start; g < f; ++g)
                    run.push_back(take.positions[(g * m + j) * 3 + k]);
                filter.filtfilt(run);
                for (std::size_t g = start; g < f; ++g)
                    take.positions[(g * m + j) * 3 + k] = static_cast<float>(run[g - start]);
            }
        }
    }
}

}  // namespace prosodb::fitting
