// dsp/peak_interpolation.cpp: windowed sinc and Brent minimisation (golden section with
// parabolic steps, after Brent 1973 as in netlib's fminbr).
#include "dsp/peak_interpolation.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <limits>
#include <numbers>

namespace prosodb::dsp {

namespace {

constexpr double kPi = std::numbers::pi;

// One side of the sum: samples from `start` stepping by `direction`, `count` of them, whose
// sinc phase starts at `phase` (> 0) and grows by pi per sample. The window's cosine is
// advanced by rotation, which costs no trigonometric call per sample.
double sincSide(const double* y, long start, long direction, long count, double phase, double depth) {
    const double step = kPi / depth;
    const double sinStep = std::sin(step), cosStep = std::cos(step);
    double halfSin = 0.5 * std::sin(phase);
    const double windowPhase = phase / depth;
    double sinWindow = std::sin(windowPhase), cosWindow = std::cos(windowPhase);
    double sum = 0.0;
    long index = start;
    for (long k = 0; k < count; ++k, index += direction) {
        sum += y[index] * (halfSin / phase * (1.0 + cosWindow));
        phase += kPi;
        halfSin = -halfSin;
        const double nextSin = cosWindow * sinStep + sinWindow * cosStep;
        cosWindow = cosWindow * cosStep - sinWindow * sinStep;
        sinWindow = nextSin;
    }
    return sum;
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
    if (maxDepth == 1) return p[midleft] + (x - static_cast<double>(midleft)) * (p[midright] - p[midleft]);
    if (maxDepth == 2) {
        const double yl = p[midleft], yr = p[midright];
        const double dyl = 0.5 * (yr - p[midleft - 1]), dyr = 0.5 * (p[midright + 1] - yl);
        const double fil = x - static_cast<double>(midleft), fir = static_cast<double>(midright) - x;
        return yl * fir + yr * fil - fil * fir * (0.5 * (dyr - dyl) + (fil - 0.5) * (dyl + dyr - 2 * (yr - yl)));
    }
    const long left = midright - maxDepth, right = midleft + maxDepth;
    const double windowDepth = static_cast<double>(maxDepth) + 0.5;
    const double leftSum = sincSide(p, midleft, -1, midleft - left + 1, kPi * (x - static_cast<double>(midleft)), windowDepth);
    const double rightSum = sincSide(p, midright, +1, right - midright + 1, kPi * (static_cast<double>(midright) - x), windowDepth);
    return leftSum + rightSum;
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
            if (std::fabs(p) < std::fabs(newStep * q) && p > q * (a - x + 2.0 * tolAct) && p < q * (b - x - 2.0 * tolAct))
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
            v = w; w = x; x = t;
            fv = fw; fw = *fx; *fx = ft;
        } else {
            if (t < x)
                a = t;
            else
                b = t;
            if (ft <= fw || w == x) {
                v = w; w = t;
                fv = fw; fw = ft;
            } else if (ft <= fv || v == x || v == w) {
                v = t;
                fv = ft;
            }
        }
    }
    return x;
}

}  // namespace

Peak refineMaximum(std::span<const double> y, long index, int depth) {
    const long size = static_cast<long>(y.size());
    if (index <= 1) return {1.0, y[0]};
    if (index >= size) return {static_cast<double>(size), y[static_cast<std::size_t>(size - 1)]};
    double fx = 0.0;
    const double x = minimiseBrent([&](double at) { return -interpolateSinc(y, at, depth); },
                                   static_cast<double>(index - 1), static_cast<double>(index + 1), 1e-10, &fx);
    return {x, -fx};
}

}  // namespace prosodb::dsp
