// tests/dsp/dtw_test.cpp: the warp between sequences of known segments, boundaries carried
// through it, and refusals.
#include "dsp/dtw.h"

#include <random>

#include <gtest/gtest.h>

#include "schema/error.h"

namespace prosodb::dsp {
namespace {

// A sequence of "phones": each a run of one 4-dimensional vector (phone p: value p + 1 in
// dimension p % 4, 0 elsewhere) with a little noise, 10 ms frames from 5 ms.
FeatureMatrix phoneRuns(const std::vector<int>& phones,
                        const std::vector<int>& lengths,
                        unsigned seed) {
    std::mt19937 rng(seed);
    std::normal_distribution<float> noise(0.0f, 0.05f);
    FeatureMatrix m;
    m.dims = 4;
    m.step = 0.01;
    m.firstTime = 0.005;
    for (std::size_t p = 0; p < phones.size(); ++p) {
        for (int f = 0; f < lengths[p]; ++f) {
            for (int d = 0; d < 4; ++d) {
                const float v = d == phones[p] % 4 ? static_cast<float>(phones[p] + 1) : 0.0f;
                m.values.push_back(v + noise(rng));
            }
            ++m.frames;
        }
    }
    return m;
}

TEST(DtwTest, BoundariesBetweenKnownSegmentsLandWhereTheQueryHasThem) {
    const FeatureMatrix reference = phoneRuns({0, 1, 2, 3}, {10, 20, 15, 10}, 1);
    const FeatureMatrix query = phoneRuns({0, 1, 2, 3}, {15, 10, 30, 12}, 2);
    const DtwPath path = warp(reference, query);
    EXPECT_EQ(path.steps.front(), std::pair(0, 0));
    EXPECT_EQ(path.steps.back(), std::pair(reference.frames - 1, query.frames - 1));
    // Reference boundaries at 0.10, 0.30 and 0.45 s; the query's at 0.15, 0.25 and 0.55 s.
    EXPECT_NEAR(warpBoundary(path, reference, query, 0.10).time, 0.15, 0.0101);
    EXPECT_NEAR(warpBoundary(path, reference, query, 0.30).time, 0.25, 0.0101);
    EXPECT_NEAR(warpBoundary(path, reference, query, 0.45).time, 0.55, 0.0101);
}

TEST(DtwTest, AnIdenticalSequenceWarpsOntoTheDiagonalWithFullConfidence) {
    const FeatureMatrix a = phoneRuns({0, 1, 2}, {10, 10, 10}, 3);
    const DtwPath path = warp(a, a);
    ASSERT_EQ(path.steps.size(), static_cast<std::size_t>(a.frames));
    for (std::size_t s = 0; s < path.steps.size(); ++s)
        EXPECT_EQ(path.steps[s].first, path.steps[s].second);
    const WarpedBoundary b = warpBoundary(path, a, a, 0.10);
    EXPECT_NEAR(b.time, 0.10, 1e-9);
    EXPECT_NEAR(b.confidence, 1.0, 1e-9);
}

TEST(DtwTest, ABoundaryWhereTheSequencesDifferGetsLessConfidence) {
    const FeatureMatrix reference = phoneRuns({0, 1, 2}, {20, 20, 20}, 4);
    // The query lacks the middle phone: the warp must stretch one frame over it.
    const FeatureMatrix query = phoneRuns({0, 2}, {20, 20}, 5);
    const DtwPath path = warp(reference, query);
    const double sure =
        warpBoundary(warp(reference, reference), reference, reference, 0.20).confidence;
    const double unsure = warpBoundary(path, reference, query, 0.20).confidence;
    EXPECT_LT(unsure, 0.5);
    EXPECT_LT(unsure, sure);
}

TEST(DtwTest, TimesOutsideTheReferenceMapToTheQuerysEnds) {
    const FeatureMatrix reference = phoneRuns({0, 1}, {10, 10}, 6);
    const FeatureMatrix query = phoneRuns({0, 1}, {30, 30}, 7);
    const DtwPath path = warp(reference, query);
    EXPECT_NEAR(warpBoundary(path, reference, query, 0.0).time, 0.0, 1e-9);
    EXPECT_NEAR(warpBoundary(path, reference, query, 0.2).time, 0.6, 1e-9);
}

TEST(DtwTest, EmptyOrMismatchedSequencesAndBadSettingsAreRefused) {
    const FeatureMatrix a = phoneRuns({0}, {5}, 8);
    FeatureMatrix empty;
    empty.dims = 4;
    FeatureMatrix other = a;
    other.dims = 2;
    other.frames = 10;
    EXPECT_THROW(warp(a, empty), schema::Error);
    EXPECT_THROW(warp(a, other), schema::Error);
    EXPECT_THROW(warp(a, a, {0, 0.0, 3}), schema::Error);
    EXPECT_THROW(warp(a, a, {4, 1.0, 3}), schema::Error);
}

TEST(DtwTest, TheBandFollowsTheDiagonalOfTheTwoLengths) {
    const FeatureMatrix a = phoneRuns({0, 1}, {50, 50}, 9);
    const FeatureMatrix b = phoneRuns({0, 1}, {5, 5}, 10);
    const DtwPath narrow = warp(a, b, {0, 0.05, 3});
    EXPECT_NEAR(warpBoundary(narrow, a, b, 0.5).time, 0.05, 0.0101);
}

}  // namespace
}  // namespace prosodb::dsp
