// fitting/statistics.cpp: summaries, Welch's t (Boost.Math's Student's t for p), Cohen's d.
#include "fitting/statistics.h"

#include <cmath>
#include <limits>

#include <boost/math/distributions/normal.hpp>
#include <boost/math/distributions/students_t.hpp>

namespace prosodb::fitting {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

double variance(const SampleSummary& s) {
    return s.sd * s.sd;
}

}  // namespace

SampleSummary summarise(std::span<const double> values) {
    // Two passes (mean, then squared deviations) rather than a running sum of squares, which
    // loses every digit when the values sit far from zero (F0 around 200 Hz with 0.1 Hz spread).
    SampleSummary s;
    double sum = 0.0;
    for (double v : values) {
        if (std::isnan(v)) continue;
        sum += v;
        ++s.n;
    }
    if (s.n == 0) return {0, kNaN, kNaN};
    s.mean = sum / static_cast<double>(s.n);
    if (s.n == 1) {
        s.sd = kNaN;
        return s;
    }
    double squares = 0.0;
    for (double v : values) {
        if (std::isnan(v)) continue;
        squares += (v - s.mean) * (v - s.mean);
    }
    s.sd = std::sqrt(squares / static_cast<double>(s.n - 1));
    return s;
}

double twoSidedTP(double t, double df) {
    if (std::isnan(t) || std::isnan(df) || df <= 0) return kNaN;
    const double x = std::fabs(t);
    if (std::isinf(x)) return 0.0;
    // Boost's complement keeps the precision of tiny tail areas (1 − cdf would round to 0).
    if (std::isinf(df))
        return 2.0 * boost::math::cdf(
                         boost::math::complement(boost::math::normal_distribution<double>(), x));
    return 2.0 * boost::math::cdf(
                     boost::math::complement(boost::math::students_t_distribution<double>(df), x));
}

WelchTest welchTest(const SampleSummary& a, const SampleSummary& b) {
    WelchTest r;
    if (a.n < 2 || b.n < 2) return {kNaN, kNaN, kNaN, TestStatus::kTooFewSamples};
    const double diff = a.mean - b.mean;
    const double va = variance(a) / static_cast<double>(a.n),
                 vb = variance(b) / static_cast<double>(b.n);
    if (va + vb == 0.0) {
        r.status = TestStatus::kZeroVariance;
        r.df = kNaN;
        if (diff == 0.0) {
            r.t = 0.0;
            r.p = 1.0;
        } else {
            r.t = diff > 0 ? kInf : -kInf;
            r.p = 0.0;
        }
        return r;
    }
    r.t = diff / std::sqrt(va + vb);
    r.df = (va + vb) * (va + vb) /
           (va * va / static_cast<double>(a.n - 1) + vb * vb / static_cast<double>(b.n - 1));
    r.p = twoSidedTP(r.t, r.df);
    return r;
}

double cohensD(const SampleSummary& a, const SampleSummary& b) {
    if (a.n < 2 || b.n < 2) return kNaN;
    const double pooled = std::sqrt(
        (static_cast<double>(a.n - 1) * variance(a) + static_cast<double>(b.n - 1) * variance(b)) /
        static_cast<double>(a.n + b.n - 2));
    const double diff = a.mean - b.mean;
    if (pooled == 0.0) return diff == 0.0 ? 0.0 : (diff > 0 ? kInf : -kInf);
    return diff / pooled;
}

}  // namespace prosodb::fitting
