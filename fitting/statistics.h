// fitting/statistics.h: descriptive statistics and the two-group tests of a comparison (Welch's t,
// Cohen's d).
#pragma once

#include <cstddef>
#include <span>

namespace prosodb::fitting {

// n, mean and sample standard deviation (divisor n − 1) of the finite values of a sample;
// NaN values are missing data and are skipped (infinities are kept and poison the result).
// n == 0: mean and sd are NaN. n == 1: mean is the value, sd is NaN.
struct SampleSummary {
    std::size_t n = 0;
    double mean = 0.0;
    double sd = 0.0;
};

SampleSummary summarise(std::span<const double> values);

// Why a test's numbers are what they are.
enum class TestStatus {
    kOk,             // Both groups have n >= 2 and not both variances are 0.
    kTooFewSamples,  // A group has n < 2: t, df, p and d are NaN.
    kZeroVariance,   // Both variances are 0: t = d = 0 and p = 1 when the means are equal,
                     // t = d = ±∞ and p = 0 when they differ; df is NaN.
};

// Welch's unequal-variance t test of a − b: t = (mean_a − mean_b) / sqrt(s_a²/n_a + s_b²/n_b),
// df by Welch–Satterthwaite, p two-sided from Student's t with that (fractional) df.
struct WelchTest {
    double t = 0.0;
    double df = 0.0;
    double p = 1.0;
    TestStatus status = TestStatus::kOk;
};

WelchTest welchTest(const SampleSummary& a, const SampleSummary& b);

// Cohen's d of a − b with the pooled sd sqrt(((n_a − 1)s_a² + (n_b − 1)s_b²) / (n_a + n_b − 2)).
// NaN when a group has n < 2; with a pooled sd of 0: 0 for equal means, ±∞ otherwise.
double cohensD(const SampleSummary& a, const SampleSummary& b);

// P(|T| >= |t|) for Student's t with df > 0 degrees of freedom (fractional allowed; df = ∞ is
// the normal). NaN for a NaN t or df <= 0.
double twoSidedTP(double t, double df);

}  // namespace prosodb::fitting
