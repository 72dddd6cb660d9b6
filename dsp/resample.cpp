// dsp/resample.cpp: Praat's Sound_resample and Sound_upsample (fon/Sound.cpp), on FFTW.
// Praat's FFT keeps the spectrum packed as Numerical Recipes does (DC, Nyquist, then real and
// imaginary parts bin by bin); its low-pass zeroes by index in that packing, which can cut a
// bin's imaginary part and keep its real part, so the cut below is placed in the same packing.
#include "dsp/resample.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>

#include <fmt/format.h>

#include "dsp/internal/long_real_fft.h"
#include "dsp/internal/real_fft.h"
#include "schema/error.h"

namespace prosodb::dsp {

using schema::Error;
using schema::ErrorKind;

namespace {

constexpr long kResampleTurnAround = 1000;  // Zeros padded at each end against wrap-around.

long roundUpToPowerOfTwo(long n) {
    long p = 1;
    while (p < n) p <<= 1;
    return p;
}

constexpr double kResamplePi = std::numbers::pi;

// Praat 6.3's windowed sinc (melder/NUMinterpol.cpp, before 6.4 made the window symmetric):
// around x = midleft + f (0 < f < 1) with `depth` samples a side, the raised-cosine window on
// the left side reaches f + depth samples and on the right 1 - f + depth. Writes the 2 depth
// weights of y[midleft - depth + 1 .. midleft + depth], with Praat's recurrences for the sines.
void resampleSincWeights(double f, long depth, double* w) {
    double a = kResamplePi * f;
    double halfsina = 0.5 * std::sin(a);
    double aa = a / (f + static_cast<double>(depth));
    double daa = kResamplePi / (f + static_cast<double>(depth));
    double cosaa = std::cos(aa), sinaa = std::sin(aa);
    double cosdaa = std::cos(daa), sindaa = std::sin(daa);
    for (long j = 0; j < depth; ++j) {  // y[midleft - j]
        w[depth - 1 - j] = halfsina / a * (1.0 + cosaa);
        a += kResamplePi;
        const double help = cosaa * cosdaa - sinaa * sindaa;
        sinaa = cosaa * sindaa + sinaa * cosdaa;
        cosaa = help;
        halfsina = -halfsina;
    }
    a = kResamplePi * (1.0 - f);
    halfsina = 0.5 * std::sin(a);
    aa = a / (static_cast<double>(depth) + 1.0 - f);
    daa = kResamplePi / (static_cast<double>(depth) + 1.0 - f);
    cosaa = std::cos(aa);
    sinaa = std::sin(aa);
    cosdaa = std::cos(daa);
    sindaa = std::sin(daa);
    for (long j = 0; j < depth; ++j) {  // y[midleft + 1 + j]
        w[depth + j] = halfsina / a * (1.0 + cosaa);
        a += kResamplePi;
        const double help = cosaa * cosdaa - sinaa * sindaa;
        sinaa = cosaa * sindaa + sinaa * cosdaa;
        cosaa = help;
        halfsina = -halfsina;
    }
}

// Praat 6.3's NUM_interpolate_sinc at 1-based position x: end values held outside [1, n],
// the sample itself on a sample, the depth clipped to the samples available (0: nearest,
// 1: linear, 2: cubic).
double resampleInterpolate(std::span<const double> y, double x, long depth, double* weights) {
    const long n = static_cast<long>(y.size());
    const double* p = y.data() - 1;
    if (x < 1.0) return p[1];
    if (x > static_cast<double>(n)) return p[n];
    const long midleft = static_cast<long>(std::floor(x)), midright = midleft + 1;
    if (x == static_cast<double>(midleft)) return p[midleft];
    depth = std::min({depth, midright - 1, n - midleft});
    if (depth <= 0) return p[static_cast<long>(std::floor(x + 0.5))];
    const double f = x - static_cast<double>(midleft);
    if (depth == 1) return p[midleft] + f * (p[midright] - p[midleft]);
    if (depth == 2) {
        const double yl = p[midleft], yr = p[midright];
        const double dyl = 0.5 * (yr - p[midleft - 1]), dyr = 0.5 * (p[midright + 1] - yl);
        const double fir = static_cast<double>(midright) - x;
        return yl * fir + yr * f -
               f * fir * (0.5 * (dyr - dyl) + (f - 0.5) * (dyl + dyr - 2 * (yr - yl)));
    }
    resampleSincWeights(f, depth, weights);
    const double* from = p + (midleft - depth + 1);
    double sum = 0.0;
    for (long k = depth - 1; k >= 0; --k) sum += from[k] * weights[k];
    for (long k = depth; k < 2 * depth; ++k) sum += from[k] * weights[k];
    return sum;
}

using ResampleVec = double __attribute__((vector_size(32)));

// Eight lanes of partial sums (AVX2 where the CPU has it, without FMA, so the result does not
// depend on the CPU); the order differs from Praat's by rounding only.
__attribute__((target_clones("avx2", "default"))) double resampleDot(const double* y,
                                                                     const double* w,
                                                                     long n) {
    ResampleVec a = {0, 0, 0, 0}, b = {0, 0, 0, 0};
    long k = 0;
    for (; k + 8 <= n; k += 8) {
        ResampleVec y0, y1, w0, w1;
        __builtin_memcpy(&y0, y + k, sizeof y0);
        __builtin_memcpy(&y1, y + k + 4, sizeof y1);
        __builtin_memcpy(&w0, w + k, sizeof w0);
        __builtin_memcpy(&w1, w + k + 4, sizeof w1);
        a += y0 * w0;
        b += y1 * w1;
    }
    a += b;
    double sum = (a[0] + a[1]) + (a[2] + a[3]);
    for (; k < n; ++k) sum += y[k] * w[k];
    return sum;
}

// The sinc interpolation of a whole channel. Between integer rates in the ratio q / p (lowest
// terms) the positions' fractions are multiples of 1 / (2 p), so each of those phases' weights
// is made once: a table of 2 p rows. A position off its phase by more than 1e-7 (a rate that
// is not an integer, or rounding), or too near an end for the full depth, is interpolated
// directly, as Praat does it.
void resampleSincChannel(std::span<const double> y,
                         double oldX1,
                         double oldDx,
                         double newX1,
                         double newDx,
                         double oldRate,
                         double newRate,
                         long depth,
                         double* out,
                         long n) {
    const long nx = static_cast<long>(y.size());
    std::vector<double> scratch(static_cast<std::size_t>(2 * depth));
    long phases = 0;
    const double oldRound = std::round(oldRate), newRound = std::round(newRate);
    if (oldRate == oldRound && newRate == newRound && oldRound < 1e9 && newRound < 1e9) {
        const long g = std::gcd(static_cast<long>(oldRound), static_cast<long>(newRound));
        const long p = static_cast<long>(newRound) / g;
        if (p <= 2048) phases = 2 * p;
    }
    const std::size_t width = static_cast<std::size_t>(2 * depth);
    std::vector<double> table(static_cast<std::size_t>(phases) * width);
    std::vector<char> made(static_cast<std::size_t>(phases), 0);
    for (long i = 1; i <= n; ++i) {
        const double x = newX1 + static_cast<double>(i - 1) * newDx;
        const double index = (x - oldX1) / oldDx + 1.0;
        double& result = out[i - 1];
        long midleft = static_cast<long>(std::floor(index));
        if (phases > 0 && midleft - depth + 1 >= 1 && midleft + depth + 1 <= nx) {
            const double scaled =
                (index - static_cast<double>(midleft)) * static_cast<double>(phases);
            long phase = std::lround(scaled);
            if (std::fabs(scaled - static_cast<double>(phase)) <
                1e-7 * static_cast<double>(phases)) {
                if (phase == phases) {
                    phase = 0;
                    ++midleft;
                }
                if (phase == 0) {
                    result = y[static_cast<std::size_t>(midleft - 1)];
                    continue;
                }
                double* w = table.data() + static_cast<std::size_t>(phase) * width;
                if (!made[static_cast<std::size_t>(phase)]) {
                    resampleSincWeights(static_cast<double>(phase) / static_cast<double>(phases),
                                        depth, w);
                    made[static_cast<std::size_t>(phase)] = 1;
                }
                result = resampleDot(y.data() + (midleft - depth), w, 2 * depth);
                continue;
            }
        }
        result = resampleInterpolate(y, index, depth, scratch.data());
    }
}

// Whether Praat's packed index (1-based) of bin k's real or imaginary part is at or past `cut`.
bool resamplePackedZeroed(long packedIndex, long cut) {
    return packedIndex >= cut;
}

// Praat's anti-aliasing: zero every packed FFT value from index `cut` on, and the Nyquist value.
// The filtered signal is left in place in `fft`, whose buffer it returns a view of.
std::span<const double> lowPass(std::span<const double> x,
                                double upfactor,
                                std::unique_ptr<LongRealFft>& fft) {
    const long nx = static_cast<long>(x.size());
    const long nfft = roundUpToPowerOfTwo(nx + 2 * kResampleTurnAround);
    if (!fft || fft->size() != static_cast<std::size_t>(nfft))
        fft = std::make_unique<LongRealFft>(static_cast<std::size_t>(nfft));
    auto real = fft->real();
    std::fill(real.begin(), real.begin() + kResampleTurnAround, 0.0);
    std::copy(x.begin(), x.end(), real.begin() + kResampleTurnAround);
    std::fill(real.begin() + kResampleTurnAround + nx, real.end(), 0.0);
    fft->forward();
    auto spectrum = fft->spectrum();
    const long cut = static_cast<long>(std::floor(upfactor * static_cast<double>(nfft)));
    const long half = nfft / 2;
    if (resamplePackedZeroed(1, cut)) spectrum[0] = 0.0;
    spectrum[static_cast<std::size_t>(half)] = 0.0;
    for (long k = 1; k < half; ++k) {
        auto& bin = spectrum[static_cast<std::size_t>(k)];
        const bool re = resamplePackedZeroed(2 * k + 1, cut);
        const bool im = resamplePackedZeroed(2 * k + 2, cut);
        if (re && im) {
            std::fill(spectrum.begin() + k, spectrum.end(), 0.0);
            break;
        }
        if (im) bin = {bin.real(), 0.0};
    }
    fft->backward();
    const double factor = 1.0 / static_cast<double>(nfft);
    double* y = real.data() + kResampleTurnAround;
    for (long i = 0; i < nx; ++i) y[i] *= factor;
    return {y, static_cast<std::size_t>(nx)};
}

Sound upsampleByTwo(const Sound& sound) {
    const long nx = static_cast<long>(sound.frames());
    const long nfft = roundUpToPowerOfTwo(nx + 2 * kResampleTurnAround);
    RealFft small(static_cast<std::size_t>(nfft));
    RealFft large(static_cast<std::size_t>(2 * nfft));
    const double factor = 1.0 / static_cast<double>(nfft);
    const long imin = static_cast<long>(static_cast<double>(nfft) * 0.95);
    const std::size_t outFrames = static_cast<std::size_t>(2 * nx);
    std::vector<double> out(outFrames * static_cast<std::size_t>(sound.channels()));
    for (int c = 0; c < sound.channels(); ++c) {
        const auto x = sound.channel(c);
        auto real = small.real();
        std::fill(real.begin(), real.end(), 0.0);
        std::copy(x.begin(), x.end(), real.begin() + kResampleTurnAround);
        small.forward();
        // Praat tapers packed values imin+1..nfft linearly to zero and drops the Nyquist value;
        // in the packing, value i belongs to bin (i - 1) / 2.
        auto from = small.spectrum();
        auto to = large.spectrum();
        std::fill(to.begin(), to.end(), 0.0);
        auto taper = [&](long packed) {
            return packed <= imin
                       ? 1.0
                       : static_cast<double>(nfft - packed) / static_cast<double>(nfft - imin);
        };
        to[0] = from[0].real() * taper(1);
        for (long k = 1; k < nfft / 2; ++k) {
            const auto& b = from[static_cast<std::size_t>(k)];
            to[static_cast<std::size_t>(k)] = {b.real() * taper(2 * k + 1),
                                               b.imag() * taper(2 * k + 2)};
        }
        large.backward();
        auto big = large.real();
        double* row = out.data() + static_cast<std::size_t>(c) * outFrames;
        for (std::size_t i = 0; i < outFrames; ++i)
            row[i] = big[i + 2 * static_cast<std::size_t>(kResampleTurnAround)] * factor;
    }
    const double newDx = sound.samplePeriod() / 2.0;
    return Sound(std::move(out), sound.channels(), 2.0 * sound.rateHz(),
                 sound.firstSampleTime() - 0.5 * (sound.samplePeriod() - newDx), sound.endTime());
}

}  // namespace

Sound resample(const Sound& sound, double rateHz, int precision) {
    if (!(rateHz > 0.0) || !std::isfinite(rateHz))
        throw Error(ErrorKind::kInvalidArgument, "resample",
                    fmt::format("sample rate {} Hz is not positive", rateHz));
    precision = std::clamp(precision, 0, 10000);
    const double upfactor = rateHz * sound.samplePeriod();
    if (std::fabs(upfactor - 2.0) < 1e-6) return upsampleByTwo(sound);
    if (std::fabs(upfactor - 1.0) < 1e-6) return sound;
    const double xmin = 0.0, xmax = sound.endTime();
    const long n = static_cast<long>(std::floor((xmax - xmin) * rateHz + 0.5));
    if (n < 1)
        throw Error(ErrorKind::kInvalidArgument, "resample",
                    fmt::format("a {} s sound at {} Hz would have no samples", xmax, rateHz));
    const double newDx = 1.0 / rateHz;
    const double newX1 = 0.5 * (xmin + xmax - static_cast<double>(n - 1) / rateHz);
    const double oldX1 = sound.firstSampleTime(), oldDx = sound.samplePeriod();
    const long nx = static_cast<long>(sound.frames());
    std::vector<double> out(static_cast<std::size_t>(n) *
                            static_cast<std::size_t>(sound.channels()));
    std::unique_ptr<LongRealFft> fft;  // One for all channels.
    for (int c = 0; c < sound.channels(); ++c) {
        std::span<const double> y = sound.channel(c);
        if (upfactor < 1.0) y = lowPass(y, upfactor, fft);
        double* row = out.data() + static_cast<std::size_t>(c) * static_cast<std::size_t>(n);
        if (precision > 1) {
            resampleSincChannel(y, oldX1, oldDx, newX1, newDx, sound.rateHz(), rateHz, precision,
                                row, n);
            continue;
        }
        for (long i = 1; i <= n; ++i) {
            const double x = newX1 + static_cast<double>(i - 1) * newDx;
            const double index = (x - oldX1) / oldDx + 1.0;
            const long left = static_cast<long>(std::floor(index));
            const double fraction = index - static_cast<double>(left);
            row[i - 1] = left < 1 || left >= nx
                             ? 0.0
                             : (1.0 - fraction) * y[static_cast<std::size_t>(left - 1)] +
                                   fraction * y[static_cast<std::size_t>(left)];
        }
    }
    return Sound(std::move(out), sound.channels(), rateHz, newX1, xmax);
}

}  // namespace prosodb::dsp
