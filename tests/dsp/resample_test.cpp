// tests/dsp/resample_test.cpp: resampling on known answers, and sample for sample against
// Debian's praat ("Resample...", precision 50 unless stated): the same number of samples and x1,
// every sample within 1e-6 of Praat's (full scale is 1).
#include "dsp/resample.h"

#include <cmath>
#include <iostream>
#include <numbers>
#include <random>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "schema/error.h"
#include "tests/support/praat.h"
#include "tests/support/signals.h"
#include "tests/support/temp_dir.h"
#include "tests/support/voice.h"

namespace prosodb::dsp {
namespace {

std::vector<float> resampleTestNoise(double rateHz, double seconds, int channels, unsigned seed) {
    std::mt19937 rng(seed);
    std::normal_distribution<double> gauss(0.0, 0.2);
    std::vector<float> out(static_cast<std::size_t>(rateHz * seconds) *
                           static_cast<std::size_t>(channels));
    for (float& v : out) v = static_cast<float>(std::clamp(gauss(rng), -0.99, 0.99));
    return out;
}

// A sweep from 100 Hz to 0.45 of the rate, which crosses any lower Nyquist frequency.
std::vector<float> resampleTestSweep(double rateHz, double seconds, int channels) {
    std::vector<float> out;
    const long n = static_cast<long>(rateHz * seconds);
    const double f1 = 100.0, f2 = 0.45 * rateHz;
    for (long i = 0; i < n; ++i) {
        const double t = static_cast<double>(i) / rateHz;
        const double phase = 2.0 * std::numbers::pi * (f1 * t + 0.5 * (f2 - f1) * t * t / seconds);
        for (int c = 0; c < channels; ++c)
            out.push_back(static_cast<float>(0.4 * std::sin(phase + c)));
    }
    return out;
}

struct ResampleCase {
    std::string name;
    std::vector<float> samples;
    int channels = 1;
    int rate = 0;
    double newRate = 0.0;
    int precision = 50;
};

void expectLikePraat(const ResampleCase& c) {
    PROSODB_REQUIRE_PRAAT(praat);
    testing::TempDir dir;
    const auto wav = dir / (c.name + ".wav");
    testing::writeAudio(wav, c.samples, c.rate, c.channels);
    const auto txt = dir / (c.name + ".txt");
    testing::runPraatTable(
        praat,
        fmt::format("Read from file: {}\nResample: {}, {}\nSave as short text "
                    "file: {}\nwriteFile: out$, \"0\"\n",
                    testing::praatQuoted(wav), c.newRate, c.precision, testing::praatQuoted(txt)),
        dir.path());
    const auto theirs = testing::readPraatShortTextSound(txt);
    const auto data = testing::readWav(wav);
    const Sound ours =
        resample(Sound(data.samples, data.channels, data.rate), c.newRate, c.precision);
    ASSERT_EQ(ours.frames(), theirs.nx) << c.name;
    ASSERT_EQ(ours.channels(), theirs.channels) << c.name;
    EXPECT_NEAR(ours.firstSampleTime(), theirs.x1, 1e-15) << c.name;
    EXPECT_NEAR(ours.samplePeriod(), theirs.dx, 1e-18) << c.name;
    EXPECT_EQ(ours.endTime(), theirs.xmax) << c.name;
    double worst = 0.0;
    for (int ch = 0; ch < ours.channels(); ++ch) {
        const auto row = ours.channel(ch);
        for (long i = 0; i < theirs.nx; ++i)
            worst = std::max(
                worst, std::fabs(row[static_cast<std::size_t>(i)] -
                                 theirs.samples[static_cast<std::size_t>(ch * theirs.nx + i)]));
    }
    std::cout << c.name << ": max |ours - Praat's| = " << worst << "\n";
    EXPECT_LT(worst, 1e-6) << c.name;
}

TEST(ResampleTest, speechLikeVoiceDownToElevenKilohertzMatchesPraat) {
    const auto voice =
        testing::synthVoice({{0.3, 120, 180}, {0.1, 0, 0}, {0.4, 200, 90, 0.5}}, 16000, 25.0, 7);
    expectLikePraat({"voice16k", std::vector<float>(voice.samples.begin(), voice.samples.end()), 1,
                     16000, 11000.0});
}

TEST(ResampleTest, noiseFromFortyFourKilohertzMatchesPraat) {
    expectLikePraat({"noise44k", resampleTestNoise(44100, 0.7, 1, 3), 1, 44100, 11000.0});
}

TEST(ResampleTest, stereoSweepDownToTenKilohertzMatchesPraatPerChannel) {
    expectLikePraat({"sweep22k", resampleTestSweep(22050, 0.9, 2), 2, 22050, 10000.0});
}

TEST(ResampleTest, upsamplingByExactlyTwoMatchesPraat) {
    expectLikePraat({"noise8k", resampleTestNoise(8000, 0.61, 1, 5), 1, 8000, 16000.0});
}

TEST(ResampleTest, upsamplingByAnOddRatioMatchesPraat) {
    expectLikePraat({"sweep8k", resampleTestSweep(8000, 0.5, 1), 1, 8000, 11025.0});
}

TEST(ResampleTest, aRateThatIsNotAnIntegerMatchesPraat) {
    expectLikePraat({"fractional", resampleTestSweep(16000, 0.4, 1), 1, 16000, 10999.37});
}

TEST(ResampleTest, precisionOneInterpolatesLinearlyAsPraatDoes) {
    expectLikePraat({"linear", resampleTestNoise(16000, 0.3, 1, 9), 1, 16000, 11000.0, 1});
}

TEST(ResampleTest, aSineBelowTheNewNyquistKeepsItsShape) {
    const double rate = 16000.0, hz = 440.0;
    const auto samples = testing::sine(hz, rate, 16000, 1, 0.5);
    const Sound out = resample(Sound(samples, 1, rate), 11000.0);
    ASSERT_EQ(out.frames(), 11000);
    EXPECT_DOUBLE_EQ(out.rateHz(), 11000.0);
    double worst = 0.0;
    // Away from the ends, where the FFT's zero padding and the clipped sinc both bite.
    for (long i = 500; i < 10500; ++i) {
        const double t = out.firstSampleTime() + static_cast<double>(i) / 11000.0;
        // The input's sample k sits at (k + 0.5) / rate but holds sin(2 pi hz k / rate).
        const double expected = 0.5 * std::sin(2.0 * std::numbers::pi * hz * (t - 0.5 / rate));
        worst = std::max(worst, std::fabs(out.channel(0)[static_cast<std::size_t>(i)] - expected));
    }
    EXPECT_LT(worst, 2e-4);  // 16-bit-like float input and the sinc's ripple.
}

TEST(ResampleTest, aToneAboveTheNewNyquistIsRemoved) {
    const auto samples = testing::sine(7000.0, 16000.0, 16000, 1, 0.5);
    const Sound out = resample(Sound(samples, 1, 16000.0), 11000.0);
    double peak = 0.0;
    for (long i = 500; i < 10500; ++i)
        peak = std::max(peak, std::fabs(out.channel(0)[static_cast<std::size_t>(i)]));
    EXPECT_LT(peak, 1e-3);
}

TEST(ResampleTest, theSameRateGivesACopy) {
    const auto samples = testing::sine(300.0, 8000.0, 800);
    const Sound in(samples, 1, 8000.0);
    const Sound out = resample(in, 8000.0);
    ASSERT_EQ(out.frames(), in.frames());
    for (long i = 0; i < 800; ++i)
        EXPECT_EQ(out.channel(0)[static_cast<std::size_t>(i)],
                  in.channel(0)[static_cast<std::size_t>(i)]);
}

TEST(ResampleTest, aRateThatIsNotPositiveIsAnError) {
    const Sound in(testing::sine(300.0, 8000.0, 800), 1, 8000.0);
    EXPECT_THROW(resample(in, 0.0), schema::Error);
    EXPECT_THROW(resample(in, -1.0), schema::Error);
    EXPECT_THROW(resample(in, std::nan("")), schema::Error);
}

TEST(ResampleTest, aRateLeavingNoSampleIsAnError) {
    const Sound in(testing::sine(300.0, 8000.0, 4), 1, 8000.0);
    EXPECT_THROW(resample(in, 100.0), schema::Error);
}

}  // namespace
}  // namespace prosodb::dsp
