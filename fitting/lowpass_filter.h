// fitting/lowpass_filter.h: zero-phase Butterworth low-pass filtering of signals and marker
// trajectories.
#pragma once

#include <span>
#include <vector>

#include "schema/mocap.h"

namespace prosodb::fitting {

// A digital Butterworth low-pass (bilinear transform with pre-warping) as cascaded biquads,
// run forwards and backwards so that it has no phase shift and the squared magnitude
// 1 / (1 + (tan(π f / rate) / tan(π cutoff / rate))^(2 order)).
class ButterworthLowpass {
public:
    // order: even, 2-8. cutoff in Hz, 0 < cutoff < rate / 2. kInvalidArgument otherwise.
    ButterworthLowpass(double cutoffHz, double rateHz, int order = 4);

    // Filters in place, forwards then backwards, with odd-reflection padding at both ends (up
    // to 3 × rate / cutoff samples, never more than the signal) and steady-state start values,
    // so that the ends do not ring. Signals of fewer than 3 samples are left as they are.
    void filtfilt(std::span<double> signal) const;

    // The squared magnitude response of filtfilt at `hz`.
    double zeroPhaseGain(double hz) const;

private:
    struct Biquad {
        double b0, b1, b2, a1, a2;
    };
    void pass(std::vector<double>& x) const;

    double m_cutoff, m_rate;
    int m_order;
    std::vector<Biquad> m_sections;
};

// Filters every marker coordinate of a take over each run of valid frames; missing samples
// stay missing and are not bridged.
void lowpassTake(schema::MocapTake& take, double cutoffHz, int order = 4);

}  // namespace prosodb::fitting
