// tests/dsp/formant_test.cpp: Burg formants on known answers (synthetic vowels whose resonators
// are known), Praat's frame placement, edge cases and errors.
#include "dsp/formant.h"

#include <cmath>

#include <gtest/gtest.h>

#include "schema/error.h"
#include "tests/support/vowel_synth.h"

namespace prosodb::dsp {
namespace {

Sound vowelSound(const std::vector<testing::FormantSpec>& formants,
                 double rate = 16000.0,
                 double snrDb = 40.0,
                 double seconds = 0.5) {
    return Sound(testing::synthVowels({{seconds, 120, 110, formants, {}}}, rate, snrDb, 3), rate);
}

// The median over the frames of formant k, which steadies it against the frames at the ends.
double medianFormant(const FormantTrack& t, int k) {
    std::vector<double> v;
    for (std::int64_t f = 0; f < t.frames(); ++f)
        if (t.count(f) > k) v.push_back(t.frequency(f, k));
    if (v.empty()) return std::nan("");
    std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
    return v[v.size() / 2];
}

TEST(FormantTest, anOpenVowelComesOutNearItsResonators) {
    const std::vector<testing::FormantSpec> a = {
        {730, 80}, {1090, 90}, {2440, 120}, {3400, 200}, {4400, 250}};
    const FormantTrack t = analyseFormants(vowelSound(a), {});
    ASSERT_GT(t.frames(), 50);
    // LPC on a 120 Hz voice is pulled by the harmonics: within 5 % of each resonance.
    EXPECT_NEAR(medianFormant(t, 0), 730, 0.05 * 730);
    EXPECT_NEAR(medianFormant(t, 1), 1090, 0.05 * 1090);
    EXPECT_NEAR(medianFormant(t, 2), 2440, 0.05 * 2440);
}

TEST(FormantTest, aCloseFrontVowelComesOutNearItsResonators) {
    const std::vector<testing::FormantSpec> i = {
        {280, 60}, {2250, 90}, {2900, 150}, {3600, 200}, {4500, 250}};
    const FormantTrack t = analyseFormants(vowelSound(i, 22050.0), {});
    // A low F1 between the 2nd and 3rd harmonics is where LPC is least sure: within 15 %.
    EXPECT_NEAR(medianFormant(t, 0), 280, 0.15 * 280);
    EXPECT_NEAR(medianFormant(t, 1), 2250, 0.05 * 2250);
    EXPECT_NEAR(medianFormant(t, 2), 2900, 0.05 * 2900);
}

TEST(FormantTest, framesArePlacedAsPraatPlacesThem) {
    // 1 s at 16 kHz resamples to 11000 samples; 0.05 s windows 6.25 ms apart: 1 + (1 - 0.05)
    // / 0.00625 frames, where the quotient falls just below 152 in doubles, so 152 (Praat's
    // count too), centred in the sound.
    const FormantTrack t = analyseFormants(vowelSound({{500, 80}}, 16000.0, 40.0, 1.0), {});
    EXPECT_EQ(t.frames(), 152);
    EXPECT_DOUBLE_EQ(t.timeStep, 0.00625);
    EXPECT_NEAR(t.time(0) + t.time(t.frames() - 1), 1.0, 1e-12);
    EXPECT_EQ(t.maxFormants, 5);
}

TEST(FormantTest, everyFormantLiesWithinTheSafetyMarginsAndFramesAreSorted) {
    const FormantTrack t = analyseFormants(
        vowelSound({{600, 80}, {1200, 90}, {2500, 120}}, 16000.0, 10.0), {0, 5, 5000, 0.025, 50});
    for (std::int64_t f = 0; f < t.frames(); ++f)
        for (int k = 0; k < t.count(f); ++k) {
            EXPECT_GE(t.frequency(f, k), 50.0);
            EXPECT_LE(t.frequency(f, k), 4950.0);
            EXPECT_GT(t.bandwidth(f, k), 0.0);
            if (k > 0) {
                EXPECT_GT(t.frequency(f, k), t.frequency(f, k - 1));
            }
        }
}

TEST(FormantTest, aFractionalNumberOfFormantsGivesAnOddOrderAndOneMoreColumn) {
    FormantSettings s;
    s.maxFormants = 5.5;
    EXPECT_EQ(s.order(), 11);
    const FormantTrack t = analyseFormants(vowelSound({{500, 80}, {1500, 90}}), s);
    EXPECT_EQ(t.maxFormants, 6);
    EXPECT_TRUE(std::isnan(t.frequency(0, 5)) || t.count(0) == 6);
}

TEST(FormantTest, silenceHasNoFormantsAndZeroIntensity) {
    const FormantTrack t = analyseFormants(Sound(std::vector<double>(8000, 0.0), 16000.0), {});
    ASSERT_GT(t.frames(), 0);
    for (std::int64_t f = 0; f < t.frames(); ++f) {
        EXPECT_EQ(t.count(f), 0);
        EXPECT_EQ(t.intensity[static_cast<std::size_t>(f)], 0.0);
        EXPECT_TRUE(std::isnan(t.frequency(f, 0)));
    }
}

TEST(FormantTest, aSoundShorterThanTheWindowGivesOneFrameAsInPraat) {
    const FormantTrack t = analyseFormants(vowelSound({{500, 80}}, 16000.0, 40.0, 0.03), {});
    ASSERT_EQ(t.frames(), 1);
    EXPECT_NEAR(t.time(0), 0.015, 1e-4);
}

TEST(FormantTest, threadsDoNotChangeTheResult) {
    const Sound sound = vowelSound({{650, 80}, {1100, 90}, {2400, 120}}, 16000.0, 20.0, 1.5);
    const FormantTrack one = analyseFormants(sound, {}, 1);
    const FormantTrack three = analyseFormants(sound, {}, 3);
    ASSERT_EQ(one.frames(), three.frames());
    EXPECT_EQ(one.counts, three.counts);
    for (std::size_t i = 0; i < one.frequencies.size(); ++i) {
        if (std::isnan(one.frequencies[i])) {
            EXPECT_TRUE(std::isnan(three.frequencies[i]));
            continue;
        }
        EXPECT_EQ(one.frequencies[i], three.frequencies[i]);
        EXPECT_EQ(one.bandwidths[i], three.bandwidths[i]);
    }
}

TEST(FormantTest, stereoIsAnalysedAsTheMeanOfItsChannels) {
    const Sound mono = vowelSound({{700, 80}, {1200, 90}});
    std::vector<float> interleaved;
    for (double v : mono.channel(0)) {
        interleaved.push_back(static_cast<float>(v));
        interleaved.push_back(static_cast<float>(v));
    }
    const FormantTrack a = analyseFormants(Sound(interleaved, 2, 16000.0), {});
    std::vector<double> rounded;
    for (std::size_t i = 0; i < interleaved.size(); i += 2) rounded.push_back(interleaved[i]);
    const FormantTrack b = analyseFormants(Sound(rounded, 16000.0), {});
    ASSERT_EQ(a.frames(), b.frames());
    for (std::int64_t f = 0; f < a.frames(); ++f)
        if (a.count(f) > 0 && b.count(f) > 0) {
            EXPECT_NEAR(a.frequency(f, 0), b.frequency(f, 0), 1e-6);
        }
}

TEST(FormantTest, badSettingsAreErrors) {
    const Sound sound = vowelSound({{500, 80}});
    auto bad = [&](auto change) {
        FormantSettings s;
        change(s);
        EXPECT_THROW(s.validate(), schema::Error);
        EXPECT_THROW(analyseFormants(sound, s), schema::Error);
    };
    bad([](FormantSettings& s) { s.timeStep = -0.01; });
    bad([](FormantSettings& s) { s.maxFormants = 0.0; });
    bad([](FormantSettings& s) { s.maxFormants = 0.2; });  // order round(0.4) = 0
    bad([](FormantSettings& s) { s.maxFormants = 60.0; });
    bad([](FormantSettings& s) { s.ceiling = 0.0; });
    bad([](FormantSettings& s) { s.ceiling = std::nan(""); });
    bad([](FormantSettings& s) { s.windowLength = 0.0; });
    bad([](FormantSettings& s) { s.preEmphasisFrom = -50.0; });
}

TEST(FormantTest, aWindowOfFewerSamplesThanTheOrderIsAnError) {
    FormantSettings s;
    s.windowLength = 0.0004;  // 0.8 ms at 11 kHz: 8 samples for order 10
    try {
        analyseFormants(vowelSound({{500, 80}}), s);
        FAIL() << "no error";
    } catch (const schema::Error& e) {
        EXPECT_NE(std::string(e.what()).find("window too short"), std::string::npos) << e.what();
    }
}

TEST(FormantTest, anEmptySoundIsAnError) {
    EXPECT_THROW(analyseFormants(Sound(std::vector<double>{}, 16000.0), {}), schema::Error);
}

TEST(FormantTest, settingsJsonNamesPraatsParameters) {
    const std::string json = FormantSettings{}.toJson();
    EXPECT_NE(json.find("\"formant_ceiling\":5500"), std::string::npos) << json;
    EXPECT_NE(json.find("\"max_number_of_formants\":5"), std::string::npos) << json;
    EXPECT_NE(json.find("\"method\":\"burg\""), std::string::npos) << json;
}

}  // namespace
}  // namespace prosodb::dsp
