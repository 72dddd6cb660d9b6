// app/studio/models/spectrogram_tile.cpp: the settings' ranges, Praat's frame grid and one tile's
// columns from dsp's Praat spectrogram analyser.
#include "app/studio/models/spectrogram_tile.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "dsp/spectrogram.h"
#include "schema/error.h"

namespace prosodb::studio {

namespace {

// Praat's Paint: dB re 4·10⁻¹⁰, the squared 2·10⁻⁵ Pa hearing threshold.
constexpr double kTileReferencePower = 4.0e-10;
constexpr double kTileTinyPower = 1.0e-30;

dsp::SpectrogramSettings tileDspSettings(const SpectrogramSettings& s) {
    dsp::SpectrogramSettings praat;
    praat.windowLength = s.windowSeconds;
    praat.maximumFrequency = s.viewToHz;
    // Praat raises any smaller step to its oversampling bound, which is the grid's.
    praat.timeStep = 1e-9;
    praat.frequencyStep = s.frequencyStepHz;
    return praat;
}

void tileRequire(const SpectrogramSettings& settings, double rateHz) {
    if (!(rateHz > 0) || !std::isfinite(rateHz))
        throw schema::Error(schema::ErrorKind::kInvalidArgument, "spectrogram",
                            fmt::format("sample rate {} Hz is not positive", rateHz));
    if (const auto p = settings.problem())
        throw schema::Error(schema::ErrorKind::kInvalidArgument, "spectrogram settings", *p);
}

}  // namespace

std::optional<std::string> SpectrogramSettings::problem() const {
    auto outside = [](double v, double lo, double hi) { return !(v >= lo && v <= hi); };
    if (outside(viewToHz, 100.0, 100000.0))
        return fmt::format("view range up to {} Hz is outside 100 … 100000 Hz", viewToHz);
    if (outside(windowSeconds, 0.001, 1.0))
        return fmt::format("window length {} s is outside 0.001 … 1 s", windowSeconds);
    if (outside(dynamicRangeDb, 1.0, 200.0))
        return fmt::format("dynamic range {} dB is outside 1 … 200 dB", dynamicRangeDb);
    if (outside(maximumDb, -100.0, 300.0))
        return fmt::format("maximum {} dB/Hz is outside -100 … 300 dB/Hz", maximumDb);
    if (outside(preEmphasisDb, 0.0, 24.0))
        return fmt::format("pre-emphasis {} dB/octave is outside 0 … 24 dB/octave", preEmphasisDb);
    if (outside(frequencyStepHz, 0.1, 1000.0))
        return fmt::format("frequency step {} Hz is outside 0.1 … 1000 Hz", frequencyStepHz);
    return std::nullopt;
}

SpectrogramGrid spectrogramGrid(std::int64_t sampleCount,
                                double rateHz,
                                const SpectrogramSettings& settings) {
    tileRequire(settings, rateHz);
    if (sampleCount < 0)
        throw schema::Error(schema::ErrorKind::kInvalidArgument, "spectrogram",
                            fmt::format("{} samples", sampleCount));
    const dsp::SpectrogramLayout layout = dsp::spectrogramLayout(rateHz, tileDspSettings(settings));
    // Praat's expressions (Sound_to_Spectrogram): as many frames as whole windows fit, centred.
    const double dx = 1.0 / rateHz;
    const double duration = dx * static_cast<double>(sampleCount);
    SpectrogramGrid grid;
    grid.step = layout.timeStep;
    grid.count = duration >= layout.physicalWindow
                     ? 1 + static_cast<std::int64_t>(
                               std::floor((duration - layout.physicalWindow) / layout.timeStep))
                     : 1;
    grid.firstTime =
        0.5 * dx + 0.5 * (static_cast<double>(std::max<std::int64_t>(sampleCount, 1) - 1) * dx -
                          static_cast<double>(grid.count - 1) * layout.timeStep);
    return grid;
}

SpectrogramTile computeSpectrogramTile(std::span<const float> samples,
                                       double rateHz,
                                       const SpectrogramSettings& settings,
                                       const SpectrogramGrid& grid,
                                       int level,
                                       std::int64_t firstColumn,
                                       int columnCount) {
    tileRequire(settings, rateHz);
    if (!(grid.step > 0) || level < 0 || level > 40 || columnCount < 0)
        throw schema::Error(
            schema::ErrorKind::kInvalidArgument, "spectrogram tile",
            fmt::format("grid step {} s, level {}, {} columns", grid.step, level, columnCount));
    dsp::SpectrogramAnalyser analyser(rateHz, tileDspSettings(settings));
    const dsp::SpectrogramLayout& layout = analyser.layout();
    const std::int64_t span = std::int64_t{1} << level;
    const int used =
        static_cast<int>(std::min<std::int64_t>(span, SpectrogramTile::kMaxFramesPerColumn));

    SpectrogramTile tile;
    tile.level = level;
    tile.firstColumn = firstColumn;
    tile.columns = columnCount;
    tile.bins = layout.bands;
    tile.binHz = layout.frequencyStep;
    tile.firstHz = layout.firstFrequency;
    tile.unitSineDb = 10.0 * std::log10(analyser.unitSineValue() / kTileReferencePower);
    tile.columnStep = grid.step * static_cast<double>(span);
    tile.firstTime =
        grid.firstTime +
        (static_cast<double>(firstColumn * span) + 0.5 * static_cast<double>(span - 1)) * grid.step;
    const auto bins = static_cast<std::size_t>(tile.bins);
    tile.db.assign(static_cast<std::size_t>(columnCount) * bins, 0.0f);
    std::vector<double> bands(bins), sum(bins);
    for (int c = 0; c < columnCount; ++c) {
        std::fill(sum.begin(), sum.end(), 0.0);
        const std::int64_t first = (firstColumn + c) * span;
        for (int j = 0; j < used; ++j) {
            // Evenly spread when the column spans more frames than are averaged.
            const std::int64_t k = first + (span * (2 * j + 1)) / (2 * used);
            analyser.frame(samples, grid.firstTime + static_cast<double>(k) * grid.step, bands);
            for (std::size_t b = 0; b < bins; ++b) sum[b] += bands[b];
        }
        float* out = tile.db.data() + static_cast<std::size_t>(c) * bins;
        for (std::size_t b = 0; b < bins; ++b)
            out[b] = static_cast<float>(
                10.0 * std::log10((sum[b] / used + kTileTinyPower) / kTileReferencePower));
    }
    return tile;
}

}  // namespace prosodb::studio
