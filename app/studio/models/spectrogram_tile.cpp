// app/studio/models/spectrogram_tile.cpp: one tile's frames from dsp's Praat spectrogram analyser.
#include "app/studio/models/spectrogram_tile.h"

#include <cmath>

#include "dsp/spectrogram.h"
#include "schema/error.h"

namespace prosodb::studio {

SpectrogramTile computeSpectrogramTile(std::span<const float> samples,
                                       double rateHz,
                                       const SpectrogramSettings& settings,
                                       double stepSeconds,
                                       std::int64_t firstFrame,
                                       int frameCount) {
    if (!(rateHz > 0) || !(stepSeconds > 0) || !(settings.windowSeconds > 0) || frameCount < 0) {
        throw schema::Error(
            schema::ErrorKind::kInvalidArgument, "spectrogram",
            "rate, step and window must be positive and the frame count not negative");
    }
    dsp::SpectrogramSettings praat;
    praat.windowLength = settings.windowSeconds;
    praat.maximumFrequency = settings.maxFrequencyHz;
    // The tile chooses its own frame times; the step only has to be a valid setting.
    praat.timeStep = stepSeconds;
    dsp::SpectrogramAnalyser analyser(rateHz, praat);
    const dsp::SpectrogramLayout& layout = analyser.layout();

    SpectrogramTile tile;
    tile.firstFrame = firstFrame;
    tile.frames = frameCount;
    tile.bins = layout.bands;
    tile.binHz = layout.frequencyStep;
    tile.firstHz = layout.firstFrequency;
    tile.db.assign(static_cast<std::size_t>(frameCount) * static_cast<std::size_t>(tile.bins),
                   -200.0f);
    std::vector<double> bands(static_cast<std::size_t>(tile.bins));
    const double reference = analyser.unitSineValue();
    for (int f = 0; f < frameCount; ++f) {
        analyser.frame(samples, (static_cast<double>(firstFrame + f) + 0.5) * stepSeconds, bands);
        for (int b = 0; b < tile.bins; ++b) {
            tile.db[static_cast<std::size_t>(f) * static_cast<std::size_t>(tile.bins) +
                    static_cast<std::size_t>(b)] =
                static_cast<float>(
                    10.0 * std::log10(bands[static_cast<std::size_t>(b)] / reference + 1e-20));
        }
    }
    return tile;
}

}  // namespace prosodb::studio
