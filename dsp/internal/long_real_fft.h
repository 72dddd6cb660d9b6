// dsp/internal/long_real_fft.h: a real FFT of a whole recording, as a complex FFT of half the
// length, whose FFTW plan costs milliseconds where the real one's costs a third of a second.
#pragma once

#include <complex>
#include <cstddef>
#include <span>

namespace prosodb::dsp {

// The transforms of RealFft (same scaling and sign: forward then backward multiplies by n)
// for large n. n points of real data are n / 2 complex points (even samples real, odd
// imaginary); their FFT is split into the real FFT's n / 2 + 1 values with the twiddle factors
// exp(-2 pi i k / n), kept per size for the life of the process (as are the plans, made under a
// lock). One buffer holds both views, so forward() overwrites real() and backward() spectrum().
class LongRealFft {
public:
    // n a multiple of 4, at least 8; kInvalidArgument (schema::Error) otherwise.
    explicit LongRealFft(std::size_t n);
    ~LongRealFft();
    LongRealFft(const LongRealFft&) = delete;
    LongRealFft& operator=(const LongRealFft&) = delete;

    std::size_t size() const { return m_n; }
    std::span<double> real() { return {reinterpret_cast<double*>(m_data), m_n}; }
    std::span<std::complex<double>> spectrum() { return {m_data, m_n / 2 + 1}; }

    void forward();   // real -> spectrum.
    void backward();  // spectrum -> real.

private:
    std::size_t m_n;
    std::complex<double>* m_data = nullptr;
    const void* m_plans = nullptr;
};

}  // namespace prosodb::dsp
