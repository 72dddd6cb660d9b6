// app/studio/models/spectrogram_tile.h: short-time power spectra of a stretch of samples, the unit
// the spectrogram layer computes in the background (Qt-free, through dsp's Praat spectrogram).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

namespace prosodb::studio {

// Praat's Sound: To Spectrogram defaults: a Gaussian window whose effective length is
// windowSeconds (physically twice as long), frequencies up to maxFrequencyHz.
// Wide band: 0.005 s; narrow band: 0.03 s.
struct SpectrogramSettings {
    double windowSeconds = 0.005;
    double maxFrequencyHz = 5000.0;
};

// frames × bins power values in dB re a full-scale sine (a sine of amplitude 1 at a band's
// centre gives 0 dB there), row-major by frame: Praat's bands (dsp::SpectrogramAnalyser),
// band b centred at firstHz + b × binHz.
struct SpectrogramTile {
    std::int64_t firstFrame = 0;
    int frames = 0;
    int bins = 0;
    double binHz = 0.0;    // Praat's frequency step.
    double firstHz = 0.0;  // Centre of band 0.
    std::vector<float> db;
    float at(int frame, int bin) const {
        return db[static_cast<std::size_t>(frame) * static_cast<std::size_t>(bins) +
                  static_cast<std::size_t>(bin)];
    }
};

// Frames k = firstFrame … firstFrame + frameCount - 1, frame k centred at (k + 0.5) × stepSeconds;
// sample i sits at (i + 0.5) / rateHz; samples outside the signal count as zero. The window,
// FFT size and bands are Praat's (docs/dsp.md). kInvalidArgument (schema::Error) for a
// non-positive rate, step or window, or a negative frame count.
SpectrogramTile computeSpectrogramTile(std::span<const float> samples,
                                       double rateHz,
                                       const SpectrogramSettings& settings,
                                       double stepSeconds,
                                       std::int64_t firstFrame,
                                       int frameCount);

}  // namespace prosodb::studio
