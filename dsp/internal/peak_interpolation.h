// dsp/internal/peak_interpolation.h: Praat's windowed-sinc interpolation, its derivatives, peak
// refinement.
#pragma once

#include <span>

namespace prosodb::dsp {

// The value of the band-limited curve through y at position x, where y[k] sits at position
// k + 1 (Praat's 1-based convention). Uses a sinc with a raised-cosine window reaching `depth`
// samples to each side (clipped to the samples available); depth 0 gives the nearest sample,
// 1 linear, 2 cubic. Outside [1, y.size()] the end values are held. NaN for an empty y.
double interpolateSinc(std::span<const double> y, double x, int depth);

struct Peak {
    double position = 0.0;  // Real-valued position (1-based, as above).
    double value = 0.0;
};

// The interpolant of interpolateSinc at x with its first and second derivatives in x, from
// the analytic derivatives of the windowed sinc (the same samples and window). `valid` is false
// where interpolateSinc is not the sinc: x at or outside the ends, x on a sample, or fewer than
// three samples to a side.
struct SincShape {
    double value = 0.0;
    double slope = 0.0;      // d/dx, per sample.
    double curvature = 0.0;  // d²/dx², per sample².
    bool valid = false;
};
SincShape sincShape(std::span<const double> y, double x, int depth);

// Refines the local maximum of y near the 1-based sample `index`: the maximum of the sinc
// interpolation of `depth` over [index - 1, index + 1], as Praat's NUMimproveMaximum finds it.
// Newton steps on sincShape's slope, seeded by the parabola through the three samples, stop
// within 2e-10 samples of the maximum; where they do not converge inside the interval to a
// maximum at least as high as the sample, refineMaximumByBrent decides. An index at either end
// returns that sample.
Peak refineMaximum(std::span<const double> y, long index, int depth);

// Praat's own search: Brent's method on -interpolateSinc over [index - 1, index + 1],
// tolerance 1e-10 (within about 1.5e-8 |x| samples of the maximum), 10 to 15 evaluations.
Peak refineMaximumByBrent(std::span<const double> y, long index, int depth);

}  // namespace prosodb::dsp
