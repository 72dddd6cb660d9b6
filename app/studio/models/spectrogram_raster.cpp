// app/studio/models/spectrogram_raster.cpp: time, then frequency, resampled by interpolation or
// averaging; then Praat's grey scale.
#include "app/studio/models/spectrogram_raster.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace prosodb::studio {

namespace {

// What a column of silence reads: Praat's floor, 10 log10(10⁻³⁰ / 4·10⁻¹⁰).
constexpr double kRasterSilentDb = -86.0206;
const double kRasterMissing = std::numeric_limits<double>::quiet_NaN();

// exp and log rather than pow and log10: the same values, in less time.
constexpr double kRasterDbToLn = 0.23025850929940458;  // ln(10) / 10.
double rasterPower(double db) {
    return std::exp(db * kRasterDbToLn);
}
double rasterDb(double power) {
    return std::log(power) / kRasterDbToLn;
}

// How one output cell reads the input cells: the mean power of cells first … last when
// last >= first, else the linear interpolation (in dB) of cell `first` and `first + 1` with
// weight `w` on the second.
struct RasterTap {
    std::int64_t first = 0;
    std::int64_t last = -1;
    double w = 0.0;
};

// Cells centred at origin + i × step (i in [lo, hi]); output cell j spans [a_j, a_j + width).
RasterTap rasterTap(
    double a, double width, double origin, double step, std::int64_t lo, std::int64_t hi) {
    RasterTap t;
    const auto first = static_cast<std::int64_t>(std::ceil((a - origin) / step));
    const auto end = static_cast<std::int64_t>(std::ceil((a + width - origin) / step));
    if (end > first) {
        t.first = std::max(first, lo);
        t.last = std::min(end - 1, hi);
        if (t.last >= t.first) return t;
    }
    const double u = std::clamp((a + 0.5 * width - origin) / step, static_cast<double>(lo),
                                static_cast<double>(hi));
    t.first = std::min(static_cast<std::int64_t>(std::floor(u)), std::max(lo, hi - 1));
    t.last = -1;
    t.w = hi > lo ? u - static_cast<double>(t.first) : 0.0;
    return t;
}

template <class Get>
double rasterApply(const RasterTap& t, Get get) {
    if (t.last == t.first) return get(t.first);
    if (t.last > t.first) {
        double sum = 0.0;
        for (std::int64_t i = t.first; i <= t.last; ++i) {
            const double v = get(i);
            if (std::isnan(v)) return kRasterMissing;
            sum += rasterPower(v);
        }
        return rasterDb(sum / static_cast<double>(t.last - t.first + 1));
    }
    const double v0 = get(t.first);
    if (t.w == 0.0) return v0;
    return (1.0 - t.w) * v0 + t.w * get(t.first + 1);
}

}  // namespace

SpectrogramRaster renderSpectrogram(const SpectrogramColumns& columns,
                                    const SpectrogramSettings& settings,
                                    double startSeconds,
                                    double endSeconds,
                                    int width,
                                    int height) {
    SpectrogramRaster out;
    if (width <= 0 || height <= 0 || !(endSeconds > startSeconds) || columns.bins <= 0 ||
        !(columns.step > 0) || !(columns.binHz > 0))
        return out;
    out.width = width;
    out.height = height;
    out.grey.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), 255);

    // The columns the view reads, one either side for interpolation, pre-emphasised.
    const double step = columns.step;
    const auto cLo =
        static_cast<std::int64_t>(std::floor((startSeconds - columns.firstTime) / step)) - 1;
    const auto cHi =
        static_cast<std::int64_t>(std::ceil((endSeconds - columns.firstTime) / step)) + 1;
    const auto bins = static_cast<std::size_t>(columns.bins);
    std::vector<double> emphasis(bins);
    for (std::size_t b = 0; b < bins; ++b)
        emphasis[b] =
            settings.preEmphasisDb * std::log2(static_cast<double>(b + 1) * columns.binHz / 1000.0);
    const auto count = static_cast<std::size_t>(cHi - cLo + 1);
    std::vector<double> e(count * bins);
    double loudest = -std::numeric_limits<double>::infinity();
    for (std::int64_t c = cLo; c <= cHi; ++c) {
        double* row = e.data() + static_cast<std::size_t>(c - cLo) * bins;
        const bool inside = c >= columns.minColumn && c <= columns.maxColumn;
        const float* values = inside ? columns.column(c) : nullptr;
        const double centre = columns.firstTime + static_cast<double>(c) * step;
        // Praat's maximum is over the frames in the window, widened by just under half a frame.
        const bool inView =
            centre >= startSeconds - 0.49999 * step && centre <= endSeconds + 0.49999 * step;
        for (std::size_t b = 0; b < bins; ++b) {
            if (!inside) {
                row[b] = kRasterSilentDb + emphasis[b];
            } else if (!values) {
                row[b] = kRasterMissing;
            } else {
                row[b] = values[b] + emphasis[b];
                if (inView) loudest = std::max(loudest, row[b]);
            }
        }
        if (inside && !values) out.complete = false;
    }
    out.maximumDb = settings.autoscaling ? std::max(0.0, loudest) : settings.maximumDb;

    // Time: one column of values per pixel column.
    const double dt = (endSeconds - startSeconds) / width;
    std::vector<double> t(static_cast<std::size_t>(width) * bins);
    for (int x = 0; x < width; ++x) {
        const RasterTap tap =
            rasterTap(startSeconds + x * dt, dt, columns.firstTime, step, cLo, cHi);
        for (std::size_t b = 0; b < bins; ++b) {
            t[static_cast<std::size_t>(x) * bins + b] = rasterApply(tap, [&](std::int64_t c) {
                return e[static_cast<std::size_t>(c - cLo) * bins + b];
            });
        }
    }

    // Frequency: row y (0 at the top) spans [top·(H-y-1)/H, top·(H-y)/H).
    const double df = settings.viewToHz / height;
    const double lastEdge = columns.firstHz + (static_cast<double>(bins) - 0.5) * columns.binHz;
    const double floorDb = out.maximumDb - settings.dynamicRangeDb;
    for (int y = 0; y < height; ++y) {
        const double fa = df * (height - 1 - y);
        if (fa + 0.5 * df > lastEdge) continue;  // Above the analysis: white.
        const RasterTap tap = rasterTap(fa, df, columns.firstHz, columns.binHz, 0,
                                        static_cast<std::int64_t>(bins) - 1);
        std::uint8_t* line = out.grey.data() + static_cast<std::size_t>(y) * width;
        for (int x = 0; x < width; ++x) {
            const double* col = t.data() + static_cast<std::size_t>(x) * bins;
            const double v =
                rasterApply(tap, [&](std::int64_t b) { return col[static_cast<std::size_t>(b)]; });
            if (std::isnan(v)) continue;
            const double level = std::clamp((v - floorDb) / settings.dynamicRangeDb, 0.0, 1.0);
            line[x] = static_cast<std::uint8_t>(std::lround(255.0 * (1.0 - level)));
        }
    }
    return out;
}

}  // namespace prosodb::studio
