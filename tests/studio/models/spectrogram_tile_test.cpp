// tests/studio/models/spectrogram_tile_test.cpp: known answers of the spectrogram's grid and
// tiles, and the settings' ranges.
#include "app/studio/models/spectrogram_tile.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "dsp/sound.h"
#include "dsp/spectrogram.h"
#include "schema/error.h"

namespace prosodb::studio {
namespace {

std::vector<float> tileSine(double hz, double amplitude, double rate, std::size_t n) {
    std::vector<float> v(n);
    for (std::size_t i = 0; i < n; ++i)
        v[i] = static_cast<float>(
            amplitude * std::sin(2 * std::numbers::pi * hz * static_cast<double>(i) / rate));
    return v;
}

TEST(SpectrogramTileTest, TheGridIsPraatsFramesOfTheWholeSound) {
    const double rate = 16000;
    const std::vector<float> s = tileSine(440, 0.5, rate, 16123);
    const SpectrogramSettings settings;
    const SpectrogramGrid grid =
        spectrogramGrid(static_cast<std::int64_t>(s.size()), rate, settings);
    dsp::SpectrogramSettings finest;
    finest.timeStep = 0.0001;  // Raised to 0.005 / (8 √π) s.
    const dsp::Spectrogram praat =
        dsp::analyseSpectrogram(dsp::Sound(std::vector<double>(s.begin(), s.end()), rate), finest);
    EXPECT_NEAR(praat.timeStep, 0.005 / (8 * std::sqrt(std::numbers::pi)), 1e-15);
    EXPECT_EQ(grid.count, praat.frames);
    EXPECT_NEAR(grid.firstTime, praat.firstTime, 1e-12);
    EXPECT_NEAR(grid.step, praat.timeStep, 1e-15);
    // And a level-0 tile's columns are those frames, in Praat's dB/Hz.
    const SpectrogramTile tile = computeSpectrogramTile(s, rate, settings, grid, 0, 10, 3);
    for (int c = 0; c < 3; ++c)
        for (int b = 0; b < tile.bins; b += 17)
            EXPECT_NEAR(tile.at(c, b), 10 * std::log10((praat.at(10 + c, b) + 1e-30) / 4e-10),
                        1e-3);
}

TEST(SpectrogramTileTest, FullScaleSinePeaksInItsBandAtTheUnitSineLevel) {
    const double rate = 20000;
    const std::vector<float> s = tileSine(1250.0, 1.0, rate, 20000);
    const SpectrogramSettings settings;
    const SpectrogramGrid grid = spectrogramGrid(20000, rate, settings);
    const SpectrogramTile tile = computeSpectrogramTile(s, rate, settings, grid, 0, 100, 10);
    ASSERT_EQ(tile.columns, 10);
    for (int c = 0; c < tile.columns; ++c) {
        int best = 0;
        for (int b = 1; b < tile.bins; ++b) {
            if (tile.at(c, b) > tile.at(c, best)) best = b;
        }
        EXPECT_NEAR(tile.firstHz + best * tile.binHz, 1250.0, tile.binHz);
        EXPECT_NEAR(tile.at(c, best) - tile.unitSineDb, 0.0, 2.0);
        // Far from the sine there is (almost) nothing: the Gaussian window's sidelobes are low.
        EXPECT_LT(
            tile.at(c, static_cast<int>((4000 - tile.firstHz) / tile.binHz)) - tile.unitSineDb,
            -60.0f);
    }
}

TEST(SpectrogramTileTest, SixDecibelsPerHalvingOfAmplitude) {
    const double rate = 16000;
    const SpectrogramGrid grid = spectrogramGrid(8000, rate, {});
    const SpectrogramTile loud =
        computeSpectrogramTile(tileSine(500, 0.5, rate, 8000), rate, {}, grid, 0, 20, 1);
    const SpectrogramTile soft =
        computeSpectrogramTile(tileSine(500, 0.25, rate, 8000), rate, {}, grid, 0, 20, 1);
    const int bin = static_cast<int>(std::lround((500 - loud.firstHz) / loud.binHz));
    EXPECT_NEAR(loud.at(0, bin) - soft.at(0, bin), 20 * std::log10(2.0), 0.01);
}

TEST(SpectrogramTileTest, AColumnOfAHigherLevelIsTheMeanPowerOfItsFrames) {
    const double rate = 16000;
    std::vector<float> s = tileSine(800, 0.3, rate, 16000);
    for (std::size_t i = 0; i < s.size(); ++i) s[i] *= static_cast<float>(i % 700) / 700.0f;
    const SpectrogramGrid grid = spectrogramGrid(16000, rate, {});
    const SpectrogramTile fine = computeSpectrogramTile(s, rate, {}, grid, 0, 40, 4);
    const SpectrogramTile coarse = computeSpectrogramTile(s, rate, {}, grid, 2, 10, 1);
    EXPECT_NEAR(coarse.columnStep, 4 * grid.step, 1e-15);
    EXPECT_NEAR(coarse.firstTime, grid.firstTime + 41.5 * grid.step, 1e-12);
    for (int b = 0; b < fine.bins; b += 7) {
        double mean = 0.0;
        for (int c = 0; c < 4; ++c) mean += std::pow(10.0, fine.at(c, b) / 10.0) / 4;
        EXPECT_NEAR(coarse.at(0, b), 10 * std::log10(mean), 1e-3) << b;
    }
}

TEST(SpectrogramTileTest, ColumnsBeyondTheSignalAreAtPraatsFloor) {
    const SpectrogramGrid grid = spectrogramGrid(800, 8000, {});
    const SpectrogramTile tile =
        computeSpectrogramTile(tileSine(300, 1, 8000, 800), 8000, {}, grid, 0, 1000, 4);
    for (float v : tile.db) EXPECT_LT(v, -80.0f);
}

TEST(SpectrogramTileTest, SettingsOutOfRangeAreNamedWithTheirUnit) {
    SpectrogramSettings s;
    EXPECT_FALSE(s.problem());
    s.windowSeconds = 0;
    ASSERT_TRUE(s.problem());
    EXPECT_NE(s.problem()->find("window length 0 s"), std::string::npos) << *s.problem();
    s = {};
    s.dynamicRangeDb = -3;
    ASSERT_TRUE(s.problem());
    EXPECT_NE(s.problem()->find("-3 dB"), std::string::npos) << *s.problem();
    s = {};
    s.viewToHz = std::nan("");
    EXPECT_TRUE(s.problem());
}

TEST(SpectrogramTileTest, BadRatesGridsAndSettingsAreRefused) {
    const std::vector<float> s(100, 0.0f);
    const SpectrogramGrid grid = spectrogramGrid(100, 8000, {});
    EXPECT_THROW(spectrogramGrid(100, -1, {}), schema::Error);
    EXPECT_THROW(computeSpectrogramTile(s, 8000, {}, SpectrogramGrid{}, 0, 0, 1), schema::Error);
    EXPECT_THROW(computeSpectrogramTile(s, 8000, {}, grid, -1, 0, 1), schema::Error);
    SpectrogramSettings bad;
    bad.preEmphasisDb = 99;
    EXPECT_THROW(computeSpectrogramTile(s, 8000, bad, grid, 0, 0, 1), schema::Error);
}

}  // namespace
}  // namespace prosodb::studio
