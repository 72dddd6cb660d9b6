// tests/dsp/internal/peak_interpolation_test.cpp: the sinc interpolant's analytic derivatives and
// the Newton peak refinement against Praat's Brent search.
#include "dsp/internal/peak_interpolation.h"

#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

namespace prosodb::dsp {
namespace {

// A band-limited, autocorrelation-like curve: a few cosines below a quarter of the sample
// rate, with random phases, plus a little noise.
std::vector<double> bandLimited(unsigned seed, std::size_t n) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::vector<double> y(n, 0.0);
    for (int c = 0; c < 6; ++c) {
        const double w = 0.02 + 1.5 * unit(rng), phase = 6.283 * unit(rng), amplitude = unit(rng);
        for (std::size_t i = 0; i < n; ++i)
            y[i] += amplitude * std::cos(w * static_cast<double>(i) + phase);
    }
    for (double& v : y) v += 0.01 * (unit(rng) - 0.5);
    return y;
}

TEST(PeakInterpolationTest, SincShapeDerivativesMatchCentralDifferencesOfTheInterpolant) {
    const std::vector<double> y = bandLimited(3, 400);
    const double h = 1e-4;
    for (double x : {100.13, 150.5, 200.91, 250.02, 333.77}) {
        const SincShape shape = sincShape(y, x, 70);
        ASSERT_TRUE(shape.valid) << x;
        const double f0 = interpolateSinc(y, x, 70), fp = interpolateSinc(y, x + h, 70),
                     fm = interpolateSinc(y, x - h, 70);
        EXPECT_NEAR(shape.value, f0, 1e-12) << x;
        EXPECT_NEAR(shape.slope, (fp - fm) / (2 * h), 1e-6) << x;
        EXPECT_NEAR(shape.curvature, (fp - 2 * f0 + fm) / (h * h), 1e-3) << x;
    }
}

TEST(PeakInterpolationTest, SincShapeIsInvalidOnASampleAndNearTheEnds) {
    const std::vector<double> y = bandLimited(4, 100);
    EXPECT_FALSE(sincShape(y, 50.0, 70).valid);
    EXPECT_FALSE(sincShape(y, 1.5, 70).valid);   // one sample to the left: linear there
    EXPECT_FALSE(sincShape(y, 99.5, 70).valid);  // one sample to the right
    EXPECT_FALSE(sincShape(y, 0.5, 70).valid);
    EXPECT_TRUE(sincShape(y, 10.5, 70).valid);  // depth clipped to 9, still the sinc
}

TEST(PeakInterpolationTest, NewtonRefinementFindsBrentsMaximumWithinItsToleranceOnEveryPeak) {
    long peaks = 0;
    for (unsigned seed = 1; seed <= 20; ++seed) {
        const std::vector<double> y = bandLimited(seed, 700);
        for (long i = 80; i < 620; ++i) {
            const double* p = y.data() - 1;
            if (!(p[i] > p[i - 1] && p[i] >= p[i + 1])) continue;
            ++peaks;
            const Peak newton = refineMaximum(y, i, 70), brent = refineMaximumByBrent(y, i, 70);
            // Brent stops within 1.5e-8 |x| + 3e-11 (about 1e-5 samples here) of the maximum.
            ASSERT_NEAR(newton.position, brent.position, 2e-5)
                << "seed " << seed << ", sample " << i;
            ASSERT_NEAR(newton.value, brent.value, 1e-9) << "seed " << seed << ", sample " << i;
            // Never lower than Brent's: both sit on the same maximum, Newton nearer its top.
            ASSERT_GE(newton.value, brent.value - 1e-13) << "seed " << seed << ", sample " << i;
        }
    }
    EXPECT_GT(peaks, 1000);
}

TEST(PeakInterpolationTest, RefinementOfAPeakAtTheEdgeOfTheSincFallsBackToBrent) {
    // Next to the first sample the kernel is linear or cubic, not the sinc: Brent decides.
    std::vector<double> y = {0.5, 0.95, 0.9, 0.6, 0.2, 0.0, -0.1, 0.0};
    const Peak newton = refineMaximum(y, 2, 70), brent = refineMaximumByBrent(y, 2, 70);
    EXPECT_EQ(newton.position, brent.position);
    EXPECT_EQ(newton.value, brent.value);
}

TEST(PeakInterpolationTest, RefiningAtEitherEndReturnsTheEndSample) {
    const std::vector<double> y = {3.0, 2.0, 1.0, 2.0, 5.0};
    EXPECT_EQ(refineMaximum(y, 1, 70).position, 1.0);
    EXPECT_EQ(refineMaximum(y, 1, 70).value, 3.0);
    EXPECT_EQ(refineMaximum(y, 5, 70).position, 5.0);
    EXPECT_EQ(refineMaximum(y, 5, 70).value, 5.0);
}

}  // namespace
}  // namespace prosodb::dsp
