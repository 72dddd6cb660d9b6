// app/studio/models/spectrogram_tile.h: the spectrogram's settings (Praat's names) and its frames
// on Praat's time grid, computed in tiles the spectrogram layer asks for (Qt-free, through dsp's
// Praat spectrogram).
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace prosodb::studio {

// What Praat's sound editor asks in "Spectrogram settings..." and its Paint draws with, with
// Praat's defaults. A Gaussian window whose effective length is windowSeconds (physically twice
// as long). The analysis stops at viewToHz, so the view range is also the analysis range.
struct SpectrogramSettings {
    static constexpr double kWideBandSeconds = 0.005;
    static constexpr double kNarrowBandSeconds = 0.03;

    double viewToHz = 5000.0;      // Top of the view (from 0 Hz), > 0; clipped to Nyquist.
    double windowSeconds = 0.005;  // Effective window length, 0.001 … 1 s.
    double dynamicRangeDb = 70.0;  // Shown below the maximum, > 0 (≤ 200).
    bool autoscaling = true;       // Maximum = the view's loudest (pre-emphasised) value.
    double maximumDb = 100.0;      // dB/Hz (re 2·10⁻⁵ Pa, Praat's), used when !autoscaling.
    double preEmphasisDb = 6.0;    // dB/octave added above 1 kHz (subtracted below), 0 … 24.
    // Praat's lower bound of the band spacing (dsp::SpectrogramSettings), raised so that there
    // are no more than 8 bands per effective bandwidth; Praat's editor uses viewTo / 250.
    double frequencyStepHz = 20.0;

    // The first setting out of its range, named with its value and unit; nullopt when all are
    // valid.
    std::optional<std::string> problem() const;
    bool operator==(const SpectrogramSettings&) const = default;
};

// Praat's frame times for a whole sound at the finest step Praat allows (8 frames per effective
// window length: 0.35 ms wide band, 2.1 ms narrow band, as its editor reaches when zoomed in),
// extended past both ends: frame k (any integer) is centred at firstTime + k × step seconds.
// Praat's "To Spectrogram..." with that time step makes frames 0 … count-1.
struct SpectrogramGrid {
    double firstTime = 0.0;  // Seconds.
    double step = 0.0;       // Seconds: windowSeconds / (8 √π).
    std::int64_t count = 0;  // Frames whose whole window lies in the sound (>= 1).
};

// kInvalidArgument (schema::Error) for a non-positive rate, a negative sample count or
// settings with a problem().
SpectrogramGrid spectrogramGrid(std::int64_t sampleCount,
                                double rateHz,
                                const SpectrogramSettings& settings);

// A tile of `columns` display columns at level L >= 0: column c averages the power of the grid's
// frames c·2^L … c·2^L + 2^L − 1 (at most kMaxFramesPerColumn of them, evenly spread), so that a
// zoomed-out view shows the mean power under a pixel rather than one frame's. Values are Praat's
// dB/Hz (10 log10(power / 4·10⁻¹⁰), power as dsp::Spectrogram's), without pre-emphasis,
// row-major by column: band b centred at firstHz + b × binHz.
struct SpectrogramTile {
    static constexpr int kMaxFramesPerColumn = 16;

    int level = 0;
    std::int64_t firstColumn = 0;
    int columns = 0;
    int bins = 0;
    double binHz = 0.0;       // Praat's frequency step.
    double firstHz = 0.0;     // Centre of band 0.
    double unitSineDb = 0.0;  // The value a sine of amplitude 1 gives in its band.
    double firstTime = 0.0;   // Seconds, centre of column firstColumn.
    double columnStep = 0.0;  // Seconds between column centres: grid step × 2^level.
    std::vector<float> db;

    float at(int column, int bin) const {
        return db[static_cast<std::size_t>(column) * static_cast<std::size_t>(bins) +
                  static_cast<std::size_t>(bin)];
    }
};

// Samples outside the signal count as zero (sample i sits at (i + 0.5) / rateHz, Praat's axis).
// kInvalidArgument (schema::Error) for a bad rate, grid or settings, a negative level or column
// count.
SpectrogramTile computeSpectrogramTile(std::span<const float> samples,
                                       double rateHz,
                                       const SpectrogramSettings& settings,
                                       const SpectrogramGrid& grid,
                                       int level,
                                       std::int64_t firstColumn,
                                       int columnCount);

}  // namespace prosodb::studio
