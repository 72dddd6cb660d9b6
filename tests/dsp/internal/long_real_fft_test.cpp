// tests/dsp/internal/long_real_fft_test.cpp: the half-length complex route gives RealFft's
// transforms (FFTW's r2c and c2r) to rounding, both ways, at several sizes.
#include "dsp/internal/long_real_fft.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "dsp/internal/real_fft.h"
#include "schema/error.h"

namespace prosodb::dsp {
namespace {

TEST(LongRealFftTest, forwardAndBackwardMatchRealFft) {
    std::mt19937 rng(4);
    std::normal_distribution<double> gauss(0.0, 1.0);
    for (std::size_t n : {8u, 12u, 64u, 4096u, 1u << 15}) {
        RealFft reference(n);
        LongRealFft ours(n);
        for (std::size_t i = 0; i < n; ++i) reference.real()[i] = ours.real()[i] = gauss(rng);
        reference.forward();
        ours.forward();
        double worst = 0.0, scale = std::sqrt(static_cast<double>(n));
        for (std::size_t k = 0; k <= n / 2; ++k)
            worst = std::max(worst, std::abs(reference.spectrum()[k] - ours.spectrum()[k]));
        EXPECT_LT(worst, 1e-13 * scale) << n;
        // A spectrum with imaginary parts at DC and Nyquist, which c2r ignores.
        for (std::size_t k = 0; k <= n / 2; ++k)
            reference.spectrum()[k] = ours.spectrum()[k] = {gauss(rng), gauss(rng)};
        reference.spectrum()[0].imag(0.0);
        reference.spectrum()[n / 2].imag(0.0);
        reference.backward();
        ours.backward();
        worst = 0.0;
        for (std::size_t i = 0; i < n; ++i)
            worst = std::max(worst, std::fabs(reference.real()[i] - ours.real()[i]));
        EXPECT_LT(worst, 1e-13 * scale) << n;
    }
}

TEST(LongRealFftTest, aSizeNotAMultipleOfFourIsAnError) {
    EXPECT_THROW(LongRealFft(10), schema::Error);
    EXPECT_THROW(LongRealFft(4), schema::Error);
}

}  // namespace
}  // namespace prosodb::dsp
