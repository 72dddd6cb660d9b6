// app/studio/spectrogram_tile.cpp: windowed FFT frames for one tile.
#include "app/studio/spectrogram_tile.h"

#include <algorithm>
#include <cmath>
#include <complex>

#include "dsp/real_fft.h"
#include "schema/error.h"

namespace prosodb::studio {

SpectrogramTile computeSpectrogramTile(std::span<const float> samples, double rateHz, const SpectrogramSettings& settings,
                                       double stepSeconds, std::int64_t firstFrame, int frameCount) {
    if (!(rateHz > 0) || !(stepSeconds > 0) || !(settings.windowSeconds > 0) || frameCount < 0) {
        throw schema::Error(schema::ErrorKind::kInvalidArgument, "spectrogram",
                            "rate, step and window must be positive and the frame count not negative");
    }
    // Praat's Gaussian window: physical length twice the effective one, edges at exp(-12).
    const auto windowSamples = std::max<std::int64_t>(2, static_cast<std::int64_t>(std::llround(2 * settings.windowSeconds * rateHz)));
    // Zero-padded to twice the window, so neighbouring bins overlap and can be averaged.
    std::size_t n = 2;
    while (n < 2 * static_cast<std::size_t>(windowSamples)) n *= 2;
    std::vector<double> window(static_cast<std::size_t>(windowSamples));
    double windowSum = 0.0;
    const double half = static_cast<double>(windowSamples) / 2;
    const double edge = std::exp(-12.0);
    for (std::int64_t i = 0; i < windowSamples; ++i) {
        const double x = (static_cast<double>(i) + 0.5 - half) / half;
        window[static_cast<std::size_t>(i)] = (std::exp(-12.0 * x * x) - edge) / (1 - edge);
        windowSum += window[static_cast<std::size_t>(i)];
    }
    // A sine of amplitude 1 puts windowSum / 2 into its bin.
    const double reference = windowSum * windowSum / 4;

    SpectrogramTile tile;
    tile.firstFrame = firstFrame;
    tile.frames = frameCount;
    tile.binHz = rateHz / static_cast<double>(n);
    tile.bins = static_cast<int>(std::min<double>(static_cast<double>(n / 2 + 1), std::floor(settings.maxFrequencyHz / tile.binHz) + 1));
    tile.db.assign(static_cast<std::size_t>(frameCount) * static_cast<std::size_t>(tile.bins), -200.0f);

    dsp::RealFft fft(n);
    const auto total = static_cast<std::int64_t>(samples.size());
    for (int f = 0; f < frameCount; ++f) {
        const double centre = (static_cast<double>(firstFrame + f) + 0.5) * stepSeconds * rateHz - 0.5;
        const auto first = static_cast<std::int64_t>(std::llround(centre - half + 0.5));
        std::span<double> in = fft.real();
        std::fill(in.begin(), in.end(), 0.0);
        double mean = 0.0;
        for (std::int64_t i = 0; i < windowSamples; ++i) {
            const std::int64_t s = first + i;
            if (s >= 0 && s < total) mean += samples[static_cast<std::size_t>(s)];
        }
        mean /= static_cast<double>(windowSamples);
        for (std::int64_t i = 0; i < windowSamples; ++i) {
            const std::int64_t s = first + i;
            const double v = s >= 0 && s < total ? samples[static_cast<std::size_t>(s)] - mean : 0.0;
            in[static_cast<std::size_t>(i)] = v * window[static_cast<std::size_t>(i)];
        }
        fft.forward();
        const std::span<std::complex<double>> spectrum = fft.spectrum();
        const int last = static_cast<int>(spectrum.size()) - 1;
        for (int b = 0; b < tile.bins; ++b) {
            // A three-bin average keeps one periodogram's deep random nulls out of the picture;
            // a sine's peak bin loses under 2 dB of its level.
            const double power = (std::norm(spectrum[static_cast<std::size_t>(std::max(b - 1, 0))]) +
                                  2 * std::norm(spectrum[static_cast<std::size_t>(b)]) +
                                  std::norm(spectrum[static_cast<std::size_t>(std::min(b + 1, last))])) /
                                 (4 * reference);
            tile.db[static_cast<std::size_t>(f) * static_cast<std::size_t>(tile.bins) + static_cast<std::size_t>(b)] =
                static_cast<float>(10.0 * std::log10(power + 1e-20));
        }
    }
    return tile;
}

}  // namespace prosodb::studio
