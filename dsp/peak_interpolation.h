// dsp/peak_interpolation.h: Praat's windowed-sinc interpolation and Brent peak refinement.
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

// Refines the local maximum of y near the 1-based sample `index` by maximising the sinc
// interpolation of `depth` over [index - 1, index + 1] with Brent's method (tolerance 1e-10),
// as Praat's NUMimproveMaximum does. An index at either end returns that sample.
Peak refineMaximum(std::span<const double> y, long index, int depth);

}  // namespace prosodb::dsp
