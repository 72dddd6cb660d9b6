// tests/schema/time_test.cpp: emuR's sample-to-time convention.
#include "schema/time.h"

#include <gtest/gtest.h>

namespace prosodb::schema {
namespace {

TEST(TimeTest, SegmentStartIsHalfASampleBeforeItsFirstSample) {
    EXPECT_DOUBLE_EQ(segmentStartSeconds(8534, 20000), (8534 - 0.5) / 20000);
}

TEST(TimeTest, SegmentAtSampleZeroStartsAtZero) {
    EXPECT_DOUBLE_EQ(segmentStartSeconds(0, 20000), 0.0);
}

TEST(TimeTest, SegmentEndIsHalfASampleAfterStartPlusDuration) {
    EXPECT_DOUBLE_EQ(segmentEndSeconds(3749, 1389, 20000), (3749 + 1389 + 0.5) / 20000);
}

TEST(TimeTest, EventIsAtItsSample) {
    EXPECT_DOUBLE_EQ(eventSeconds(8382, 20000), 0.4191);
}

TEST(TimeTest, SecondsRoundToTheNearestSampleAndNeverBelowZero) {
    EXPECT_EQ(secondsToSample(0.41912, 20000), 8382);
    EXPECT_EQ(secondsToSample(-1.0, 20000), 0);
}

}  // namespace
}  // namespace prosodb::schema
