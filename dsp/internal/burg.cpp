// dsp/internal/burg.cpp: Burg's recursion (after Childers, "Modern spectrum analysis", as
// Praat's NUM2.cpp follows it), with each order's sums taken in the loop that updates the
// prediction errors for it, so each order reads the buffers once.
#include "dsp/internal/burg.h"

#include <algorithm>

namespace prosodb::dsp {

namespace {

// Four partial sums of b1·b2 and b1² + b2² over [0, n).
void burgSums(const double* b1, const double* b2, long n, double& num, double& den) {
    double n0 = 0, n1 = 0, n2 = 0, n3 = 0, d0 = 0, d1 = 0, d2 = 0, d3 = 0;
    long j = 0;
    for (; j + 4 <= n; j += 4) {
        n0 += b1[j] * b2[j];
        n1 += b1[j + 1] * b2[j + 1];
        n2 += b1[j + 2] * b2[j + 2];
        n3 += b1[j + 3] * b2[j + 3];
        d0 += b1[j] * b1[j] + b2[j] * b2[j];
        d1 += b1[j + 1] * b1[j + 1] + b2[j + 1] * b2[j + 1];
        d2 += b1[j + 2] * b1[j + 2] + b2[j + 2] * b2[j + 2];
        d3 += b1[j + 3] * b1[j + 3] + b2[j + 3] * b2[j + 3];
    }
    for (; j < n; ++j) {
        n0 += b1[j] * b2[j];
        d0 += b1[j] * b1[j] + b2[j] * b2[j];
    }
    num = (n0 + n1) + (n2 + n3);
    den = (d0 + d1) + (d2 + d3);
}

}  // namespace

double burgLpc(std::span<const double> x, std::span<double> a, BurgWorkspace& work) {
    const long n = static_cast<long>(x.size()), m = static_cast<long>(a.size());
    std::fill(a.begin(), a.end(), 0.0);
    if (m == 0) return 0.0;
    if (n <= 2) {
        a[0] = -1.0;
        return n == 2 ? 0.5 * (x[0] * x[0] + x[1] * x[1]) : n == 1 ? x[0] * x[0] : 0.0;
    }
    double energy = 0.0;
    for (long j = 0; j < n; ++j)
        energy += x[static_cast<std::size_t>(j)] * x[static_cast<std::size_t>(j)];
    double xms = energy / static_cast<double>(n);
    if (xms <= 0.0) return xms;
    // b1: forward errors x[0..n-2]; b2: backward errors x[1..n-1] (Praat's b1, b2 from 1).
    work.forward.assign(x.begin(), x.end() - 1);
    work.backward.assign(x.begin() + 1, x.end());
    work.previous.assign(static_cast<std::size_t>(m), 0.0);
    double* b1 = work.forward.data();
    double* b2 = work.backward.data();
    double* aa = work.previous.data();
    double num = 0.0, den = 0.0;
    burgSums(b1, b2, n - 1, num, den);
    for (long i = 0; i < m; ++i) {
        if (den <= 0.0) return 0.0;
        const double k = 2.0 * num / den;
        a[static_cast<std::size_t>(i)] = k;
        xms *= 1.0 - k * k;
        for (long j = 0; j < i; ++j) a[static_cast<std::size_t>(j)] = aa[j] - k * aa[i - 1 - j];
        if (i + 1 == m) break;
        for (long j = 0; j <= i; ++j) aa[j] = a[static_cast<std::size_t>(j)];
        // Order i + 2 sums over the n - i - 2 errors this update leaves.
        const long len = n - i - 2;
        double n0 = 0, n1 = 0, d0 = 0, d1 = 0;
        long j = 0;
        for (; j + 2 <= len; j += 2) {
            const double f0 = b1[j] - k * b2[j];
            const double g0 = b2[j + 1] - k * b1[j + 1];
            const double f1 = b1[j + 1] - k * b2[j + 1];
            const double g1 = b2[j + 2] - k * b1[j + 2];
            b1[j] = f0;
            b2[j] = g0;
            b1[j + 1] = f1;
            b2[j + 1] = g1;
            n0 += f0 * g0;
            n1 += f1 * g1;
            d0 += f0 * f0 + g0 * g0;
            d1 += f1 * f1 + g1 * g1;
        }
        for (; j < len; ++j) {
            const double f0 = b1[j] - k * b2[j];
            const double g0 = b2[j + 1] - k * b1[j + 1];
            b1[j] = f0;
            b2[j] = g0;
            n0 += f0 * g0;
            d0 += f0 * f0 + g0 * g0;
        }
        num = n0 + n1;
        den = d0 + d1;
    }
    return xms;
}

}  // namespace prosodb::dsp
