// dsp/intensity.cpp: Praat's Sound_to_Intensity (fon/Sound_to_Intensity.cpp), direct-form:
// at the default step every sample falls in about eight windows, which costs less than a
// convolution by FFT would.
#include "dsp/intensity.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "schema/error.h"

namespace prosodb::dsp {

using schema::Error;
using schema::ErrorKind;

void IntensitySettings::validate() const {
    if (!(minimumPitch > 0.0) || !std::isfinite(minimumPitch))
        throw Error(ErrorKind::kInvalidArgument, "intensity settings",
                    fmt::format("minimum pitch {} Hz is not positive", minimumPitch));
    if (!(timeStep >= 0.0) || !std::isfinite(timeStep))
        throw Error(ErrorKind::kInvalidArgument, "intensity settings",
                    fmt::format("time step {} s is negative", timeStep));
}

std::string IntensitySettings::toJson() const {
    return fmt::format(R"({{"minimum_pitch":{},"time_step":{},"subtract_mean":{}}})", minimumPitch,
                       timeStep, subtractMean);
}

double besselI0Approx(double x) {
    if (x < 3.75) {
        const double t = (x / 3.75) * (x / 3.75);
        return 1.0 +
               t * (3.5156229 +
                    t * (3.0899424 +
                         t * (1.2067492 + t * (0.2659732 + t * (0.0360768 + t * 0.0045813)))));
    }
    const double t = 3.75 / x;
    return std::exp(x) / std::sqrt(x) *
           (0.39894228 +
            t * (0.01328592 +
                 t * (0.00225319 +
                      t * (-0.00157565 +
                           t * (0.00916281 +
                                t * (-0.02057706 +
                                     t * (0.02635537 + t * (-0.01647633 + t * 0.00392377))))))));
}

namespace {

// Four partial sums let the CPU overlap the additions (the compiler may not reorder them).
double sum(const double* x, long n) {
    double a = 0, b = 0, c = 0, d = 0;
    long i = 0;
    for (; i + 4 <= n; i += 4) {
        a += x[i];
        b += x[i + 1];
        c += x[i + 2];
        d += x[i + 3];
    }
    for (; i < n; ++i) a += x[i];
    return (a + b) + (c + d);
}

double weightedSquares(const double* x, const double* w, long n, double mean) {
    double a = 0, b = 0, c = 0, d = 0;
    long i = 0;
    for (; i + 4 <= n; i += 4) {
        const double x0 = x[i] - mean, x1 = x[i + 1] - mean, x2 = x[i + 2] - mean,
                     x3 = x[i + 3] - mean;
        a += x0 * x0 * w[i];
        b += x1 * x1 * w[i + 1];
        c += x2 * x2 * w[i + 2];
        d += x3 * x3 * w[i + 3];
    }
    for (; i < n; ++i) a += (x[i] - mean) * (x[i] - mean) * w[i];
    return (a + b) + (c + d);
}

}  // namespace

IntensityTrack analyseIntensity(const Sound& sound, const IntensitySettings& settings) {
    settings.validate();
    const double logicalWindow = 3.2 / settings.minimumPitch;
    const double timeStep = settings.timeStep > 0.0 ? settings.timeStep : logicalWindow / 4.0;
    const double physicalWindow = 2.0 * logicalWindow;
    const double halfWindow = 0.5 * physicalWindow;
    const double dx = sound.samplePeriod();
    const long halfSamples = static_cast<long>(std::floor(halfWindow / dx));
    const long windowSamples = 2 * halfSamples + 1;
    std::vector<double> window(static_cast<std::size_t>(windowSamples));
    for (long i = 0; i < windowSamples; ++i) {
        const double x = static_cast<double>(i - halfSamples) * dx / halfWindow;
        const double root = std::sqrt(std::max(0.0, 1.0 - x * x));
        window[static_cast<std::size_t>(i)] =
            besselI0Approx((2.0 * std::numbers::pi * std::numbers::pi + 0.5) * root);
    }
    const FrameGrid grid = shortTermFrames(sound, physicalWindow, timeStep);
    if (grid.count < 1)
        throw Error(
            ErrorKind::kInvalidArgument, "intensity",
            fmt::format("the sound ({} s) is shorter than the {} s window of a {} Hz minimum pitch",
                        sound.duration(), physicalWindow, settings.minimumPitch));
    IntensityTrack track;
    track.firstTime = grid.firstTime;
    track.timeStep = timeStep;
    track.db.resize(static_cast<std::size_t>(grid.count));
    const double x1 = sound.firstSampleTime();
    const long nx = static_cast<long>(sound.frames());
    for (std::int64_t f = 0; f < grid.count; ++f) {
        const double midTime = grid.time(f);
        // 1-based nearest sample, rounded half up exactly as Praat rounds; frame centres fall
        // exactly between two samples at some rates, where the direction matters.
        const long centre = static_cast<long>(std::floor((midTime - x1) / dx + 1.0 + 0.5));
        const long left = std::max(1L, centre - halfSamples);
        const long right = std::min(nx, centre + halfSamples);
        if (right < left)
            throw Error(ErrorKind::kInvalidArgument, "intensity",
                        fmt::format("frame {} has no samples", f));
        const long n = right - left + 1;
        const double* w = window.data() + (left - centre + halfSamples);
        double sumxw = 0.0, sumw = 0.0;
        for (int c = 0; c < sound.channels(); ++c) {
            const double* x = sound.channel(c).data() + (left - 1);
            const double mean = settings.subtractMean ? sum(x, n) / static_cast<double>(n) : 0.0;
            sumxw += weightedSquares(x, w, n, mean);
            sumw += sum(w, n);
        }
        const double ratio = sumxw / sumw / (2.0e-5 * 2.0e-5);
        track.db[static_cast<std::size_t>(f)] = ratio < 1.0e-30 ? -300.0 : 10.0 * std::log10(ratio);
    }
    return track;
}

}  // namespace prosodb::dsp
