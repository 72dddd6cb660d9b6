// dsp/internal/burg.cpp: Burg's recursion (after Childers, "Modern spectrum analysis", as
// Praat's NUM2.cpp follows it), with each order's sums taken in the loop that updates the
// prediction errors for it, so each order reads the buffers once.
#include "dsp/internal/burg.h"

#include <algorithm>

namespace prosodb::dsp {

namespace {

using BurgVec = double __attribute__((vector_size(32)));

// Unaligned loads and stores as macros: functions passing 32-byte vectors by value would
// change the ABI between the clones.
#define PROSODB_BURG_LOAD(v, p) __builtin_memcpy(&(v), (p), sizeof(v))
#define PROSODB_BURG_STORE(p, v) __builtin_memcpy((p), &(v), sizeof(v))

// Sums of b1·b2 and b1² + b2² over [0, n), four lanes wide (AVX2 where the CPU has it; the
// clones enable no FMA, so the result does not depend on the CPU).
__attribute__((target_clones("avx2", "default"))) void burgSums(
    const double* b1, const double* b2, long n, double& num, double& den) {
    BurgVec vn = {0, 0, 0, 0}, vd = {0, 0, 0, 0};
    long j = 0;
    for (; j + 4 <= n; j += 4) {
        BurgVec f, g;
        PROSODB_BURG_LOAD(f, b1 + j);
        PROSODB_BURG_LOAD(g, b2 + j);
        vn += f * g;
        vd += f * f + g * g;
    }
    double sn = (vn[0] + vn[1]) + (vn[2] + vn[3]), sd = (vd[0] + vd[1]) + (vd[2] + vd[3]);
    for (; j < n; ++j) {
        sn += b1[j] * b2[j];
        sd += b1[j] * b1[j] + b2[j] * b2[j];
    }
    num = sn;
    den = sd;
}

// One order's update of the errors over [0, len) (b1[j] -= k b2[j]; b2[j] = b2[j+1] - k
// b1[j+1], each from the values before the update) and the next order's sums over them. Each
// block of four reads b1 and b2 up to j + 4 before it stores up to j + 3, so the old values
// it needs are still there.
__attribute__((target_clones("avx2", "default"))) void burgUpdate(
    double* b1, double* b2, long len, double k, double& num, double& den) {
    const BurgVec vk = {k, k, k, k};
    BurgVec vn = {0, 0, 0, 0}, vd = {0, 0, 0, 0};
    long j = 0;
    for (; j + 4 <= len; j += 4) {
        BurgVec x1, x2, y1, y2;
        PROSODB_BURG_LOAD(x1, b1 + j);
        PROSODB_BURG_LOAD(x2, b2 + j);
        PROSODB_BURG_LOAD(y1, b1 + j + 1);
        PROSODB_BURG_LOAD(y2, b2 + j + 1);
        const BurgVec f = x1 - vk * x2;
        const BurgVec g = y2 - vk * y1;
        PROSODB_BURG_STORE(b1 + j, f);
        PROSODB_BURG_STORE(b2 + j, g);
        vn += f * g;
        vd += f * f + g * g;
    }
    double sn = (vn[0] + vn[1]) + (vn[2] + vn[3]), sd = (vd[0] + vd[1]) + (vd[2] + vd[3]);
    for (; j < len; ++j) {
        const double f = b1[j] - k * b2[j];
        const double g = b2[j + 1] - k * b1[j + 1];
        b1[j] = f;
        b2[j] = g;
        sn += f * g;
        sd += f * f + g * g;
    }
    num = sn;
    den = sd;
}

#undef PROSODB_BURG_LOAD
#undef PROSODB_BURG_STORE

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
        burgUpdate(b1, b2, n - i - 2, k, num, den);
    }
    return xms;
}

}  // namespace prosodb::dsp
