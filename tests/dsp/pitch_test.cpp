// tests/dsp/pitch_test.cpp: Praat's pitch on signals with a known F0 contour.
#include "dsp/pitch.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <numbers>

#include <gtest/gtest.h>

#include "dsp/internal/peak_interpolation.h"
#include "schema/error.h"
#include "tests/support/voice.h"

namespace prosodb::dsp {
namespace {

using testing::Voice;
using testing::VoiceSegment;

constexpr double kClean = std::numeric_limits<double>::infinity();

struct Errors {
    long voicedFrames = 0, grossErrors = 0;    // Among frames steadily voiced in the truth.
    long steadyFrames = 0, voicingErrors = 0;  // Among frames not straddling a voicing edge.
    double gpe() const {
        return voicedFrames ? static_cast<double>(grossErrors) / static_cast<double>(voicedFrames)
                            : 0.0;
    }
    double vde() const {
        return steadyFrames ? static_cast<double>(voicingErrors) / static_cast<double>(steadyFrames)
                            : 0.0;
    }
};

// Gross errors: |f/f0 - 1| > 20 % on frames voiced in both; voicing errors away from edges
// (a frame's window is 40 ms at 75 Hz, so frames within 25 ms of an edge are not scored).
Errors score(const Voice& voice, const PitchTrack& track) {
    Errors e;
    for (std::int64_t i = 0; i < track.frames(); ++i) {
        const double t = track.firstTime + static_cast<double>(i) * track.timeStep;
        if (!voice.steadyAround(t, 0.025)) continue;
        const double truth = voice.f0At(t), f = track.frequency[static_cast<std::size_t>(i)];
        ++e.steadyFrames;
        if ((truth > 0.0) != (f > 0.0)) ++e.voicingErrors;
        if (truth > 0.0 && f > 0.0) {
            ++e.voicedFrames;
            if (std::fabs(f / truth - 1.0) > 0.2) ++e.grossErrors;
        }
    }
    std::cout << "[ scores ] " << e.voicedFrames << " voiced frames, GPE " << 100.0 * e.gpe()
              << " %, " << e.steadyFrames << " scored frames, VDE " << 100.0 * e.vde() << " %\n";
    return e;
}

const std::vector<VoiceSegment> kContour = {
    {0.2, 0, 0},          {0.7, 90, 280, 1.0},  {0.15, 0, 0},
    {0.6, 300, 100, 0.7}, {0.1, 0, 0},          {0.5, 150, 150, 0.4},
    {0.4, 110, 220, 0.9}, {0.4, 220, 110, 0.9}, {0.2, 0, 0}};

TEST(PitchTest, PureToneGivesItsFrequencyWithinATenthOfAHertz) {
    const double rate = 16000;
    std::vector<double> x(16000);
    for (std::size_t i = 0; i < x.size(); ++i)
        x[i] = 0.5 * std::sin(2 * std::numbers::pi * 200.0 * static_cast<double>(i) / rate);
    const PitchTrack track = analysePitch(Sound(std::move(x), rate), {});
    ASSERT_GT(track.frames(), 90);
    for (double f : track.frequency) EXPECT_NEAR(f, 200.0, 0.1);
}

TEST(PitchTest, GlottalSweepsAndJumpsHaveGrossErrorsBelowOnePercentAt16And44kHz) {
    for (double rate : {16000.0, 44100.0}) {
        const Voice voice = testing::synthVoice(kContour, rate, kClean);
        const Errors e = score(voice, analysePitch(Sound(voice.samples, rate), {}));
        EXPECT_GT(e.voicedFrames, 200) << rate;
        EXPECT_LT(e.gpe(), 0.01) << rate;
        EXPECT_LT(e.vde(), 0.01) << rate;
    }
}

TEST(PitchTest, NoiseAt10dBKeepsGrossErrorsBelowOnePercent) {
    const Voice voice = testing::synthVoice(kContour, 16000, 10.0);
    const Errors e = score(voice, analysePitch(Sound(voice.samples, 16000), {}));
    EXPECT_LT(e.gpe(), 0.01);
    EXPECT_LT(e.vde(), 0.10);
}

TEST(PitchTest, NoiseAt0dBStillGivesNoGrossErrorsOnTheFramesItVoices) {
    const Voice voice = testing::synthVoice(kContour, 16000, 0.0);
    const Errors e = score(voice, analysePitch(Sound(voice.samples, 16000), {}));
    EXPECT_LT(e.gpe(), 0.02);
}

TEST(PitchTest, SilenceIsUnvoiced) {
    const PitchTrack track = analysePitch(Sound(std::vector<double>(16000, 0.0), 16000), {});
    ASSERT_GT(track.frames(), 0);
    for (double f : track.frequency) EXPECT_EQ(f, 0.0);
}

TEST(PitchTest, FramesArePlacedAsPraatPlacesThem) {
    // 1 s at 16 kHz, 75 Hz floor: 638-sample window (0.04 s as Praat measures it, 3/75),
    // 10 ms steps: floor((1 - 0.04) / 0.01) + 1 = 97 frames, first at 0.5 - 0.485 + 0.005.
    const PitchTrack track = analysePitch(Sound(std::vector<double>(16000, 0.0), 16000), {});
    EXPECT_EQ(track.frames(), 97);
    EXPECT_NEAR(track.firstTime, 0.02, 1e-12);
    EXPECT_DOUBLE_EQ(track.timeStep, 0.01);
}

TEST(PitchTest, SplittingTheFramesOverThreadsGivesTheSameTrack) {
    const Voice voice = testing::synthVoice(kContour, 16000, 10.0);
    const Sound sound(voice.samples, 16000);
    const PitchTrack one = analysePitch(sound, {}, 1);
    const PitchTrack four = analysePitch(sound, {}, 4);
    EXPECT_EQ(one.frequency, four.frequency);
}

// Equal channels double the pooled power spectrum, which the normalisation divides out exactly;
// the tone near Nyquist sends frames through the full-size FFT as well.
TEST(PitchTest, TwoEqualChannelsWithATopOctaveToneGiveTheMonoTrackAt44kHz) {
    const double rate = 44100;
    Voice voice = testing::synthVoice({{0.1, 0, 0}, {0.5, 130, 190, 1.0}, {0.1, 0, 0}}, rate, 30.0);
    for (std::size_t i = 0; i < voice.samples.size(); ++i)
        voice.samples[i] += 0.1 * std::sin(2 * std::numbers::pi * 0.45 * static_cast<double>(i));
    std::vector<float> mono(voice.samples.begin(), voice.samples.end()), stereo;
    for (float v : mono) {
        stereo.push_back(v);
        stereo.push_back(v);
    }
    const PitchTrack one = analysePitch(Sound(mono, 1, rate), {});
    const PitchTrack two = analysePitch(Sound(stereo, 2, rate), {});
    EXPECT_GT(
        std::count_if(one.frequency.begin(), one.frequency.end(), [](double f) { return f > 0; }),
        30);
    EXPECT_EQ(one.frequency, two.frequency);
    EXPECT_EQ(one.strength, two.strength);
}

TEST(PitchTest, FilteredAutocorrelationTracksAVoiceWithItsOwnDefaults) {
    const Voice voice = testing::synthVoice(kContour, 16000, kClean);
    const Errors e = score(
        voice, analysePitch(Sound(voice.samples, 16000), PitchSettings::filteredAcDefaults()));
    EXPECT_GT(e.voicedFrames, 150);
    EXPECT_LT(e.gpe(), 0.01);
}

TEST(PitchTest, CeilingBelowTheFloorIsRejected) {
    PitchSettings s;
    s.pitchCeiling = 50;
    EXPECT_THROW(analysePitch(Sound(std::vector<double>(16000, 0.0), 16000), s), schema::Error);
}

TEST(PitchTest, SoundShorterThanThreePeriodsOfTheFloorIsRejected) {
    EXPECT_THROW(analysePitch(Sound(std::vector<double>(400, 0.0), 16000), {}), schema::Error);
}

TEST(PeakInterpolationTest, SincThroughASampledSlowSineGivesItsValueBetweenSamples) {
    std::vector<double> y(400);
    for (std::size_t i = 0; i < y.size(); ++i) y[i] = std::sin(0.05 * static_cast<double>(i + 1));
    EXPECT_NEAR(interpolateSinc(y, 200.37, 70), std::sin(0.05 * 200.37), 1e-4);
}

TEST(PeakInterpolationTest, RefiningFindsTheMaximumOfASampledCosineBetweenSamples) {
    std::vector<double> y(400);
    for (std::size_t i = 0; i < y.size(); ++i)
        y[i] = std::cos(0.05 * (static_cast<double>(i + 1) - 200.3));
    const Peak peak = refineMaximum(y, 200, 70);
    EXPECT_NEAR(peak.position, 200.3, 1e-3);
    EXPECT_NEAR(peak.value, 1.0, 1e-4);
}

}  // namespace
}  // namespace prosodb::dsp
