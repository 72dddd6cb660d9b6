// tests/fitting/marker_measure_test.cpp: distances between markers and midpoints, missing frames,
// parsing.
#include "fitting/marker_measure.h"

#include <cmath>

#include <gtest/gtest.h>

#include "schema/error.h"

namespace prosodb::fitting {
namespace {

// Upper lip fixed, lower lip opening from 2 to 12 mm below it over 11 frames; corners 50 mm apart.
schema::MocapTake lips() {
    schema::MocapTake t;
    t.frameRate = 100;
    t.frames = 11;
    t.markerNames = {"sk:ULIP", "sk:LLIP", "sk:LC", "sk:RC"};
    for (int f = 0; f < 11; ++f) {
        t.positions.insert(t.positions.end(),
                           {0, 0, 0, 0, static_cast<float>(-2 - f), 0, -25, -3, 0, 25, -3, 0});
        t.valid.insert(t.valid.end(), {1, 1, 1, 1});
    }
    return t;
}

TEST(MarkerMeasureTest, LipApertureIsTheDistanceBetweenTheLipMarkers) {
    const auto v = computeMeasure(lips(), parseMarkerMeasure("lip_aperture=sk:ULIP,sk:LLIP"));
    ASSERT_EQ(v.size(), 11u);
    for (int f = 0; f < 11; ++f) EXPECT_NEAR(v[static_cast<std::size_t>(f)], 2.0 + f, 1e-6);
}

TEST(MarkerMeasureTest, MidpointOfSeveralMarkersIsUsedWhenJoinedWithPlus) {
    const auto v = computeMeasure(lips(), parseMarkerMeasure("x=sk:LC+sk:RC,sk:ULIP"));
    EXPECT_NEAR(v[0], 3.0, 1e-6);
}

TEST(MarkerMeasureTest, LipProtrusionIsRelativeToItsMedian) {
    const auto v = computeMeasure(lips(), parseMarkerMeasure("lip_protrusion=sk:ULIP,sk:LLIP"));
    EXPECT_NEAR(v[5], 0.0, 1e-6);
    EXPECT_NEAR(v[10], 5.0, 1e-6);
}

TEST(MarkerMeasureTest, FrameWithAMissingMarkerIsNaN) {
    schema::MocapTake t = lips();
    t.valid[3 * 4 + 1] = 0;
    const auto v = computeMeasure(t, parseMarkerMeasure("lip_aperture=sk:ULIP,sk:LLIP"));
    EXPECT_TRUE(std::isnan(v[3]));
    EXPECT_FALSE(std::isnan(v[4]));
}

TEST(MarkerMeasureTest, MalformedDefinitionAndUnknownMarkerAreRefused) {
    EXPECT_THROW(parseMarkerMeasure("lip_aperture=sk:ULIP"), schema::Error);
    EXPECT_THROW(parseMarkerMeasure("=a,b"), schema::Error);
    EXPECT_THROW(computeMeasure(lips(), parseMarkerMeasure("m=sk:ULIP,nose")), schema::Error);
}

}  // namespace
}  // namespace prosodb::fitting
