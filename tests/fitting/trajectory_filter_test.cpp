// tests/fitting/trajectory_filter_test.cpp: spline gap filling and the zero-phase Butterworth
// low-pass.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "fitting/gap_filling.h"
#include "fitting/lowpass_filter.h"
#include "schema/error.h"

namespace prosodb::fitting {
namespace {

// One marker moving on a slow 1 Hz circle at 120 Hz.
schema::MocapTake circle(long frames) {
    schema::MocapTake t;
    t.frameRate = 120.0;
    t.frames = frames;
    t.markerNames = {"m"};
    t.valid.assign(static_cast<std::size_t>(frames), 1);
    for (long f = 0; f < frames; ++f) {
        const double a = 2 * std::numbers::pi * f / 120.0;
        t.positions.insert(t.positions.end(), {static_cast<float>(10 * std::cos(a)),
                                               static_cast<float>(10 * std::sin(a)), 1.0f});
    }
    return t;
}

TEST(GapFillingTest, ShortGapIsFilledCloseToTheTruePath) {
    const schema::MocapTake truth = circle(240);
    schema::MocapTake t = truth;
    for (std::size_t f = 100; f < 108; ++f) t.valid[f] = 0;
    EXPECT_EQ(fillGaps(t, 10), 8);
    for (std::size_t f = 100; f < 108; ++f) {
        EXPECT_EQ(t.valid[f], 1);
        for (std::size_t k = 0; k < 3; ++k)
            EXPECT_NEAR(t.positions[f * 3 + k], truth.positions[f * 3 + k], 0.01) << f;
    }
}

TEST(GapFillingTest, GapLongerThanTheLimitStaysMissing) {
    schema::MocapTake t = circle(240);
    for (std::size_t f = 100; f < 130; ++f) t.valid[f] = 0;
    EXPECT_EQ(fillGaps(t, 10), 0);
    EXPECT_EQ(t.valid[115], 0);
}

TEST(GapFillingTest, GapAtTheStartHasNothingToInterpolateFrom) {
    schema::MocapTake t = circle(240);
    for (std::size_t f = 0; f < 3; ++f) t.valid[f] = 0;
    EXPECT_EQ(fillGaps(t, 10), 0);
}

TEST(LowpassTest, ToneWellBelowTheCutoffPassesUnchangedInPhase) {
    const ButterworthLowpass filter(20.0, 120.0, 4);
    std::vector<double> x(1200);
    for (std::size_t i = 0; i < x.size(); ++i)
        x[i] = std::sin(2 * std::numbers::pi * 2.0 * static_cast<double>(i) / 120.0);
    std::vector<double> y = x;
    filter.filtfilt(y);
    for (std::size_t i = 0; i < x.size(); ++i) EXPECT_NEAR(y[i], x[i], 2e-3) << i;
}

TEST(LowpassTest, ToneAboveTheCutoffIsAttenuatedByTheButterworthGain) {
    const ButterworthLowpass filter(10.0, 120.0, 4);
    const double hz = 20.0;
    const double gain = filter.zeroPhaseGain(hz);
    EXPECT_LT(gain, 0.01);
    std::vector<double> x(2400);
    for (std::size_t i = 0; i < x.size(); ++i)
        x[i] = std::sin(2 * std::numbers::pi * hz * static_cast<double>(i) / 120.0);
    std::vector<double> y = x;
    filter.filtfilt(y);
    for (std::size_t i = 600; i < 1800; ++i) EXPECT_NEAR(y[i], gain * x[i], 1e-4) << i;
}

TEST(LowpassTest, CutoffAtOrAboveNyquistIsRefused) {
    EXPECT_THROW(ButterworthLowpass(60.0, 120.0), schema::Error);
    EXPECT_THROW(ButterworthLowpass(10.0, 120.0, 3), schema::Error);
}

TEST(LowpassTest, TakeFilteringLeavesMissingSamplesMissing) {
    schema::MocapTake t = circle(240);
    for (std::size_t f = 50; f < 60; ++f) {
        t.valid[f] = 0;
        t.positions[f * 3] = 0;
    }
    lowpassTake(t, 20.0);
    EXPECT_EQ(t.valid[55], 0);
    EXPECT_EQ(t.positions[55 * 3], 0.0f);
    EXPECT_NEAR(t.positions[120 * 3], 10 * std::cos(2 * std::numbers::pi), 0.01);
}

}  // namespace
}  // namespace prosodb::fitting
