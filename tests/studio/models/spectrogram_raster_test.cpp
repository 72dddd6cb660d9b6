// tests/studio/models/spectrogram_raster_test.cpp: the grey picture's known answers (the scale,
// interpolation, averaging, white above Nyquist and for missing columns) and its parity with
// Praat's Spectrogram: Paint on the same sound.
#include "app/studio/models/spectrogram_raster.h"

#include <QImage>
#include <algorithm>
#include <cmath>
#include <map>

#include <gtest/gtest.h>

#include "tests/studio/qt_app.h"
#include "tests/support/praat.h"
#include "tests/support/signals.h"
#include "tests/support/temp_dir.h"
#include "tests/support/vowel_synth.h"

namespace prosodb::studio {
namespace {

// Columns every 0.01 s from 0 s, four bands of 1000 Hz from 500 Hz, values from a function.
struct RasterFixture {
    std::map<std::int64_t, std::vector<float>> values;
    SpectrogramColumns columns(std::int64_t count) {
        SpectrogramColumns c;
        c.firstTime = 0.0;
        c.step = 0.01;
        c.minColumn = 0;
        c.maxColumn = count - 1;
        c.bins = 4;
        c.firstHz = 500.0;
        c.binHz = 1000.0;
        c.column = [this](std::int64_t k) -> const float* {
            auto it = values.find(k);
            return it == values.end() ? nullptr : it->second.data();
        };
        return c;
    }
};

SpectrogramSettings rasterFlatSettings(double topHz = 4000.0) {
    SpectrogramSettings s;
    s.viewToHz = topHz;
    s.preEmphasisDb = 0.0;
    return s;
}

TEST(SpectrogramRasterTest, TheMaximumIsBlackAndTheDynamicRangeBelowItWhite) {
    RasterFixture f;
    for (int k = 0; k < 10; ++k) f.values[k] = {80.0f, 45.0f, 10.0f, 80.0f - k};
    const SpectrogramRaster r =
        renderSpectrogram(f.columns(10), rasterFlatSettings(), 0.0, 0.1, 10, 4);
    EXPECT_DOUBLE_EQ(r.maximumDb, 80.0);
    EXPECT_TRUE(r.complete);
    EXPECT_EQ(r.at(0, 3), 0) << "band 0 (bottom row) at the maximum";
    EXPECT_NEAR(r.at(5, 2), 128, 1) << "35 dB below: half grey";
    EXPECT_EQ(r.at(5, 1), 255) << "70 dB below: white";
}

TEST(SpectrogramRasterTest, AutoscalingNeverGoesBelowPraatsZeroDecibels) {
    RasterFixture f;
    for (int k = 0; k < 10; ++k) f.values[k] = {-20.0f, -20.0f, -20.0f, -20.0f};
    const SpectrogramRaster r =
        renderSpectrogram(f.columns(10), rasterFlatSettings(), 0.0, 0.1, 10, 4);
    EXPECT_DOUBLE_EQ(r.maximumDb, 0.0);
    EXPECT_NEAR(r.at(5, 2), std::lround(255 * 20.0 / 70.0), 1);
}

TEST(SpectrogramRasterTest, NarrowPixelsInterpolateBetweenColumnsInDecibels) {
    RasterFixture f;
    for (int k = 0; k < 10; ++k) f.values[k] = {70.0f - 10.0f * (k % 2), 0, 0, 0};
    // 1 ms pixels: between the centres of columns 2 (70 dB) and 3 (60 dB).
    const SpectrogramRaster r =
        renderSpectrogram(f.columns(10), rasterFlatSettings(), 0.02, 0.03, 10, 4);
    const double at25 = r.at(5, 3);  // Pixel centre 0.0255 s: 55 % of the way.
    EXPECT_NEAR(at25, 255 * (1 - (70 - 10 * 0.55 - 0) / 70.0), 1.5);
}

TEST(SpectrogramRasterTest, WidePixelsAverageThePowerOfTheirColumns) {
    RasterFixture f;
    for (int k = 0; k < 100; ++k) f.values[k] = {k % 2 ? 60.0f : 40.0f, 0, 0, 0};
    SpectrogramSettings s = rasterFlatSettings();
    s.autoscaling = false;
    s.maximumDb = 70.0;
    // Ten columns a pixel: the mean of 10^6 and 10^4 is 57.03 dB, not the 50 dB of the mean dB.
    SpectrogramColumns columns = f.columns(100);
    columns.firstTime = 0.005;  // Centres well inside the pixels, not on their edges.
    const SpectrogramRaster r = renderSpectrogram(columns, s, 0.0, 1.0, 10, 4);
    const double db = 10 * std::log10((1e6 + 1e4) / 2);
    EXPECT_NEAR(r.at(3, 3), 255 * (1 - db / 70.0), 1.0);
}

TEST(SpectrogramRasterTest, AboveTheLastBandAndWhereColumnsAreMissingIsWhite) {
    RasterFixture f;
    for (int k = 0; k < 5; ++k) f.values[k] = {80, 80, 80, 80};
    // Bands reach 4000 Hz; the view goes to 8000 Hz. Columns 5 … 9 are not computed yet.
    const SpectrogramRaster r =
        renderSpectrogram(f.columns(10), rasterFlatSettings(8000.0), 0.0, 0.1, 10, 8);
    EXPECT_FALSE(r.complete);
    EXPECT_EQ(r.at(1, 0), 255);
    EXPECT_EQ(r.at(1, 7), 0);
    EXPECT_EQ(r.at(8, 7), 255);
}

TEST(SpectrogramRasterTest, AnEmptySizeOrSpanGivesAnEmptyRaster) {
    RasterFixture f;
    EXPECT_EQ(renderSpectrogram(f.columns(1), rasterFlatSettings(), 0.0, 0.1, 0, 4).grey.size(),
              0u);
    EXPECT_EQ(renderSpectrogram(f.columns(1), rasterFlatSettings(), 0.1, 0.1, 4, 4).grey.size(),
              0u);
}

// The bounding box of the non-white pixels.
QRect rasterPaintedRect(const QImage& image) {
    int x0 = image.width(), y0 = image.height(), x1 = -1, y1 = -1;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x)
            if (qGray(image.pixel(x, y)) < 250) {
                x0 = std::min(x0, x);
                x1 = std::max(x1, x);
                y0 = std::min(y0, y);
                y1 = std::max(y1, y);
            }
    return x1 < 0 ? QRect() : QRect(QPoint(x0, y0), QPoint(x1, y1));
}

int rasterDots(const std::function<int(int, int)>& grey, int w, int h) {
    int n = 0;
    for (int y = 1; y < h - 1; ++y)
        for (int x = 1; x < w - 1; ++x) {
            const int v = grey(x, y);
            const int m =
                std::max({grey(x - 1, y), grey(x + 1, y), grey(x, y - 1), grey(x, y + 1)});
            n += v - m > 20;
        }
    return n;
}

TEST(SpectrogramRasterTest, TheStudiosPictureIsPraatsPaintOfTheSameSoundDotsIncluded) {
    PROSODB_REQUIRE_PRAAT(praat);
    testing::ensureQtApp();
    testing::TempDir dir;
    testing::VowelSpec v;
    v.seconds = 0.6;
    v.f0Start = 137.0;
    v.f0End = 120.0;
    v.start = {{700, 80}, {1220, 90}, {2600, 120}};
    // Noise 25 dB down: its short-time spectrum has isolated zeros, which both draw as dots.
    const std::vector<double> vowel = testing::synthVowels({v}, 16000, 25.0);
    testing::writeAudio(dir / "v.wav", std::vector<float>(vowel.begin(), vowel.end()), 16000, 1);
    const testing::WavData wav = testing::readWav(dir / "v.wav");
    const double t0 = 0.2, t1 = 0.4;
    const auto png = dir / "praat.png";
    testing::runPraatTable(praat,
                           "Read from file: " + testing::praatQuoted(dir / "v.wav") +
                               "\nTo Spectrogram: 0.005, 5000, 0.0001, 20, \"Gaussian\"\n"
                               "Erase all\nSelect outer viewport: 0, 4/3, 0, 1.3/3\n"
                               "Select inner viewport: 0, 4/3, 0, 1.3/3\n"
                               "Paint: 0.2, 0.4, 0, 5000, 100, \"yes\", 70, 6, 0, \"no\"\n"
                               "Save as 300-dpi PNG file: " +
                               testing::praatQuoted(png) + "\nwriteFileLine: out$, \"1\"",
                           dir.path());
    QImage painted(QString::fromStdString(png.string()));
    ASSERT_FALSE(painted.isNull());
    const QRect rect = rasterPaintedRect(painted);
    ASSERT_NEAR(rect.width(), 400, 4);
    ASSERT_NEAR(rect.height(), 130, 4);
    const QImage praatPicture = painted.copy(rect);

    const SpectrogramSettings settings;
    const SpectrogramGrid grid =
        spectrogramGrid(static_cast<std::int64_t>(wav.samples.size()), wav.rate, settings);
    const SpectrogramTile tile = computeSpectrogramTile(wav.samples, wav.rate, settings, grid, 0, 0,
                                                        static_cast<int>(grid.count));
    SpectrogramColumns columns;
    columns.firstTime = tile.firstTime;
    columns.step = tile.columnStep;
    columns.minColumn = 0;
    columns.maxColumn = tile.columns - 1;
    columns.bins = tile.bins;
    columns.firstHz = tile.firstHz;
    columns.binHz = tile.binHz;
    columns.column = [&tile](std::int64_t c) {
        return tile.db.data() + static_cast<std::size_t>(c) * tile.bins;
    };
    const SpectrogramRaster ours =
        renderSpectrogram(columns, settings, t0, t1, rect.width(), rect.height());

    // Block means (10 × 10 pixels) agree: the same grey scale, maximum and pre-emphasis.
    double diff = 0.0;
    int blocks = 0;
    for (int by = 0; by + 10 <= ours.height; by += 10)
        for (int bx = 0; bx + 10 <= ours.width; bx += 10) {
            double a = 0.0, b = 0.0;
            for (int y = by; y < by + 10; ++y)
                for (int x = bx; x < bx + 10; ++x) {
                    a += ours.at(x, y);
                    b += qGray(praatPicture.pixel(x, y));
                }
            diff += std::abs(a - b) / 100.0;
            ++blocks;
        }
    EXPECT_LT(diff / blocks, 8.0) << "mean grey difference of the blocks";
    // And the dots are there in both, about as many.
    const int ourDots =
        rasterDots([&](int x, int y) { return int{ours.at(x, y)}; }, ours.width, ours.height);
    const int praatDots = rasterDots([&](int x, int y) { return qGray(praatPicture.pixel(x, y)); },
                                     praatPicture.width(), praatPicture.height());
    EXPECT_GT(praatDots, 20);
    EXPECT_GT(ourDots, praatDots / 2);
    EXPECT_LT(ourDots, praatDots * 2);
}

}  // namespace
}  // namespace prosodb::studio
