// app/studio/models/spectrogram_raster.h: a view's spectrogram as grey pixels, the way Praat's
// Spectrogram: Paint maps it (Qt-free, so that the picture is tested without a screen).
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "app/studio/models/spectrogram_tile.h"

namespace prosodb::studio {

// The columns a view is drawn from: column c (minColumn … maxColumn hold the signal) is centred
// at firstTime + c × step seconds and has `bins` values (tile dB/Hz, no pre-emphasis), band b
// centred at firstHz + b × binHz. `column` returns a column's values, or nullptr while its tile
// is still being computed; columns outside minColumn … maxColumn are silence and never asked.
struct SpectrogramColumns {
    double firstTime = 0.0;
    double step = 0.0;  // Seconds, > 0.
    std::int64_t minColumn = 0;
    std::int64_t maxColumn = -1;
    int bins = 0;
    double firstHz = 0.0;
    double binHz = 0.0;  // > 0.
    std::function<const float*(std::int64_t column)> column;
};

struct SpectrogramRaster {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> grey;  // Row-major, row 0 at the top (viewToHz); 255 is white.
    double maximumDb = 0.0;          // The top of the grey scale used, dB/Hz.
    bool complete = true;            // False when a column was missing (its pixels white).

    std::uint8_t at(int x, int y) const {
        return grey[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                    static_cast<std::size_t>(x)];
    }
};

// Renders [startSeconds, endSeconds) × [0, settings.viewToHz] onto width × height pixels, as
// Praat's Paint does: the settings' pre-emphasis (Praat's: + p·log2(f / 1000 Hz) dB, f the
// band's upper edge), black at the maximum (autoscaling: the loudest pre-emphasised value of the
// columns in view, and at least 0 dB/Hz, as Praat's) and white at dynamicRangeDb below it. Where
// a pixel is narrower (lower) than a column (band), values are interpolated linearly in dB
// between the two nearest; where it is wider, the power of the columns (bands) whose centres
// fall in it is averaged. Above the last band (the Nyquist frequency under viewToHz) is white.
// An empty raster for a non-positive size or an empty span.
SpectrogramRaster renderSpectrogram(const SpectrogramColumns& columns,
                                    const SpectrogramSettings& settings,
                                    double startSeconds,
                                    double endSeconds,
                                    int width,
                                    int height);

}  // namespace prosodb::studio
