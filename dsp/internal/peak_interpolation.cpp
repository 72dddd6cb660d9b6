// dsp/internal/peak_interpolation.cpp: windowed sinc, its analytic derivatives, Newton peak
// refinement, and Brent minimisation (golden section with parabolic steps, after Brent 1973 as in
// netlib's fminbr) as the fallback.
#include "dsp/internal/peak_interpolation.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <vector>

#include <immintrin.h>

namespace prosodb::dsp {

namespace {

constexpr double kPi = std::numbers::pi;

// Per depth, the parts of each term that do not depend on x: with u_k = u0 + k the distance of
// sample k from x, the term is y_k (-1)^k (1 + cos(pi u_k / D)) / u_k, and the window's cosine
// splits into cos(pi u0 / D) cos(pi k / D) - sin(pi u0 / D) sin(pi k / D). Padded to whole
// blocks of four.
struct SincTable {
    std::vector<double> sign, signCos, signSin, index;
    // The same reversed over the first `depth` entries, so that the left side, which runs
    // backwards from x, reads the samples forwards.
    std::vector<double> rsign, rsignCos, rsignSin, rindex;
};

const SincTable& tableFor(long depth) {
    thread_local std::vector<std::unique_ptr<SincTable>> tables;
    if (static_cast<std::size_t>(depth) >= tables.size())
        tables.resize(static_cast<std::size_t>(depth) + 1);
    auto& slot = tables[static_cast<std::size_t>(depth)];
    if (!slot) {
        slot = std::make_unique<SincTable>();
        const double windowDepth = static_cast<double>(depth) + 0.5;
        const std::size_t n = (static_cast<std::size_t>(depth) + 3) / 4 * 4 + 4;
        for (std::size_t k = 0; k < n; ++k) {
            const double sign = k % 2 == 0 ? 1.0 : -1.0;
            slot->sign.push_back(sign);
            slot->signCos.push_back(sign * std::cos(kPi * static_cast<double>(k) / windowDepth));
            slot->signSin.push_back(sign * std::sin(kPi * static_cast<double>(k) / windowDepth));
            slot->index.push_back(static_cast<double>(k));
        }
        const auto d = static_cast<std::size_t>(depth);
        auto reversed = [d, n](const std::vector<double>& v) {
            std::vector<double> r(n, 0.0);
            for (std::size_t j = 0; j < d; ++j) r[j] = v[d - 1 - j];
            return r;
        };
        slot->rsign = reversed(slot->sign);
        slot->rsignCos = reversed(slot->signCos);
        slot->rsignSin = reversed(slot->signSin);
        slot->rindex = reversed(slot->index);
    }
    return *slot;
}

using Vec4 = double __attribute__((vector_size(32)));

// The sum over k < count of ys[k] (sign + cw signCos - sw signSin) / (u0 + k). The terms are
// independent, so four-wide vectors (AVX2 where the CPU has it) carry them.
__attribute__((target_clones("avx2", "default"))) double kernelSum(const double* ys,
                                                                   const double* sign,
                                                                   const double* signCos,
                                                                   const double* signSin,
                                                                   const double* index,
                                                                   long count,
                                                                   double u0,
                                                                   double cw,
                                                                   double sw) {
    Vec4 acc = {0.0, 0.0, 0.0, 0.0};
    long k = 0;
    Vec4 s, c, n, y, i;
    for (; k + 4 <= count; k += 4) {
        __builtin_memcpy(&s, sign + k, sizeof s);
        __builtin_memcpy(&c, signCos + k, sizeof c);
        __builtin_memcpy(&n, signSin + k, sizeof n);
        __builtin_memcpy(&y, ys + k, sizeof y);
        __builtin_memcpy(&i, index + k, sizeof i);
        acc += y * (s + cw * c - sw * n) / (u0 + i);
    }
    double sum = (acc[0] + acc[1]) + (acc[2] + acc[3]);
    for (; k < count; ++k)
        sum += ys[k] * (sign[k] + cw * signCos[k] - sw * signSin[k]) / (u0 + index[k]);
    return sum;
}

// The same sum eight-wide with AVX-512, where the division (the slow part) becomes a 14-bit
// reciprocal estimate refined by two Newton steps, accurate to about one unit in the last place.
__attribute__((target("avx512f,fma"))) double kernelSumAvx512(const double* ys,
                                                              const double* sign,
                                                              const double* signCos,
                                                              const double* signSin,
                                                              const double* index,
                                                              long count,
                                                              double u0,
                                                              double cw,
                                                              double sw) {
    __m512d acc = _mm512_setzero_pd();
    const __m512d vcw = _mm512_set1_pd(cw), vsw = _mm512_set1_pd(sw), vu0 = _mm512_set1_pd(u0),
                  two = _mm512_set1_pd(2.0);
    long k = 0;
    for (; k + 8 <= count; k += 8) {
        const __m512d window = _mm512_fnmadd_pd(
            vsw, _mm512_loadu_pd(signSin + k),
            _mm512_fmadd_pd(vcw, _mm512_loadu_pd(signCos + k), _mm512_loadu_pd(sign + k)));
        const __m512d d = _mm512_add_pd(vu0, _mm512_loadu_pd(index + k));
        __m512d r = _mm512_maskz_rcp14_pd(0xFF, d);
        r = _mm512_mul_pd(r, _mm512_fnmadd_pd(d, r, two));
        r = _mm512_mul_pd(r, _mm512_fnmadd_pd(d, r, two));
        acc = _mm512_fmadd_pd(_mm512_mul_pd(_mm512_loadu_pd(ys + k), window), r, acc);
    }
    alignas(64) double lanes[8];
    _mm512_store_pd(lanes, acc);
    double sum = ((lanes[0] + lanes[1]) + (lanes[2] + lanes[3])) +
                 ((lanes[4] + lanes[5]) + (lanes[6] + lanes[7]));
    for (; k < count; ++k)
        sum += ys[k] * (sign[k] + cw * signCos[k] - sw * signSin[k]) / (u0 + index[k]);
    return sum;
}

using KernelSum = double (*)(const double*,
                             const double*,
                             const double*,
                             const double*,
                             const double*,
                             long,
                             double,
                             double,
                             double);

KernelSum bestKernelSum() {
    static const KernelSum best = __builtin_cpu_supports("avx512f") ? kernelSumAvx512 : kernelSum;
    return best;
}

// Sums over one side's samples from which the sinc interpolant's value, slope and curvature
// follow (see sincShape): with r = 1 / (u0 + k), P = sign + cw signCos - sw signSin (the
// window's 1 + cos, times the sign) and Q = sw signCos + cw signSin (its sine, times the sign):
// a = Σ y r P, b = Σ y r² P, e = Σ y r³ P, c = Σ y r Q, f = Σ y r² Q, h = Σ y r sign.
struct SideSums {
    double a = 0.0, b = 0.0, c = 0.0, e = 0.0, f = 0.0, h = 0.0;
};

void addTerm(SideSums& s,
             double y,
             double sign,
             double signCos,
             double signSin,
             double index,
             double u0,
             double cw,
             double sw) {
    const double r = 1.0 / (u0 + index);
    const double pw = sign + cw * signCos - sw * signSin, qw = sw * signCos + cw * signSin;
    const double t1 = y * r, t2 = t1 * r;
    s.a += t1 * pw;
    s.c += t1 * qw;
    s.h += t1 * sign;
    s.b += t2 * pw;
    s.f += t2 * qw;
    s.e += t2 * r * pw;
}

__attribute__((target_clones("avx2", "default"))) SideSums derivativeSums(const double* ys,
                                                                          const double* sign,
                                                                          const double* signCos,
                                                                          const double* signSin,
                                                                          const double* index,
                                                                          long count,
                                                                          double u0,
                                                                          double cw,
                                                                          double sw) {
    Vec4 a = {0, 0, 0, 0}, b = a, c = a, e = a, f = a, h = a;
    long k = 0;
    Vec4 s, co, si, y, i;
    for (; k + 4 <= count; k += 4) {
        __builtin_memcpy(&s, sign + k, sizeof s);
        __builtin_memcpy(&co, signCos + k, sizeof co);
        __builtin_memcpy(&si, signSin + k, sizeof si);
        __builtin_memcpy(&y, ys + k, sizeof y);
        __builtin_memcpy(&i, index + k, sizeof i);
        const Vec4 r = 1.0 / (u0 + i);
        const Vec4 pw = s + cw * co - sw * si, qw = sw * co + cw * si;
        const Vec4 t1 = y * r, t2 = t1 * r;
        a += t1 * pw;
        c += t1 * qw;
        h += t1 * s;
        b += t2 * pw;
        f += t2 * qw;
        e += t2 * r * pw;
    }
    auto total = [](const Vec4& v) { return (v[0] + v[1]) + (v[2] + v[3]); };
    SideSums out{total(a), total(b), total(c), total(e), total(f), total(h)};
    for (; k < count; ++k)
        addTerm(out, ys[k], sign[k], signCos[k], signSin[k], index[k], u0, cw, sw);
    return out;
}

// Stored and added by hand: GCC 12's _mm512_reduce_add_pd trips -Wuninitialized.
__attribute__((target("avx512f"))) double laneSum(__m512d v) {
    alignas(64) double lanes[8];
    _mm512_store_pd(lanes, v);
    return ((lanes[0] + lanes[1]) + (lanes[2] + lanes[3])) +
           ((lanes[4] + lanes[5]) + (lanes[6] + lanes[7]));
}

// The same eight-wide with AVX-512, the reciprocal as in kernelSumAvx512.
__attribute__((target("avx512f,fma"))) SideSums derivativeSumsAvx512(const double* ys,
                                                                     const double* sign,
                                                                     const double* signCos,
                                                                     const double* signSin,
                                                                     const double* index,
                                                                     long count,
                                                                     double u0,
                                                                     double cw,
                                                                     double sw) {
    __m512d a = _mm512_setzero_pd(), b = a, c = a, e = a, f = a, h = a;
    const __m512d vcw = _mm512_set1_pd(cw), vsw = _mm512_set1_pd(sw), vu0 = _mm512_set1_pd(u0),
                  two = _mm512_set1_pd(2.0);
    long k = 0;
    for (; k + 8 <= count; k += 8) {
        const __m512d s = _mm512_loadu_pd(sign + k), co = _mm512_loadu_pd(signCos + k),
                      si = _mm512_loadu_pd(signSin + k);
        const __m512d pw = _mm512_fnmadd_pd(vsw, si, _mm512_fmadd_pd(vcw, co, s));
        const __m512d qw = _mm512_fmadd_pd(vcw, si, _mm512_mul_pd(vsw, co));
        const __m512d d = _mm512_add_pd(vu0, _mm512_loadu_pd(index + k));
        __m512d r = _mm512_maskz_rcp14_pd(0xFF, d);
        r = _mm512_mul_pd(r, _mm512_fnmadd_pd(d, r, two));
        r = _mm512_mul_pd(r, _mm512_fnmadd_pd(d, r, two));
        const __m512d t1 = _mm512_mul_pd(_mm512_loadu_pd(ys + k), r), t2 = _mm512_mul_pd(t1, r);
        a = _mm512_fmadd_pd(t1, pw, a);
        c = _mm512_fmadd_pd(t1, qw, c);
        h = _mm512_fmadd_pd(t1, s, h);
        b = _mm512_fmadd_pd(t2, pw, b);
        f = _mm512_fmadd_pd(t2, qw, f);
        e = _mm512_fmadd_pd(_mm512_mul_pd(t2, r), pw, e);
    }
    SideSums out{laneSum(a), laneSum(b), laneSum(c), laneSum(e), laneSum(f), laneSum(h)};
    for (; k < count; ++k)
        addTerm(out, ys[k], sign[k], signCos[k], signSin[k], index[k], u0, cw, sw);
    return out;
}

using DerivativeSums = SideSums (*)(const double*,
                                    const double*,
                                    const double*,
                                    const double*,
                                    const double*,
                                    long,
                                    double,
                                    double,
                                    double);

DerivativeSums bestDerivativeSums() {
    static const DerivativeSums best =
        __builtin_cpu_supports("avx512f") ? derivativeSumsAvx512 : derivativeSums;
    return best;
}

// The window's cosine and sine at pi a / D (left side) and pi (1 - a) / D (right side).
struct WindowPhases {
    double cl, sl, cr, sr;
};

WindowPhases windowPhases(const SincTable& t, double a, long depth) {
    const double windowDepth = static_cast<double>(depth) + 0.5;
    const double leftPhase = kPi * a / windowDepth;
    double cl, sl;
    if (leftPhase < 0.12) {
        // Below 0.12 (depths of 26 and more: Praat's 30, 70 and 700) the Taylor series to the
        // eleventh power is exact to below half a unit in the last place, and needs no libm call.
        const double p2 = leftPhase * leftPhase;
        sl = leftPhase *
             (1.0 + p2 * (-1.0 / 6 +
                          p2 * (1.0 / 120 + p2 * (-1.0 / 5040 +
                                                  p2 * (1.0 / 362880 + p2 * (-1.0 / 39916800))))));
        cl = 1.0 + p2 * (-0.5 + p2 * (1.0 / 24 + p2 * (-1.0 / 720 + p2 * (1.0 / 40320 +
                                                                          p2 * (-1.0 / 3628800)))));
    } else {
        cl = std::cos(leftPhase);
        sl = std::sin(leftPhase);
    }
    // t.signCos[1] and t.signSin[1] are -cos(pi / D) and -sin(pi / D).
    const double cosStep = -t.signCos[1], sinStep = -t.signSin[1];
    return {cl, sl, cosStep * cl + sinStep * sl, sinStep * cl - cosStep * sl};
}

// Both sides of Praat's windowed sinc around x = midleft + a (0 < a < 1): `count` samples on
// each side, `left` ending at midleft and `right` starting at midleft + 1. sin(pi (1 - a))
// equals sin(pi a), and the right side's window phase is pi / D minus the left one's, so two
// trigonometric calls serve both sides.
double sincSides(const double* left, const double* right, long count, double a, long depth) {
    const SincTable& t = tableFor(depth);
    const WindowPhases w = windowPhases(t, a, depth);
    const KernelSum sum = bestKernelSum();
    const double leftSum = sum(left, t.rsign.data(), t.rsignCos.data(), t.rsignSin.data(),
                               t.rindex.data(), count, a, w.cl, w.sl);
    const double rightSum = sum(right, t.sign.data(), t.signCos.data(), t.signSin.data(),
                                t.index.data(), count, 1.0 - a, w.cr, w.sr);
    return 0.5 * std::sin(kPi * a) / kPi * (leftSum + rightSum);
}

}  // namespace

double interpolateSinc(std::span<const double> y, double x, int depth) {
    const long size = static_cast<long>(y.size());
    if (size < 1) return std::numeric_limits<double>::quiet_NaN();
    if (x < 1.0) return y[0];
    if (x > static_cast<double>(size)) return y[static_cast<std::size_t>(size - 1)];
    const long midleft = static_cast<long>(std::floor(x)), midright = midleft + 1;
    if (x == static_cast<double>(midleft)) return y[static_cast<std::size_t>(midleft - 1)];
    long maxDepth = depth;
    maxDepth = std::min(maxDepth, midright - 1);
    maxDepth = std::min(maxDepth, size - midleft);
    const double* p = y.data() - 1;  // 1-based view
    if (maxDepth <= 0) return p[std::lround(std::floor(x + 0.5))];
    if (maxDepth == 1)
        return p[midleft] + (x - static_cast<double>(midleft)) * (p[midright] - p[midleft]);
    if (maxDepth == 2) {
        const double yl = p[midleft], yr = p[midright];
        const double dyl = 0.5 * (yr - p[midleft - 1]), dyr = 0.5 * (p[midright + 1] - yl);
        const double fil = x - static_cast<double>(midleft),
                     fir = static_cast<double>(midright) - x;
        return yl * fir + yr * fil -
               fil * fir * (0.5 * (dyr - dyl) + (fil - 0.5) * (dyl + dyr - 2 * (yr - yl)));
    }
    return sincSides(p + (midleft - maxDepth + 1), p + midright, maxDepth,
                     x - static_cast<double>(midleft), maxDepth);
}

namespace {

// Minimises f over [a, b]; returns the abscissa and writes the minimum to *fx.
template <class F>
double minimiseBrent(const F& f, double a, double b, double tol, double* fx) {
    const double golden = 1.0 - (std::sqrt(5.0) - 1.0) / 2.0;
    const double sqrtEpsilon = std::sqrt(DBL_EPSILON);
    double v = a + golden * (b - a);
    double fv = f(v);
    double x = v, w = v;
    *fx = fv;
    double fw = fv;
    for (int iter = 1; iter <= 60; ++iter) {
        const double middle = (a + b) / 2.0;
        const double tolAct = sqrtEpsilon * std::fabs(x) + tol / 3.0;
        const double range = b - a;
        if (std::fabs(x - middle) + range / 2.0 <= 2.0 * tolAct) return x;
        double newStep = golden * (x < middle ? b - x : a - x);
        if (std::fabs(x - w) >= tolAct) {
            const double t = (x - w) * (*fx - fv);
            double q = (x - v) * (*fx - fw);
            double p = (x - v) * q - (x - w) * t;
            q = 2.0 * (q - t);
            if (q > 0.0)
                p = -p;
            else
                q = -q;
            if (std::fabs(p) < std::fabs(newStep * q) && p > q * (a - x + 2.0 * tolAct) &&
                p < q * (b - x - 2.0 * tolAct))
                newStep = p / q;
        }
        if (std::fabs(newStep) < tolAct) newStep = newStep > 0.0 ? tolAct : -tolAct;
        const double t = x + newStep;
        const double ft = f(t);
        if (ft <= *fx) {
            if (t < x)
                b = x;
            else
                a = x;
            v = w;
            w = x;
            x = t;
            fv = fw;
            fw = *fx;
            *fx = ft;
        } else {
            if (t < x)
                a = t;
            else
                b = t;
            if (ft <= fw || w == x) {
                v = w;
                w = t;
                fv = fw;
                fw = ft;
            } else if (ft <= fv || v == x || v == w) {
                v = t;
                fv = ft;
            }
        }
    }
    return x;
}

// Newton steps stop once a step is below this many samples: the error left after a step d is
// about |f3 / 2 f2| d^2 (f2, f3 the second and third derivatives), and for a band-limited
// curve |f3 / f2| <= pi, so under 2e-10 samples, well inside the 1.5e-8 |x| + 3e-11 that
// Brent's search guarantees.
constexpr double kNewtonTolerance = 1e-5;
constexpr int kNewtonIterations = 8;

}  // namespace

SincShape sincShape(std::span<const double> y, double x, int depth) {
    SincShape shape;
    const long size = static_cast<long>(y.size());
    if (!(x > 1.0 && x < static_cast<double>(size))) return shape;
    const long midleft = static_cast<long>(std::floor(x)), midright = midleft + 1;
    if (x == static_cast<double>(midleft)) return shape;
    long maxDepth = depth;
    maxDepth = std::min(maxDepth, midright - 1);
    maxDepth = std::min(maxDepth, size - midleft);
    // Depths up to 2 are linear or cubic pieces, not the sinc; refineMaximum leaves them to Brent.
    if (maxDepth <= 2) return shape;
    const double* p = y.data() - 1;  // 1-based view
    const double a = x - static_cast<double>(midleft);
    const SincTable& t = tableFor(maxDepth);
    const WindowPhases w = windowPhases(t, a, maxDepth);
    const DerivativeSums sums = bestDerivativeSums();
    const SideSums left = sums(p + (midleft - maxDepth + 1), t.rsign.data(), t.rsignCos.data(),
                               t.rsignSin.data(), t.rindex.data(), maxDepth, a, w.cl, w.sl);
    const SideSums right = sums(p + midright, t.sign.data(), t.signCos.data(), t.signSin.data(),
                                t.index.data(), maxDepth, 1.0 - a, w.cr, w.sr);
    const double windowDepth = static_cast<double>(maxDepth) + 0.5;
    const double s = std::sin(kPi * a), c = std::cos(kPi * a);
    // Per side, with u the distance from x, S = sin(pi u) / (pi u) and the window
    // w = (1 + cos(pi u / D)) / 2: the sums of y (S w), (S w)' and (S w)'' over the side's
    // samples. On the left sin(pi u) = +-s and cos(pi u) = +-c; on the right cos(pi u) = -+c.
    struct Derivatives {
        double g0, g1, g2;
    };
    auto derivatives = [&](const SideSums& d, double cs) {
        return Derivatives{0.5 * s / kPi * d.a,
                           0.5 * (cs * d.a - s / kPi * d.b - s / windowDepth * d.c),
                           0.5 * (-kPi * s * d.a - 2.0 * cs * d.b + 2.0 * s / kPi * d.e -
                                  2.0 * kPi * cs / windowDepth * d.c + 2.0 * s / windowDepth * d.f -
                                  s * kPi / (windowDepth * windowDepth) * (d.a - d.h))};
    };
    const Derivatives l = derivatives(left, c), r = derivatives(right, -c);
    // Moving x right lengthens the left distances and shortens the right ones.
    shape.value = l.g0 + r.g0;
    shape.slope = l.g1 - r.g1;
    shape.curvature = l.g2 + r.g2;
    shape.valid = true;
    return shape;
}

Peak refineMaximumByBrent(std::span<const double> y, long index, int depth) {
    const long size = static_cast<long>(y.size());
    if (index <= 1) return {1.0, y[0]};
    if (index >= size) return {static_cast<double>(size), y[static_cast<std::size_t>(size - 1)]};
    double fx = 0.0;
    const double x =
        minimiseBrent([&](double at) { return -interpolateSinc(y, at, depth); },
                      static_cast<double>(index - 1), static_cast<double>(index + 1), 1e-10, &fx);
    return {x, -fx};
}

Peak refineMaximum(std::span<const double> y, long index, int depth) {
    const long size = static_cast<long>(y.size());
    if (index <= 1) return {1.0, y[0]};
    if (index >= size) return {static_cast<double>(size), y[static_cast<std::size_t>(size - 1)]};
    const double lo = static_cast<double>(index - 1), hi = static_cast<double>(index + 1);
    const double* p = y.data() - 1;  // 1-based view
    const double sample = p[index];
    // Seeded at the vertex of the parabola through the three samples, which is within a few
    // hundredths of a sample of the peak of a smooth autocorrelation.
    const double d2 = 2.0 * sample - p[index - 1] - p[index + 1];
    double x = static_cast<double>(index);
    if (d2 > 0.0) x += std::clamp(0.5 * (p[index + 1] - p[index - 1]) / d2, -0.5, 0.5);
    if (x == std::floor(x)) x += 1e-9;  // The kernel's formula needs x strictly between samples.
    for (int iter = 0; iter < kNewtonIterations; ++iter) {
        const SincShape shape = sincShape(y, x, depth);
        if (!shape.valid || !(shape.curvature < 0.0)) break;
        const double step = -shape.slope / shape.curvature;
        const double next = x + step;
        if (!(next > lo && next < hi)) break;
        if (std::fabs(step) < kNewtonTolerance) {
            // The value at `next` from the local quadratic; the cubic term is below 1e-15.
            const double value = shape.value + 0.5 * shape.slope * step;
            // A maximum below the sample itself is a lesser peak; Brent searches the interval.
            if (!(value >= sample)) break;
            return {next, value};
        }
        x = next;
    }
    return refineMaximumByBrent(y, index, depth);
}

}  // namespace prosodb::dsp
