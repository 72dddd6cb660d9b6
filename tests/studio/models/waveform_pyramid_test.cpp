// tests/studio/models/waveform_pyramid_test.cpp: the min/max pyramid against brute force.
#include "app/studio/models/waveform_pyramid.h"

#include <algorithm>
#include <random>

#include <gtest/gtest.h>

namespace prosodb::studio {
namespace {

std::vector<float> noise(std::size_t n, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    std::vector<float> v(n);
    for (float& x : v) x = u(rng);
    return v;
}

TEST(WaveformPyramidTest, RangeEqualsBruteForceOnRandomSpans) {
    const std::vector<float> signal = noise(100003, 7);
    const WaveformPyramid pyramid(signal);
    std::mt19937 rng(11);
    std::uniform_int_distribution<std::int64_t> at(0, static_cast<std::int64_t>(signal.size()));
    for (int i = 0; i < 500; ++i) {
        std::int64_t a = at(rng);
        std::int64_t b = at(rng);
        if (a > b) std::swap(a, b);
        if (a == b) continue;
        const auto [lo, hi] = std::minmax_element(signal.begin() + a, signal.begin() + b);
        const MinMax r = pyramid.range(a, b);
        ASSERT_EQ(r.min, *lo) << a << ".." << b;
        ASSERT_EQ(r.max, *hi) << a << ".." << b;
    }
}

TEST(WaveformPyramidTest, OneSpikeShowsInExactlyOneColumnAtEveryZoom) {
    std::vector<float> signal(1 << 20, 0.0f);
    signal[654321] = 0.9f;
    const WaveformPyramid pyramid(signal);
    for (int columns : {100, 1000, 1600, 5000}) {
        const std::vector<MinMax> c =
            pyramid.columns(0, static_cast<double>(signal.size()), columns);
        ASSERT_EQ(static_cast<int>(c.size()), columns);
        const auto spikes =
            std::count_if(c.begin(), c.end(), [](const MinMax& m) { return m.max == 0.9f; });
        EXPECT_EQ(spikes, 1) << columns << " columns";
    }
}

TEST(WaveformPyramidTest, EmptyOrOutsideSpansGiveZero) {
    const WaveformPyramid pyramid(noise(1000, 3));
    const MinMax outside = pyramid.range(2000, 3000);
    EXPECT_EQ(outside.min, 0.0f);
    EXPECT_EQ(outside.max, 0.0f);
    EXPECT_TRUE(pyramid.columns(0, 1000, 0).empty());
    EXPECT_EQ(WaveformPyramid().levels(), 0);
}

}  // namespace
}  // namespace prosodb::studio
