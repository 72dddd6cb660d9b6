// dsp/internal/long_real_fft.cpp: the even/odd split of a real FFT (e.g. Press et al.,
// "Numerical Recipes", §12.3) on FFTW's in-place complex transforms.
#include "dsp/internal/long_real_fft.h"

#include <cmath>
#include <map>
#include <memory>
#include <mutex>
#include <numbers>
#include <vector>

#include <fftw3.h>
#include <fmt/format.h>

#include "dsp/internal/fft_buffer.h"
#include "schema/error.h"

namespace prosodb::dsp {

namespace {

using Complex = std::complex<double>;

struct LongPlans {
    fftw_plan forward = nullptr;
    fftw_plan backward = nullptr;
    std::vector<Complex> twiddle;  // exp(-2 pi i k / n), k = 0 .. n / 4.
};

struct LongPlanCache {
    std::map<std::size_t, std::unique_ptr<LongPlans>> plans;
    ~LongPlanCache() {
        for (auto& [n, p] : plans) {
            fftw_destroy_plan(p->forward);
            fftw_destroy_plan(p->backward);
        }
    }
};

std::mutex& longPlannerMutex() {
    static std::mutex mutex;
    return mutex;
}

const LongPlans& longPlansFor(std::size_t n) {
    static LongPlanCache cache;
    std::lock_guard lock(longPlannerMutex());
    auto& slot = cache.plans[n];
    if (!slot) {
        auto plans = std::make_unique<LongPlans>();
        const std::size_t half = n / 2;
        // FFTW_ESTIMATE does not touch the array, so the scratch is never faulted in.
        auto* scratch = static_cast<fftw_complex*>(allocateFftBuffer(half * sizeof(fftw_complex)));
        plans->forward =
            fftw_plan_dft_1d(static_cast<int>(half), scratch, scratch, FFTW_FORWARD, FFTW_ESTIMATE);
        plans->backward = fftw_plan_dft_1d(static_cast<int>(half), scratch, scratch, FFTW_BACKWARD,
                                           FFTW_ESTIMATE);
        freeFftBuffer(scratch, half * sizeof(fftw_complex));
        // Coarse steps of 1024 times fine ones: two libm calls per 1024 factors, each product
        // within a few units in the last place.
        constexpr std::size_t kFine = 1024;
        const std::size_t count = n / 4 + 1;
        std::vector<Complex> fine(kFine);
        for (std::size_t b = 0; b < kFine; ++b)
            fine[b] = std::polar(
                1.0, -2.0 * std::numbers::pi * static_cast<double>(b) / static_cast<double>(n));
        plans->twiddle.resize(count);
        for (std::size_t a = 0; a * kFine < count; ++a) {
            const Complex coarse =
                std::polar(1.0, -2.0 * std::numbers::pi * static_cast<double>(a * kFine) /
                                    static_cast<double>(n));
            for (std::size_t b = 0; b < kFine && a * kFine + b < count; ++b)
                plans->twiddle[a * kFine + b] = coarse * fine[b];
        }
        slot = std::move(plans);
    }
    return *slot;
}

}  // namespace

LongRealFft::LongRealFft(std::size_t n) : m_n(n) {
    if (n < 8 || n % 4 != 0 || n > (std::size_t{1} << 31))
        throw schema::Error(schema::ErrorKind::kInvalidArgument, "fft",
                            fmt::format("size {} is not a multiple of 4 from 8 on", n));
    m_plans = &longPlansFor(n);
    m_data = static_cast<Complex*>(allocateFftBuffer((n / 2 + 1) * sizeof(Complex)));
}

LongRealFft::~LongRealFft() {
    freeFftBuffer(m_data, (m_n / 2 + 1) * sizeof(Complex));
}

void LongRealFft::forward() {
    const auto& p = *static_cast<const LongPlans*>(m_plans);
    auto* z = reinterpret_cast<fftw_complex*>(m_data);
    fftw_execute_dft(p.forward, z, z);
    const std::size_t half = m_n / 2;
    Complex* x = m_data;
    const Complex z0 = x[0];
    x[0] = {z0.real() + z0.imag(), 0.0};
    x[half] = {z0.real() - z0.imag(), 0.0};
    // Z = E + i O, E and O the FFTs of the even and odd samples; X[k] = E[k] + W^k O[k], and
    // X[N - k] = conj(E[k] - W^k O[k]) (N = n / 2), so bins k and N - k come out together.
    for (std::size_t k = 1; k <= half / 2; ++k) {
        const Complex a = x[k], b = std::conj(x[half - k]);
        const Complex e = 0.5 * (a + b);
        const Complex d = 0.5 * (a - b);
        const Complex o(d.imag(), -d.real());  // -i d
        const Complex wo = p.twiddle[k] * o;
        x[k] = e + wo;
        x[half - k] = std::conj(e - wo);
    }
}

void LongRealFft::backward() {
    const auto& p = *static_cast<const LongPlans*>(m_plans);
    const std::size_t half = m_n / 2;
    Complex* x = m_data;
    // The split undone, twice over (so that the inverse of N points gives n x, as c2r does):
    // E = X[k] + conj(X[N - k]), O = (X[k] - conj(X[N - k])) conj(W^k), Z = E + i O.
    const double x0 = x[0].real(), xn = x[half].real();
    x[0] = {x0 + xn, x0 - xn};
    for (std::size_t k = 1; k <= half / 2; ++k) {
        const Complex a = x[k], b = std::conj(x[half - k]);
        const Complex e = a + b;
        const Complex o = (a - b) * std::conj(p.twiddle[k]);
        const Complex io(-o.imag(), o.real());  // i o
        x[k] = e + io;
        // Bin N - k: E' = conj(E) and, as conj(W^(N-k)) = -W^k, O' = conj(O).
        const Complex ce = std::conj(e), co = std::conj(o);
        x[half - k] = ce + Complex(-co.imag(), co.real());
    }
    auto* z = reinterpret_cast<fftw_complex*>(m_data);
    fftw_execute_dft(p.backward, z, z);
}

}  // namespace prosodb::dsp
