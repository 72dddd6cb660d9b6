// tests/fitting/statistics_test.cpp: Welch's t, its df and p, Cohen's d against values worked out
// by hand.
//
// The expected numbers below come from the textbook formulas evaluated by hand (shown in the
// comments), not from our code. p values use the closed forms of Student's t for even ν
// (θ = atan(t / √ν): P(|T| < t) = sin θ for ν = 2, sin θ (1 + cos²θ / 2) for ν = 4) and, for a
// fractional df, an independent Simpson integration of the t density in this file.
#include "fitting/statistics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include <gtest/gtest.h>

namespace prosodb::fitting {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// 1 − 2 ∫₀^|t| f(u) du with Student's density f, by composite Simpson with 20,000 intervals.
double simpsonTwoSidedP(double t, double nu) {
    const double c =
        std::exp(std::lgamma((nu + 1) / 2) - std::lgamma(nu / 2)) / std::sqrt(nu * M_PI);
    auto f = [&](double u) { return c * std::pow(1 + u * u / nu, -(nu + 1) / 2); };
    const int n = 20000;
    const double h = std::fabs(t) / n;
    double sum = f(0) + f(std::fabs(t));
    for (int i = 1; i < n; ++i) sum += (i % 2 ? 4 : 2) * f(i * h);
    return 1 - 2 * sum * h / 3;
}

TEST(StatisticsTest, SummaryGivesMeanAndSampleSdWithNMinusOne) {
    const std::vector<double> a{2, 4, 4, 4, 5, 5, 7, 9};  // Σ(x − 5)² = 32, 32 / 7
    const SampleSummary s = summarise(a);
    EXPECT_EQ(s.n, 8u);
    EXPECT_DOUBLE_EQ(s.mean, 5.0);
    EXPECT_NEAR(s.sd, std::sqrt(32.0 / 7.0), 1e-12);
}

TEST(StatisticsTest, SummarySkipsMissingValues) {
    const std::vector<double> a{1, kNaN, 3, kNaN};
    const SampleSummary s = summarise(a);
    EXPECT_EQ(s.n, 2u);
    EXPECT_DOUBLE_EQ(s.mean, 2.0);
    EXPECT_NEAR(s.sd, std::sqrt(2.0), 1e-12);
}

TEST(StatisticsTest, SummaryOfOneValueHasNoSdAndOfNoneNoMean) {
    const SampleSummary one = summarise(std::vector<double>{3.5});
    EXPECT_EQ(one.n, 1u);
    EXPECT_DOUBLE_EQ(one.mean, 3.5);
    EXPECT_TRUE(std::isnan(one.sd));
    const SampleSummary none = summarise(std::vector<double>{kNaN});
    EXPECT_EQ(none.n, 0u);
    EXPECT_TRUE(std::isnan(none.mean));
}

TEST(StatisticsTest, SummaryKeepsDigitsFarFromZero) {
    // 1e9 + {1, 2, 3}: sd exactly 1; a one-pass sum of squares loses it entirely.
    const SampleSummary s = summarise(std::vector<double>{1e9 + 1, 1e9 + 2, 1e9 + 3});
    EXPECT_NEAR(s.sd, 1.0, 1e-9);
}

// A = {1, 2, 3, 4, 5}: mean 3, s² = 2.5. B = {2, 4, 6, 8, 10}: mean 6, s² = 10.
// t = (3 − 6) / √(2.5/5 + 10/5) = −3 / √2.5 = −1.8973665961
// df = 2.5² / (0.5²/4 + 2²/4) = 6.25 / 1.0625 = 100/17 = 5.8823529412
TEST(StatisticsTest, WelchTAndDfMatchTheHandWorkedUnequalVarianceExample) {
    const SampleSummary a = summarise(std::vector<double>{1, 2, 3, 4, 5});
    const SampleSummary b = summarise(std::vector<double>{2, 4, 6, 8, 10});
    const WelchTest w = welchTest(a, b);
    EXPECT_EQ(w.status, TestStatus::kOk);
    EXPECT_NEAR(w.t, -3.0 / std::sqrt(2.5), 1e-12);
    EXPECT_NEAR(w.df, 100.0 / 17.0, 1e-12);
}

TEST(StatisticsTest, WelchPAtAFractionalDfMatchesAnIndependentIntegrationOfTheDensity) {
    const SampleSummary a = summarise(std::vector<double>{1, 2, 3, 4, 5});
    const SampleSummary b = summarise(std::vector<double>{2, 4, 6, 8, 10});
    const WelchTest w = welchTest(a, b);
    EXPECT_NEAR(w.p, simpsonTwoSidedP(-3.0 / std::sqrt(2.5), 100.0 / 17.0), 1e-9);
}

// A = {0, 2}, B = {3, 5}: s² = 2 each, t = −3 / √(1 + 1) = −2.1213203, df = 2² / (1 + 1) = 2.
// For ν = 2, P(|T| < t) = t / √(t² + 2), so p = 1 − (3/√2) / √6.5 = 1 − 3/√13 = 0.1679497.
TEST(StatisticsTest, WelchPAtTwoDegreesOfFreedomMatchesTheClosedForm) {
    const WelchTest w =
        welchTest(summarise(std::vector<double>{0, 2}), summarise(std::vector<double>{3, 5}));
    EXPECT_NEAR(w.t, -3.0 / std::sqrt(2.0), 1e-12);
    EXPECT_NEAR(w.df, 2.0, 1e-12);
    EXPECT_NEAR(w.p, 1 - 3 / std::sqrt(13.0), 1e-10);
}

// A = {1, 2, 3}, B = {4, 5, 6}: s² = 1 each, t = −3 / √(2/3) = −3.6742346, df = 4.
// For ν = 4, P(|T| < t) = sin θ (1 + cos²θ / 2) with sin θ = t/√(t² + 4), cos²θ = 4/(t² + 4):
// t² = 13.5, so p = 1 − √(13.5/17.5) (1 + 2/17.5) = 0.0213 (to 4 places).
TEST(StatisticsTest, WelchPAtFourDegreesOfFreedomMatchesTheClosedForm) {
    const WelchTest w =
        welchTest(summarise(std::vector<double>{1, 2, 3}), summarise(std::vector<double>{4, 5, 6}));
    EXPECT_NEAR(w.t, -3.0 / std::sqrt(2.0 / 3.0), 1e-12);
    EXPECT_NEAR(w.df, 4.0, 1e-12);
    const double expected = 1 - std::sqrt(13.5 / 17.5) * (1 + 2 / 17.5);
    EXPECT_NEAR(w.p, expected, 1e-10);
    EXPECT_NEAR(w.p, 0.0213, 1e-4);
}

TEST(StatisticsTest, SwappingTheGroupsFlipsTheSignOfTAndD) {
    const SampleSummary a = summarise(std::vector<double>{1, 2, 3, 4, 5});
    const SampleSummary b = summarise(std::vector<double>{2, 4, 6, 8, 10});
    EXPECT_DOUBLE_EQ(welchTest(a, b).t, -welchTest(b, a).t);
    EXPECT_DOUBLE_EQ(welchTest(a, b).p, welchTest(b, a).p);
    EXPECT_DOUBLE_EQ(cohensD(a, b), -cohensD(b, a));
}

// Pooled sd = √((4 · 2.5 + 4 · 10) / 8) = √6.25 = 2.5, d = (3 − 6) / 2.5 = −1.2.
TEST(StatisticsTest, CohensDUsesThePooledSd) {
    const SampleSummary a = summarise(std::vector<double>{1, 2, 3, 4, 5});
    const SampleSummary b = summarise(std::vector<double>{2, 4, 6, 8, 10});
    EXPECT_NEAR(cohensD(a, b), -1.2, 1e-12);
}

// Unequal n: A = {1, 3} (s² = 2), B = {2, 4, 6, 8} (s² = 20/3): pooled s² = (2 + 20) / 4 = 5.5,
// d = (2 − 5) / √5.5 = −1.2792043.
TEST(StatisticsTest, CohensDWeightsTheVariancesByTheirDegreesOfFreedom) {
    EXPECT_NEAR(
        cohensD(summarise(std::vector<double>{1, 3}), summarise(std::vector<double>{2, 4, 6, 8})),
        -3.0 / std::sqrt(5.5), 1e-12);
}

TEST(StatisticsTest, TooFewSamplesGiveNaNNotACrash) {
    const WelchTest w =
        welchTest(summarise(std::vector<double>{1}), summarise(std::vector<double>{2, 3, 4}));
    EXPECT_EQ(w.status, TestStatus::kTooFewSamples);
    EXPECT_TRUE(std::isnan(w.t));
    EXPECT_TRUE(std::isnan(w.df));
    EXPECT_TRUE(std::isnan(w.p));
    EXPECT_TRUE(std::isnan(
        cohensD(summarise(std::vector<double>{}), summarise(std::vector<double>{2, 3}))));
}

TEST(StatisticsTest, IdenticalConstantGroupsShowNoDifference) {
    const SampleSummary a = summarise(std::vector<double>{4, 4, 4});
    const WelchTest w = welchTest(a, a);
    EXPECT_EQ(w.status, TestStatus::kZeroVariance);
    EXPECT_EQ(w.t, 0.0);
    EXPECT_EQ(w.p, 1.0);
    EXPECT_TRUE(std::isnan(w.df));
    EXPECT_EQ(cohensD(a, a), 0.0);
}

TEST(StatisticsTest, DifferentConstantGroupsGiveAnInfiniteTAndPZero) {
    const SampleSummary a = summarise(std::vector<double>{4, 4, 4}),
                        b = summarise(std::vector<double>{5, 5});
    const WelchTest w = welchTest(a, b);
    EXPECT_EQ(w.status, TestStatus::kZeroVariance);
    EXPECT_EQ(w.t, -std::numeric_limits<double>::infinity());
    EXPECT_EQ(w.p, 0.0);
    EXPECT_EQ(cohensD(a, b), -std::numeric_limits<double>::infinity());
}

TEST(StatisticsTest, PIsOneAtTZeroAndRejectsBadDf) {
    EXPECT_NEAR(twoSidedTP(0.0, 7.5), 1.0, 1e-15);
    EXPECT_TRUE(std::isnan(twoSidedTP(1.0, 0.0)));
    EXPECT_TRUE(std::isnan(twoSidedTP(kNaN, 3.0)));
    // ν = ∞ is the normal: P(|Z| > 1.959964) = 0.05.
    EXPECT_NEAR(twoSidedTP(1.959963984540054, std::numeric_limits<double>::infinity()), 0.05,
                1e-12);
}

TEST(StatisticsTest, TinyPValuesKeepTheirPrecision) {
    // ν = 2: p = 1 − t/√(t² + 2) = 2 / (√(t² + 2) (√(t² + 2) + t)); at t = 1e4 that
    // is 1.99999998e-8.
    const double t = 1e4;
    const double s = std::sqrt(t * t + 2);
    EXPECT_NEAR(twoSidedTP(t, 2.0) / (2 / (s * (s + t))), 1.0, 1e-9);
}

// With no effect (both groups from one normal distribution, unequal sizes), Welch's p is
// uniform on [0, 1]: over 4,000 seeded repetitions the Kolmogorov–Smirnov distance to the uniform
// stays below its 1 % critical value 1.63 / √4000 = 0.026, and 5 % ± 1 % of the p values fall below
// 0.05. A p computed from the wrong df or a one-sided tail would fail both.
TEST(StatisticsTest, WelchPValuesOfGroupsWithNoEffectAreUniform) {
    std::mt19937 random(20261212);
    std::normal_distribution<double> value(100.0, 15.0);
    std::vector<double> ps;
    for (int r = 0; r < 4000; ++r) {
        std::vector<double> a(12), b(30);
        for (double& v : a) v = value(random);
        for (double& v : b) v = value(random);
        ps.push_back(welchTest(summarise(a), summarise(b)).p);
    }
    std::sort(ps.begin(), ps.end());
    double ks = 0.0;
    for (std::size_t i = 0; i < ps.size(); ++i) {
        const double n = static_cast<double>(ps.size());
        ks = std::max({ks, std::fabs(ps[i] - static_cast<double>(i) / n),
                       std::fabs(ps[i] - static_cast<double>(i + 1) / n)});
    }
    EXPECT_LT(ks, 1.63 / std::sqrt(4000.0));
    const auto below = std::count_if(ps.begin(), ps.end(), [](double p) { return p < 0.05; });
    EXPECT_NEAR(static_cast<double>(below) / 4000.0, 0.05, 0.01);
}

}  // namespace
}  // namespace prosodb::fitting
