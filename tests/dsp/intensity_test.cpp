// tests/dsp/intensity_test.cpp: Praat's intensity on signals whose answer is known.
#include "dsp/intensity.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "schema/error.h"

namespace prosodb::dsp {
namespace {

Sound sineSound(double hz, double amplitude, double rate, double seconds, double dc = 0.0) {
    std::vector<double> x(static_cast<std::size_t>(std::lround(seconds * rate)));
    for (std::size_t i = 0; i < x.size(); ++i)
        x[i] = dc + amplitude * std::sin(2 * std::numbers::pi * hz * static_cast<double>(i) / rate);
    return Sound(std::move(x), rate);
}

double expectedDb(double amplitude) {
    return 10.0 * std::log10(amplitude * amplitude / 2.0 / 4.0e-10);
}

TEST(IntensityTest, SineOfKnownAmplitudeGivesItsIntensityWithinAHundredthOfADecibel) {
    for (double rate : {16000.0, 44100.0}) {
        const IntensityTrack track = analyseIntensity(sineSound(1000.0, 0.3, rate, 1.0), {});
        ASSERT_GT(track.frames(), 100);
        for (double db : track.db) EXPECT_NEAR(db, expectedDb(0.3), 0.01) << rate;
    }
}

TEST(IntensityTest, SubtractingTheMeanRemovesADcOffset) {
    const IntensityTrack track = analyseIntensity(sineSound(1000.0, 0.3, 16000, 1.0, 0.2), {});
    for (double db : track.db) EXPECT_NEAR(db, expectedDb(0.3), 0.01);
}

TEST(IntensityTest, KeepingTheMeanCountsTheDcOffset) {
    IntensitySettings settings;
    settings.subtractMean = false;
    const IntensityTrack track =
        analyseIntensity(sineSound(1000.0, 0.3, 16000, 1.0, 0.2), settings);
    const double expected = 10.0 * std::log10((0.3 * 0.3 / 2.0 + 0.2 * 0.2) / 4.0e-10);
    for (double db : track.db) EXPECT_NEAR(db, expected, 0.01);
}

TEST(IntensityTest, FramesArePlacedAsPraatPlacesThem) {
    // 1 s at 16 kHz, 100 Hz: a 64 ms window every 8 ms gives floor((1 - 0.064) / 0.008) + 1
    // frames; in doubles the quotient is just below 117, so 117 frames (as Praat has), centred:
    // the first at 0.5 - 117 * 0.004 + 0.004 = 0.036 s.
    const IntensityTrack track = analyseIntensity(sineSound(1000.0, 0.3, 16000, 1.0), {});
    EXPECT_EQ(track.frames(), 117);
    EXPECT_NEAR(track.firstTime, 0.036, 1e-12);
    EXPECT_DOUBLE_EQ(track.timeStep, 0.008);
}

TEST(IntensityTest, DigitalSilenceGivesMinus300Decibels) {
    const IntensityTrack track =
        analyseIntensity(Sound(std::vector<double>(16000, 0.0), 16000), {});
    for (double db : track.db) EXPECT_EQ(db, -300.0);
}

TEST(IntensityTest, StereoPoolsTheEnergyOfBothChannels) {
    std::vector<float> interleaved(32000);
    for (std::size_t i = 0; i < 16000; ++i) {
        const double v =
            0.3 * std::sin(2 * std::numbers::pi * 1000.0 * static_cast<double>(i) / 16000.0);
        interleaved[2 * i] = static_cast<float>(v);
        interleaved[2 * i + 1] = static_cast<float>(v);
    }
    const IntensityTrack track = analyseIntensity(Sound(interleaved, 2, 16000), {});
    for (double db : track.db) EXPECT_NEAR(db, expectedDb(0.3), 0.01);
}

TEST(IntensityTest, SoundShorterThanTheWindowIsRejected) {
    EXPECT_THROW(analyseIntensity(sineSound(1000.0, 0.3, 16000, 0.05), {}), schema::Error);
}

TEST(IntensityTest, NonPositiveMinimumPitchIsRejected) {
    IntensitySettings settings;
    settings.minimumPitch = 0.0;
    EXPECT_THROW(analyseIntensity(sineSound(1000.0, 0.3, 16000, 1.0), settings), schema::Error);
}

}  // namespace
}  // namespace prosodb::dsp
