// dsp/internal/polynomial_roots.cpp: Aberth–Ehrlich simultaneous iteration (Aberth 1973,
// Bini 1996 for the starting circle and the stopping rule).
#include "dsp/internal/polynomial_roots.h"

#include <cfloat>
#include <cmath>
#include <numbers>
#include <vector>

namespace prosodb::dsp {

namespace {

using Complex = std::complex<double>;

// p(z) and p'(z) by Horner's rule, and the rounding bound of p(z): eps × sum |c_k| |z|^k.
struct HornerResult {
    Complex p, dp;
    double bound;
};

HornerResult rootsHorner(std::span<const double> c, Complex z) {
    const long m = static_cast<long>(c.size()) - 1;
    const double r = std::sqrt(std::norm(z));
    double pr = c[static_cast<std::size_t>(m)], pi = 0.0, dpr = 0.0, dpi = 0.0;
    double bound = std::fabs(c[static_cast<std::size_t>(m)]);
    const double x = z.real(), y = z.imag();
    for (long k = m - 1; k >= 0; --k) {
        const double tr = dpr;
        dpr = dpr * x - dpi * y + pr;
        dpi = tr * y + dpi * x + pi;
        const double qr = pr;
        pr = pr * x - pi * y + c[static_cast<std::size_t>(k)];
        pi = qr * y + pi * x;
        bound = bound * r + std::fabs(c[static_cast<std::size_t>(k)]);
    }
    return {{pr, pi}, {dpr, dpi}, 4.0 * DBL_EPSILON * bound};
}

// Plain complex quotients: std::complex's division guards against overflow through a libgcc
// call (C99 Annex G) that cost a fifth of the root finding; these operands are moduli near 1.
inline Complex rootsReciprocal(Complex z) {
    const double d = 1.0 / (z.real() * z.real() + z.imag() * z.imag());
    return {z.real() * d, -z.imag() * d};
}

inline Complex rootsTimes(Complex a, Complex b) {
    return {a.real() * b.real() - a.imag() * b.imag(), a.real() * b.imag() + a.imag() * b.real()};
}

}  // namespace

bool aberthRoots(std::span<const double> c, std::span<Complex> roots, bool seeded) {
    const long m = static_cast<long>(c.size()) - 1;
    if (m <= 0) return true;
    if (!seeded) {
        // The geometric mean of the roots' moduli, |c0 / cm|^(1/m), sets the circle (zero
        // when c0 is, where any small radius does); the angle offset keeps the points off
        // the real axis, so that real coefficients do not trap them there.
        const double c0 = std::fabs(c[0]), cm = std::fabs(c[static_cast<std::size_t>(m)]);
        double radius = c0 > 0.0 ? std::pow(c0 / cm, 1.0 / static_cast<double>(m)) : 0.5;
        if (!(radius > 1e-3)) radius = 0.5;
        for (long i = 0; i < m; ++i) {
            const double angle =
                2.0 * std::numbers::pi * static_cast<double>(i) / static_cast<double>(m) + 0.4;
            roots[static_cast<std::size_t>(i)] = std::polar(radius, angle);
        }
    }
    std::vector<char> done(static_cast<std::size_t>(m), 0);
    long remaining = m;
    for (int iteration = 0; iteration < 200 && remaining > 0; ++iteration) {
        for (long i = 0; i < m; ++i) {
            if (done[static_cast<std::size_t>(i)]) continue;
            Complex& z = roots[static_cast<std::size_t>(i)];
            const HornerResult h = rootsHorner(c, z);
            if (std::norm(h.p) <= h.bound * h.bound) {
                done[static_cast<std::size_t>(i)] = 1;
                --remaining;
                continue;
            }
            const Complex ratio = rootsTimes(h.p, rootsReciprocal(h.dp));
            Complex sum = 0.0;
            for (long j = 0; j < m; ++j)
                if (j != i) sum += rootsReciprocal(z - roots[static_cast<std::size_t>(j)]);
            const Complex step = rootsTimes(ratio, rootsReciprocal(1.0 - rootsTimes(ratio, sum)));
            if (!std::isfinite(step.real()) || !std::isfinite(step.imag())) {
                // p'(z) = 0 or two iterates met: nudge instead of dividing by zero.
                z += Complex(1e-8 * (1.0 + std::abs(z)), 1e-8);
                continue;
            }
            z -= step;
        }
    }
    return remaining == 0;
}

Complex polishComplexRoot(std::span<const double> c, Complex z, int maxIterations) {
    // dlamch("Epsilon"), half DBL_EPSILON, as Praat's NUMfpp->eps.
    constexpr double kEps = DBL_EPSILON / 2.0;
    const long n = static_cast<long>(c.size());
    Complex best = z;
    double ymin = 1e308;
    for (int iteration = 1; iteration <= maxIterations; ++iteration) {
        long double pr = c[static_cast<std::size_t>(n - 1)], pi = 0.0L, dpr = 0.0L, dpi = 0.0L;
        const long double x = z.real(), y = z.imag();
        for (long i = n - 2; i >= 0; --i) {
            long double t = dpr;
            dpr = dpr * x - dpi * y + pr;
            dpi = t * y + dpi * x + pi;
            t = pr;
            pr = pr * x - pi * y + c[static_cast<std::size_t>(i)];
            pi = t * y + pi * x;
        }
        const Complex p(static_cast<double>(pr), static_cast<double>(pi));
        const Complex dp(static_cast<double>(dpr), static_cast<double>(dpi));
        const double fabsy = std::abs(p);
        if (fabsy > ymin || std::fabs(fabsy - ymin) < kEps) return best;
        ymin = fabsy;
        best = z;
        if (std::abs(dp) == 0.0) return z;
        z -= p / dp;
    }
    return z;
}

}  // namespace prosodb::dsp
