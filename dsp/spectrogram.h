// dsp/spectrogram.h: short-time power spectra as Praat's "Sound: To Spectrogram..." computes them.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "dsp/sound.h"

namespace prosodb::dsp {

class RealFft;

// Praat's window shapes, in its form's order. For the Gaussian the physical window is twice the
// effective length, cut at exp(-12); the others are as long as the effective length.
enum class SpectrogramWindow { kSquare, kHamming, kBartlett, kWelch, kHanning, kGaussian };

// Praat's parameters by their names in its form, with its defaults (the "wide-band" setting;
// windowLength 0.03 s gives the narrow-band one). The steps are lower bounds: Praat raises them
// so that it never oversamples the window's effective time or frequency width more than
// maximumTimeOversampling / maximumFrequencyOversampling times (both 8 in its form).
struct SpectrogramSettings {
    double windowLength = 0.005;       // Seconds, > 0: the effective length.
    double maximumFrequency = 5000.0;  // Hz, > 0; clipped to the Nyquist frequency.
    double timeStep = 0.002;           // Seconds, > 0, a lower bound (see above).
    double frequencyStep = 20.0;       // Hz, > 0, a lower bound, then rounded to whole FFT bins.
    SpectrogramWindow windowShape = SpectrogramWindow::kGaussian;
    double maximumTimeOversampling = 8.0;       // > 0.
    double maximumFrequencyOversampling = 8.0;  // > 0.

    // Throws kInvalidArgument (schema::Error) naming the first setting out of its range.
    void validate() const;
    // The settings as JSON text with Praat's names, for a track's provenance.
    std::string toJson() const;
};

// What Praat derives from the settings and the sample rate: the actual steps, the window and
// FFT sizes and the frequency bands. Band b (0-based) sums FFT bins b·binsPerBand ...
// (b + 1)·binsPerBand - 1 and is centred at firstFrequency + b·frequencyStep Hz.
struct SpectrogramLayout {
    double rateHz = 0.0;
    double timeStep = 0.0;        // Seconds, after the oversampling bound.
    double physicalWindow = 0.0;  // Seconds: 2 × windowLength for the Gaussian, else windowLength.
    long windowSamples = 0;       // Even, >= 2: the samples one frame reads.
    long fftSize =
        0;  // Power of two >= windowSamples and >= 2 · bands · Nyquist / maximumFrequency.
    long binsPerBand = 0;           // >= 1.
    double fftBinHz = 0.0;          // rateHz / fftSize.
    double frequencyStep = 0.0;     // Hz, binsPerBand × fftBinHz.
    double firstFrequency = 0.0;    // Hz, centre of band 0: (frequencyStep - fftBinHz) / 2.
    double maximumFrequency = 0.0;  // Hz, after clipping to Nyquist.
    int bands = 0;                  // floor(maximumFrequency / frequencyStep), >= 1.
};

// Throws kInvalidArgument for bad settings, a window shorter than two samples, or a frequency
// step wider than the maximum frequency (no band would fit).
SpectrogramLayout spectrogramLayout(double rateHz, const SpectrogramSettings& settings);

// Power per frame and band, frame-major (one frame's bands are contiguous, as a display column).
// The values are Praat's: the band's summed |FFT|² divided by the window's energy Σw² and by
// binsPerBand, in squared sample units (Pa² for a sound in pascals) per FFT bin. Praat labels
// them Pa²/Hz; a one-sided density in Pa²/Hz is value × 2 / rateHz. A sine of amplitude A puts
// about A² · fftSize / 4 into its band (all bands summed), white noise of variance σ² gives σ²
// per bin.
struct Spectrogram {
    double firstTime = 0.0;       // Seconds, centre of frame 0.
    double timeStep = 0.0;        // Seconds.
    double firstFrequency = 0.0;  // Hz, centre of band 0.
    double frequencyStep = 0.0;   // Hz.
    std::int64_t frames = 0;
    int bands = 0;
    std::vector<double> power;  // frames × bands.

    double at(std::int64_t frame, int band) const {
        return power[static_cast<std::size_t>(frame) * static_cast<std::size_t>(bands) +
                     static_cast<std::size_t>(band)];
    }
    double frameTime(std::int64_t frame) const {
        return firstTime + static_cast<double>(frame) * timeStep;
    }
    double bandFrequency(int band) const {
        return firstFrequency + static_cast<double>(band) * frequencyStep;
    }
};

// Praat's "To Spectrogram...": frames as many as fit whole windows, centred in the sound
// (1 + floor((duration - physicalWindow) / timeStep) of them); channels' powers averaged.
// Throws kInvalidArgument as spectrogramLayout does, when the sound is shorter than the physical
// window, or when the result would exceed 2^28 values (2 GiB; compute such spectrograms in
// stretches with SpectrogramAnalyser). `threads` > 1 splits the frames into stretches (at
// least 50 frames each); the result does not depend on it.
Spectrogram analyseSpectrogram(const Sound& sound,
                               const SpectrogramSettings& settings = {},
                               int threads = 1);

// One frame at a time, for tiles computed on demand (the studio) and for analyseSpectrogram.
// Makes the window, the FFT buffers and the plan once; frame() allocates nothing. Not thread-safe:
// use one analyser per thread.
class SpectrogramAnalyser {
public:
    // Throws as spectrogramLayout does.
    SpectrogramAnalyser(double rateHz, const SpectrogramSettings& settings);
    ~SpectrogramAnalyser();
    SpectrogramAnalyser(const SpectrogramAnalyser&) = delete;
    SpectrogramAnalyser& operator=(const SpectrogramAnalyser&) = delete;

    const SpectrogramLayout& layout() const { return m_layout; }
    // The value a sine of amplitude 1 at a band's centre frequency gives in that band (its image
    // at minus the frequency left out, which is negligible a few bands above 0 Hz): the
    // reference for decibels re a full-scale sine, 10 log10(value / unitSineValue()).
    double unitSineValue() const { return m_unitSine; }

    // The frame centred at `time` seconds on Praat's axis (sample k, 0-based, at (k + 0.5) /
    // rateHz): the window starts halfway between the two samples around `time`, as Praat's does.
    // Samples outside the span read as zero, so tiles may reach past either end. `bands` must hold
    // layout().bands values (kInvalidArgument otherwise).
    void frame(std::span<const double> samples, double time, std::span<double> bands);
    void frame(std::span<const float> samples, double time, std::span<double> bands);
    // All channels of a sound, their powers averaged.
    void frame(const Sound& sound, double time, std::span<double> bands);

private:
    template <class T>
    void addChannel(const T* samples, std::int64_t count, std::int64_t first);
    void finish(int channels, std::span<double> bands);
    std::int64_t firstSample(double time) const;

    SpectrogramLayout m_layout;
    std::vector<double> m_window;
    std::vector<double> m_power;  // fftSize / 2 + 1 bins.
    double m_scale = 0.0;         // 1 / (Σw² · binsPerBand).
    double m_unitSine = 0.0;
    std::unique_ptr<RealFft> m_fft;
};

}  // namespace prosodb::dsp
