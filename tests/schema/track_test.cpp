// tests/schema/track_test.cpp: which tracks are F0 and what their missing frames hold.
#include "schema/track.h"

#include <cmath>

#include <gtest/gtest.h>

namespace prosodb::schema {
namespace {

Track trackNamed(const std::string& name, int columns = 1, const std::string& algorithm = "") {
    Track t;
    t.name = name;
    t.columns = columns;
    t.algorithm = algorithm;
    return t;
}

TEST(TrackTest, OneColumnF0OrPitchByNameOrAlgorithmIsAPitchTrack) {
    EXPECT_TRUE(isPitchTrack(trackNamed("F0")));
    EXPECT_TRUE(isPitchTrack(trackNamed("pitch")));
    EXPECT_TRUE(isPitchTrack(trackNamed("mine", 1, "praat-filtered-ac")));
    EXPECT_FALSE(isPitchTrack(trackNamed("f0", 2)));
    EXPECT_FALSE(isPitchTrack(trackNamed("fm", 4, "praat-burg")));
}

TEST(TrackTest, MissingFramesAreZeroForF0AndIntegerTracksAndNaNOtherwise) {
    EXPECT_EQ(missingTrackValue(trackNamed("f0")), 0.0);
    Track forest = trackNamed("fm", 4, "ssff-import");
    forest.valueType = "SHORT";
    EXPECT_EQ(missingTrackValue(forest), 0.0);
    EXPECT_TRUE(std::isnan(missingTrackValue(trackNamed("fm", 5, "praat-burg"))));
    EXPECT_TRUE(std::isnan(missingTrackValue(trackNamed("intensity"))));
}

}  // namespace
}  // namespace prosodb::schema
