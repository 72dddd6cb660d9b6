// dsp/internal/real_fft.cpp: FFTW plans cached by size.
#include "dsp/internal/real_fft.h"

#include <cstdlib>
#include <cstring>
#include <map>
#include <memory>
#include <mutex>

#include <fftw3.h>
#include <fmt/format.h>
#include <sys/mman.h>

#include "dsp/internal/fft_buffer.h"
#include "schema/error.h"

namespace prosodb::dsp {

namespace {

struct Plans {
    fftw_plan forward = nullptr;
    fftw_plan backward = nullptr;
};

// Destroyed at exit, so that FFTW's memory is returned (and leak checkers stay quiet).
struct PlanCache {
    std::map<std::size_t, std::unique_ptr<Plans>> plans;
    ~PlanCache() {
        for (auto& [n, p] : plans) {
            fftw_destroy_plan(p->forward);
            fftw_destroy_plan(p->backward);
        }
        plans.clear();
        fftw_cleanup();
    }
};

std::mutex& plannerMutex() {
    static std::mutex mutex;
    return mutex;
}

// Plans are made on scratch arrays from fftw_malloc, so they apply to any array FFTW
// allocated (same alignment) through the new-array execute functions.
const Plans& plansFor(std::size_t n) {
    static PlanCache cache;
    std::lock_guard lock(plannerMutex());
    auto& slot = cache.plans[n];
    if (!slot) {
        auto plans = std::make_unique<Plans>();
        double* in = fftw_alloc_real(n);
        fftw_complex* out = fftw_alloc_complex(n / 2 + 1);
        const int size = static_cast<int>(n);
        // FFTW_MEASURE gave no faster transforms at the per-frame sizes (1024, 4096) on the
        // machine of docs/dsp.md but cost about 0.3 s of planning per process and size.
        const unsigned flags = FFTW_ESTIMATE;
        plans->forward = fftw_plan_dft_r2c_1d(size, in, out, flags);
        plans->backward = fftw_plan_dft_c2r_1d(size, out, in, flags);
        fftw_free(in);
        fftw_free(out);
        slot = std::move(plans);
    }
    return *slot;
}

}  // namespace

RealFft::RealFft(std::size_t n) : m_n(n) {
    if (n < 2 || n % 2 != 0 || n > (1u << 30))
        throw schema::Error(schema::ErrorKind::kInvalidArgument, "fft",
                            fmt::format("size {} is not even and at least 2", n));
    m_plans = &plansFor(n);
    m_real = static_cast<double*>(allocateFftBuffer(n * sizeof(double), 0));
    m_spectrum = static_cast<std::complex<double>*>(
        allocateFftBuffer((n / 2 + 1) * sizeof(std::complex<double>), 20544));
    for (std::size_t i = 0; i < n; ++i) m_real[i] = 0.0;
    for (std::size_t i = 0; i <= n / 2; ++i) m_spectrum[i] = 0.0;
}

RealFft::~RealFft() {
    freeFftBuffer(m_real, m_n * sizeof(double));
    freeFftBuffer(m_spectrum, (m_n / 2 + 1) * sizeof(std::complex<double>));
}

void RealFft::forward() {
    fftw_execute_dft_r2c(static_cast<const Plans*>(m_plans)->forward, m_real,
                         reinterpret_cast<fftw_complex*>(m_spectrum));
}

void RealFft::backward() {
    fftw_execute_dft_c2r(static_cast<const Plans*>(m_plans)->backward,
                         reinterpret_cast<fftw_complex*>(m_spectrum), m_real);
}

}  // namespace prosodb::dsp
