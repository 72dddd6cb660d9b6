// tests/studio/models/spectrogram_tile_test.cpp: known answers of the spectrogram frames.
#include "app/studio/models/spectrogram_tile.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "schema/error.h"

namespace prosodb::studio {
namespace {

std::vector<float> sine(double hz, double amplitude, double rate, std::size_t n) {
    std::vector<float> v(n);
    for (std::size_t i = 0; i < n; ++i)
        v[i] = static_cast<float>(
            amplitude * std::sin(2 * std::numbers::pi * hz * static_cast<double>(i) / rate));
    return v;
}

TEST(SpectrogramTileTest, FullScaleSinePeaksInItsBandWithinTwoDecibelsOfZero) {
    const double rate = 20000;
    const std::vector<float> s = sine(1250.0, 1.0, rate, 20000);
    const SpectrogramTile tile =
        computeSpectrogramTile(s, rate, SpectrogramSettings{}, 0.002, 100, 10);
    ASSERT_EQ(tile.frames, 10);
    for (int f = 0; f < tile.frames; ++f) {
        int best = 0;
        for (int b = 1; b < tile.bins; ++b) {
            if (tile.at(f, b) > tile.at(f, best)) best = b;
        }
        EXPECT_NEAR(tile.firstHz + best * tile.binHz, 1250.0, tile.binHz);
        EXPECT_NEAR(tile.at(f, best), 0.0, 2.0);
        // Far from the sine there is (almost) nothing: the Gaussian window's sidelobes are low.
        EXPECT_LT(tile.at(f, static_cast<int>((4000 - tile.firstHz) / tile.binHz)), -60.0f);
    }
}

TEST(SpectrogramTileTest, SixDecibelsPerHalvingOfAmplitude) {
    const double rate = 16000;
    const SpectrogramTile loud =
        computeSpectrogramTile(sine(500, 0.5, rate, 8000), rate, {}, 0.005, 20, 1);
    const SpectrogramTile soft =
        computeSpectrogramTile(sine(500, 0.25, rate, 8000), rate, {}, 0.005, 20, 1);
    const int bin = static_cast<int>(std::lround((500 - loud.firstHz) / loud.binHz));
    EXPECT_NEAR(loud.at(0, bin) - soft.at(0, bin), 20 * std::log10(2.0), 0.01);
}

TEST(SpectrogramTileTest, FramesBeyondTheSignalAreSilent) {
    const SpectrogramTile tile =
        computeSpectrogramTile(sine(300, 1, 8000, 800), 8000, {}, 0.01, 50, 4);
    for (float v : tile.db) EXPECT_LT(v, -150.0f);
}

TEST(SpectrogramTileTest, NonPositiveStepIsRefused) {
    const std::vector<float> s(100, 0.0f);
    EXPECT_THROW(computeSpectrogramTile(s, 8000, {}, 0.0, 0, 1), schema::Error);
    EXPECT_THROW(computeSpectrogramTile(s, -1, {}, 0.01, 0, 1), schema::Error);
}

}  // namespace
}  // namespace prosodb::studio
