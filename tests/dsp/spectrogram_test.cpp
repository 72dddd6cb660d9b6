// tests/dsp/spectrogram_test.cpp: Praat's spectrogram on signals with known spectra, its frame
// and band layout, error paths, and value-by-value parity with Debian's praat.
#include "dsp/spectrogram.h"

#include <cmath>
#include <fstream>
#include <iostream>
#include <numbers>
#include <random>
#include <sstream>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "schema/error.h"
#include "tests/support/praat.h"
#include "tests/support/signals.h"
#include "tests/support/temp_dir.h"
#include "tests/support/voice.h"

namespace prosodb::dsp {
namespace {

Sound sineOfSamples(double hz, double rate, long samples, double amplitude) {
    std::vector<double> x(static_cast<std::size_t>(samples));
    for (std::size_t i = 0; i < x.size(); ++i)
        x[i] =
            amplitude * std::sin(2 * std::numbers::pi * hz * static_cast<double>(i) / rate + 0.3);
    return Sound(std::move(x), rate);
}

int loudestBand(const Spectrogram& s, std::int64_t frame) {
    int best = 0;
    for (int b = 1; b < s.bands; ++b)
        if (s.at(frame, b) > s.at(frame, best)) best = b;
    return best;
}

TEST(SpectrogramTest, DefaultLayoutAt16kHzIsPraats) {
    const SpectrogramLayout l = spectrogramLayout(16000, {});
    // Praat raises the 20 Hz step to an eighth of the Gaussian's effective bandwidth,
    // sqrt(pi) / 0.005 / 8 = 44.3 Hz, then rounds it down to whole bins of a 512-point FFT.
    EXPECT_EQ(l.windowSamples, 158);
    EXPECT_EQ(l.fftSize, 512);
    EXPECT_EQ(l.binsPerBand, 1);
    EXPECT_DOUBLE_EQ(l.frequencyStep, 31.25);
    EXPECT_DOUBLE_EQ(l.firstFrequency, 0.0);
    EXPECT_EQ(l.bands, 160);
    EXPECT_DOUBLE_EQ(l.timeStep, 0.002);
    EXPECT_DOUBLE_EQ(l.physicalWindow, 0.01);
}

TEST(SpectrogramTest, NarrowBandWindowRaisesTheTimeStepToAnEighthOfItsEffectiveWidth) {
    SpectrogramSettings s;
    s.windowLength = 0.03;
    const SpectrogramLayout l = spectrogramLayout(16000, s);
    EXPECT_NEAR(l.timeStep, 0.03 / std::sqrt(std::numbers::pi) / 8, 1e-15);
    EXPECT_EQ(l.fftSize, 1024);
    EXPECT_DOUBLE_EQ(l.frequencyStep, 15.625);
    EXPECT_EQ(l.bands, 320);
}

TEST(SpectrogramTest, WideFrequencyStepSumsSeveralBinsAndCentresTheBands) {
    SpectrogramSettings s;
    s.frequencyStep = 200;
    const SpectrogramLayout l = spectrogramLayout(16000, s);
    EXPECT_EQ(l.fftSize, 256);
    EXPECT_EQ(l.binsPerBand, 3);
    EXPECT_DOUBLE_EQ(l.frequencyStep, 187.5);
    EXPECT_DOUBLE_EQ(l.firstFrequency, 62.5);
    EXPECT_EQ(l.bands, 26);
}

TEST(SpectrogramTest, FramesAreCentredInTheSoundAsPraatPlacesThem) {
    // 8085 samples at 16 kHz: 1 + floor((0.5053125 - 0.01) / 0.002) = 248 frames, the first at
    // x1 + ((nx - 1) dx - 247 · 0.002) / 2.
    const Spectrogram s = analyseSpectrogram(sineOfSamples(440, 16000, 8085, 0.5));
    ASSERT_EQ(s.frames, 248);
    EXPECT_NEAR(s.firstTime, 0.5 / 16000 + 0.5 * (8084.0 / 16000 - 247 * 0.002), 1e-15);
    EXPECT_DOUBLE_EQ(s.timeStep, 0.002);
    const double duration = 8085.0 / 16000;
    EXPECT_NEAR(s.firstTime, duration - s.frameTime(s.frames - 1), 1e-12);
    EXPECT_EQ(s.power.size(), static_cast<std::size_t>(248 * 160));
}

TEST(SpectrogramTest, SineEnergyIsInTheBandContainingItsFrequency) {
    for (double hz : {250.0, 1000.0, 1530.0, 4321.0}) {
        const Spectrogram s = analyseSpectrogram(sineOfSamples(hz, 16000, 16000, 0.5));
        const int expected =
            static_cast<int>(std::lround((hz - s.firstFrequency) / s.frequencyStep));
        for (std::int64_t f = 0; f < s.frames; ++f)
            ASSERT_EQ(loudestBand(s, f), expected) << hz << " Hz, frame " << f;
    }
}

TEST(SpectrogramTest, GaussianMainLobeFallsOffAsTheWindowsTransformWithinATenthOfADecibel) {
    // The window exp(-48 (t / 0.01 s)^2) has the power response exp(-(df / sigma)^2) with
    // sigma = sqrt(96) / (2 pi · 0.01 s) = 155.9 Hz.
    const Spectrogram s = analyseSpectrogram(sineOfSamples(1000, 16000, 16000, 0.5));
    const double sigma = std::sqrt(96.0) / (2 * std::numbers::pi * 0.01);
    const int centre = 32;  // 1000 Hz / 31.25 Hz
    for (std::int64_t f = 0; f < s.frames; f += 37)
        for (int k = 1; k <= 8; ++k) {
            const double df = k * s.frequencyStep;
            const double expectedDb = -10 * std::log10(std::exp(1.0)) * (df / sigma) * (df / sigma);
            EXPECT_NEAR(10 * std::log10(s.at(f, centre + k) / s.at(f, centre)), expectedDb, 0.1)
                << "k " << k;
            EXPECT_NEAR(10 * std::log10(s.at(f, centre - k) / s.at(f, centre)), expectedDb, 0.1)
                << "k " << -k;
        }
}

TEST(SpectrogramTest,
     SineOfAmplitudeAPutsAQuarterOfASquaredTimesTheFftSizeIntoTheBandsWithinOnePartPerMillion) {
    // Parseval: the one-sided bins hold half of N Σ (x w)^2, and Σ (x w)^2 = A^2 Σ w^2 / 2 when
    // the window spans many periods; the values are divided by Σ w^2.
    const double amplitude = 0.3;
    const Spectrogram s = analyseSpectrogram(sineOfSamples(1000, 16000, 8000, amplitude));
    const double expected = amplitude * amplitude * 512 / 4;
    for (std::int64_t f = 0; f < s.frames; ++f) {
        double total = 0.0;
        for (int b = 0; b < s.bands; ++b) total += s.at(f, b);
        ASSERT_NEAR(total / expected, 1.0, 1e-6) << "frame " << f;
    }
}

TEST(SpectrogramTest, UnitSineAtABandCentreGivesTheAnalysersUnitSineValueWithinAMillionth) {
    for (double step : {20.0, 200.0}) {  // one FFT bin a band, and three
        SpectrogramSettings settings;
        settings.frequencyStep = step;
        SpectrogramAnalyser analyser(16000, settings);
        const SpectrogramLayout& l = analyser.layout();
        const int band = static_cast<int>(2000 / l.frequencyStep);
        const Sound sound =
            sineOfSamples(l.firstFrequency + band * l.frequencyStep, 16000, 4000, 1.0);
        std::vector<double> bands(static_cast<std::size_t>(l.bands));
        analyser.frame(sound, 0.1, bands);
        EXPECT_NEAR(bands[static_cast<std::size_t>(band)] / analyser.unitSineValue(), 1.0, 1e-6)
            << step;
    }
}

TEST(SpectrogramTest, WhiteNoiseGivesItsVariancePerBinWithinThreePercentOnAverage) {
    const double rate = 16000, sd = 0.1;
    std::mt19937 rng(7);
    std::normal_distribution<double> normal(0.0, sd);
    std::vector<double> x(2 * 16000);
    for (double& v : x) v = normal(rng);
    SpectrogramSettings settings;
    settings.maximumFrequency = 8000;
    const Spectrogram s = analyseSpectrogram(Sound(std::move(x), rate), settings);
    double sum = 0.0;
    for (double v : s.power) sum += v;
    EXPECT_NEAR(sum / static_cast<double>(s.power.size()) / (sd * sd), 1.0, 0.03);
}

TEST(SpectrogramTest, IdenticalStereoChannelsGiveTheMonoSpectrogram) {
    const Sound mono = sineOfSamples(700, 16000, 4000, 0.4);
    std::vector<float> interleaved;
    for (double v : mono.channel(0)) {
        interleaved.push_back(static_cast<float>(v));
        interleaved.push_back(static_cast<float>(v));
    }
    std::vector<double> rounded(mono.channel(0).size());
    for (std::size_t i = 0; i < rounded.size(); ++i) rounded[i] = interleaved[2 * i];
    const Spectrogram one = analyseSpectrogram(Sound(std::move(rounded), 16000));
    const Spectrogram two = analyseSpectrogram(Sound(interleaved, 2, 16000));
    ASSERT_EQ(one.power.size(), two.power.size());
    for (std::size_t i = 0; i < one.power.size(); ++i)
        ASSERT_NEAR(two.power[i], one.power[i], 1e-12 * one.power[i] + 1e-300);
}

TEST(SpectrogramTest, ThreadsGiveTheSameValues) {
    const auto voice = testing::synthVoice({{0.3, 120, 240, 1.0}, {0.2, 0, 0}}, 16000, 20.0);
    const Sound sound(voice.samples, 16000);
    const Spectrogram one = analyseSpectrogram(sound, {}, 1);
    const Spectrogram four = analyseSpectrogram(sound, {}, 4);
    EXPECT_EQ(one.power, four.power);
}

TEST(SpectrogramTest, AnalyserFrameInsideTheSoundEqualsTheWholeAnalysisAndReadsZerosBeyondIt) {
    const Sound sound = sineOfSamples(2000, 16000, 4000, 0.4);
    const Spectrogram whole = analyseSpectrogram(sound);
    SpectrogramAnalyser analyser(16000, {});
    std::vector<double> bands(static_cast<std::size_t>(whole.bands));
    std::vector<float> floats(sound.channel(0).begin(), sound.channel(0).end());
    analyser.frame(sound.channel(0), whole.frameTime(17), bands);
    for (int b = 0; b < whole.bands; ++b)
        ASSERT_EQ(bands[static_cast<std::size_t>(b)], whole.at(17, b));
    // Float samples: the same up to the float rounding of the input (about 1e-7 relative).
    analyser.frame(floats, whole.frameTime(17), bands);
    EXPECT_NEAR(bands[64] / whole.at(17, 64), 1.0, 1e-6);
    analyser.frame(sound.channel(0), sound.duration() + 0.02, bands);
    for (double v : bands) ASSERT_EQ(v, 0.0);
    // Half a window past the start: the sine is still found, with less power.
    analyser.frame(sound.channel(0), 0.0, bands);
    EXPECT_GT(bands[64], 0.0);
    EXPECT_LT(bands[64], whole.at(0, 64));
}

TEST(SpectrogramTest, BadSettingsAndShortSoundsAreRefusedWithTheirValues) {
    SpectrogramSettings s;
    s.timeStep = 0.0;
    EXPECT_THROW(analyseSpectrogram(sineOfSamples(100, 16000, 16000, 0.5), s), schema::Error);
    s = {};
    s.windowLength = 0.0001;  // 3 samples at 16 kHz
    EXPECT_THROW(spectrogramLayout(16000, s), schema::Error);
    s = {};
    s.frequencyStep = 6000;
    EXPECT_THROW(spectrogramLayout(16000, s), schema::Error);
    EXPECT_THROW(spectrogramLayout(0.0, {}), schema::Error);
    try {
        analyseSpectrogram(sineOfSamples(100, 16000, 100, 0.5));
        FAIL() << "a 6 ms sound has no 10 ms window";
    } catch (const schema::Error& e) {
        EXPECT_EQ(e.kind(), schema::ErrorKind::kInvalidArgument);
        EXPECT_NE(e.message().find("0.01 s window"), std::string::npos) << e.message();
    }
    SpectrogramAnalyser analyser(16000, {});
    std::vector<double> wrong(3);
    EXPECT_THROW(analyser.frame(sineOfSamples(100, 16000, 1000, 0.5).channel(0), 0.03, wrong),
                 schema::Error);
}

// Praat's matrix text file: "ooTextFile", "Matrix", then xmin xmax nx dx x1, ymin ymax ny dy y1,
// then nx × ny values, row (band) by row.
struct PraatMatrix {
    double x1 = 0, dx = 0, y1 = 0, dy = 0;
    long nx = 0, ny = 0;
    std::vector<double> z;  // ny × nx
};

PraatMatrix praatSpectrogram(const std::filesystem::path& praat,
                             const std::filesystem::path& wav,
                             const SpectrogramSettings& s,
                             const char* shape,
                             const testing::TempDir& dir) {
    testing::runPraatTable(
        praat,
        fmt::format("Read from file: {}\nTo Spectrogram: {}, {}, {}, {}, \"{}\"\nTo Matrix\n"
                    "Save as matrix text file: out$ + \".txt\"\nwriteFile: out$, \"\"\n",
                    testing::praatQuoted(wav), s.windowLength, s.maximumFrequency, s.timeStep,
                    s.frequencyStep, shape),
        dir.path());
    std::ifstream in(dir / "out.csv.txt");
    std::string tag, kind;
    PraatMatrix m;
    double xmin, xmax, ymin, ymax;
    in >> tag >> kind >> xmin >> xmax >> m.nx >> m.dx >> m.x1 >> ymin >> ymax >> m.ny >> m.dy >>
        m.y1;
    m.z.resize(static_cast<std::size_t>(m.nx * m.ny));
    for (double& v : m.z) in >> v;
    EXPECT_TRUE(in) << "could not read Praat's matrix of " << wav;
    return m;
}

// Values agree within 1e-9 relative, or 1e-13 of the frame's loudest band (far below it FFT
// rounding, ours and Praat's, dominates: that is 130 dB down).
void compareSpectrogram(const std::filesystem::path& praat,
                        const std::filesystem::path& wav,
                        const SpectrogramSettings& s,
                        const char* shape,
                        const testing::TempDir& dir) {
    const PraatMatrix p = praatSpectrogram(praat, wav, s, shape, dir);
    const auto data = testing::readWav(wav);
    const Spectrogram ours = analyseSpectrogram(Sound(data.samples, data.channels, data.rate), s);
    ASSERT_EQ(p.nx, ours.frames) << wav;
    ASSERT_EQ(p.ny, ours.bands) << wav;
    EXPECT_NEAR(p.x1, ours.firstTime, 1e-12);
    EXPECT_NEAR(p.dx, ours.timeStep, 1e-15);
    EXPECT_NEAR(p.y1, ours.firstFrequency, 1e-9);
    EXPECT_NEAR(p.dy, ours.frequencyStep, 1e-9);
    double worstRelative = 0.0, worstOfPeak = 0.0;
    long beyond = 0;
    for (std::int64_t f = 0; f < ours.frames; ++f) {
        double peak = 0.0;
        for (int b = 0; b < ours.bands; ++b)
            peak = std::max(peak, p.z[static_cast<std::size_t>(b * p.nx + f)]);
        for (int b = 0; b < ours.bands; ++b) {
            const double theirs = p.z[static_cast<std::size_t>(b * p.nx + f)], mine = ours.at(f, b);
            const double d = std::fabs(theirs - mine);
            if (theirs > 0) worstRelative = std::max(worstRelative, std::min(d / theirs, 1.0));
            if (peak > 0) worstOfPeak = std::max(worstOfPeak, d / peak);
            if (d > 1e-9 * theirs && d > 1e-13 * peak) ++beyond;
        }
    }
    std::cout << fmt::format(
        "[ parity ] {}: {} × {} values, worst relative {:.2e}, worst re frame peak {:.2e}, {} "
        "beyond\n",
        wav.filename().string(), ours.frames, ours.bands, worstRelative, worstOfPeak, beyond);
    EXPECT_EQ(beyond, 0) << wav;
}

TEST(SpectrogramParityTest, DefaultSpectrogramMatchesPraatOnAnAeWav) {
    PROSODB_REQUIRE_PRAAT(praat);
    PROSODB_SHARED_FILE(wav, "emu-ae/ae_emuDB/0000_ses/msajc003_bndl/msajc003.wav");
    testing::TempDir dir;
    compareSpectrogram(praat, wav, {}, "Gaussian", dir);
}

TEST(SpectrogramParityTest, HanningSpectrogramWithWideBandsMatchesPraatOnA44kHzVoice) {
    PROSODB_REQUIRE_PRAAT(praat);
    testing::TempDir dir;
    const auto voice =
        testing::synthVoice({{0.1, 0, 0}, {0.5, 110, 220, 1.0}, {0.1, 0, 0}}, 44100, 20.0);
    const std::vector<float> samples(voice.samples.begin(), voice.samples.end());
    const auto wav = dir / "voice.wav";
    testing::writeAudio(wav, samples, 44100, 1);
    SpectrogramSettings s;
    s.windowLength = 0.02;
    s.frequencyStep = 200;
    s.maximumFrequency = 8000;
    s.windowShape = SpectrogramWindow::kHanning;
    compareSpectrogram(praat, wav, s, "Hanning (sine-squared)", dir);
}

TEST(SpectrogramParityTest, StereoSpectrogramAveragesTheChannelsPowersAsPraatDoes) {
    PROSODB_REQUIRE_PRAAT(praat);
    testing::TempDir dir;
    const auto voice =
        testing::synthVoice({{0.05, 0, 0}, {0.3, 140, 180, 1.0}, {0.05, 0, 0}}, 16000, 25.0);
    std::vector<float> stereo;
    for (std::size_t i = 0; i < voice.samples.size(); ++i) {
        stereo.push_back(static_cast<float>(voice.samples[i]));
        stereo.push_back(static_cast<float>(
            0.3 * std::sin(2 * std::numbers::pi * 2500.0 * static_cast<double>(i) / 16000)));
    }
    const auto wav = dir / "stereo.wav";
    testing::writeAudio(wav, stereo, 16000, 2);
    compareSpectrogram(praat, wav, {}, "Gaussian", dir);
}

}  // namespace
}  // namespace prosodb::dsp
