// dsp/internal/real_fft.h: real FFTs of one size through FFTW, planned once per size per process.
#pragma once

#include <complex>
#include <cstddef>
#include <span>

namespace prosodb::dsp {

// Aligned buffers for one worker plus the shared plans of size n. Plans are made the first
// time a size is asked for (under a lock, as FFTW's planner is not thread-safe) and kept for
// the life of the process; executing them from several threads at once is safe because each
// RealFft owns its buffers. Construction allocates; forward/backward never do.
class RealFft {
public:
    // n >= 2 and even; kInvalidArgument (schema::Error) otherwise.
    explicit RealFft(std::size_t n);
    ~RealFft();
    RealFft(const RealFft&) = delete;
    RealFft& operator=(const RealFft&) = delete;

    std::size_t size() const { return m_n; }
    // n real values: the input of forward() and the output of backward().
    std::span<double> real() { return {m_real, m_n}; }
    // n/2 + 1 complex values: the output of forward() and the input of backward().
    std::span<std::complex<double>> spectrum() { return {m_spectrum, m_n / 2 + 1}; }

    // real -> spectrum, unnormalised (FFTW's sign -1).
    void forward();
    // spectrum -> real, unnormalised (a forward then a backward multiplies by n); destroys
    // spectrum.
    void backward();

private:
    std::size_t m_n;
    double* m_real = nullptr;
    std::complex<double>* m_spectrum = nullptr;
    const void* m_plans = nullptr;
};

}  // namespace prosodb::dsp
