// tests/dsp/praat_parity_test.cpp: frame-by-frame agreement with Debian's praat on real speech
// (the ae wavs) and on synthetic voices: intensity within 0.01 dB; F0 within 0.1 Hz on at
// least 99 % of the frames voiced in both; voicing identical on at least 99 % of frames.
#include <cmath>
#include <iostream>
#include <limits>
#include <numbers>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "dsp/intensity.h"
#include "dsp/pitch.h"
#include "tests/support/praat.h"
#include "tests/support/signals.h"
#include "tests/support/temp_dir.h"
#include "tests/support/voice.h"

namespace prosodb::dsp {
namespace {

using testing::praatQuoted;
using testing::runPraatTable;

dsp::Sound load(const std::filesystem::path& wav) {
    const auto data = testing::readWav(wav);
    return dsp::Sound(data.samples, data.channels, data.rate);
}

std::string pitchScript(const std::filesystem::path& wav, const PitchSettings& s) {
    return fmt::format(
        "Read from file: {}\n"
        "To Pitch (ac): {}, {}, {}, \"{}\", {}, {}, {}, {}, {}, {}\n"
        "n = Get number of frames\n"
        "text$ = \"\"\n"
        "for i to n\n"
        "  t = Get time from frame number: i\n"
        "  f = Get value in frame: i, \"Hertz\"\n"
        "  text$ = text$ + fixed$(t, 9) + \",\" + fixed$(f, 9) + newline$\n"
        "endfor\n"
        "writeFile: out$, text$\n",
        praatQuoted(wav), s.timeStep, s.pitchFloor, s.maxCandidates, s.veryAccurate ? "yes" : "no",
        s.silenceThreshold, s.voicingThreshold, s.octaveCost, s.octaveJumpCost,
        s.voicedUnvoicedCost, s.pitchCeiling);
}

// Praat 6.3.07 has no "To Pitch (filtered autocorrelation)..." (added in 6.4); its low-pass
// followed by the raw-ac analysis is emulated with "Filter (formula)...", as docs/dsp.md says.
std::string filteredPitchScript(const std::filesystem::path& wav, const PitchSettings& s) {
    const double cutoff = s.pitchCeiling / std::sqrt(-2.0 * std::log(s.attenuationAtTop));
    return fmt::format(
        "Read from file: {}\n"
        "Filter (formula): \"self * exp(-0.5 * (x / {:.17g})^2)\"\n"
        "To Pitch (ac): {}, {}, {}, \"{}\", {}, {}, {}, {}, {}, {}\n"
        "n = Get number of frames\n"
        "text$ = \"\"\n"
        "for i to n\n"
        "  t = Get time from frame number: i\n"
        "  f = Get value in frame: i, \"Hertz\"\n"
        "  text$ = text$ + fixed$(t, 9) + \",\" + fixed$(f, 9) + newline$\n"
        "endfor\n"
        "writeFile: out$, text$\n",
        praatQuoted(wav), cutoff, s.timeStep, s.pitchFloor, s.maxCandidates,
        s.veryAccurate ? "yes" : "no", s.silenceThreshold, s.voicingThreshold, s.octaveCost,
        s.octaveJumpCost, s.voicedUnvoicedCost, s.pitchCeiling);
}

std::string intensityScript(const std::filesystem::path& wav, const IntensitySettings& s) {
    return fmt::format(
        "Read from file: {}\n"
        "To Intensity: {}, {}, \"{}\"\n"
        "n = Get number of frames\n"
        "text$ = \"\"\n"
        "for i to n\n"
        "  t = Get time from frame number: i\n"
        "  v = Get value in frame: i\n"
        "  text$ = text$ + fixed$(t, 9) + \",\" + fixed$(v, 9) + newline$\n"
        "endfor\n"
        "writeFile: out$, text$\n",
        praatQuoted(wav), s.minimumPitch, s.timeStep, s.subtractMean ? "yes" : "no");
}

struct PitchAgreement {
    long frames = 0, bothVoiced = 0, voicingMismatch = 0, within = 0;
    double maxDifference = 0.0;
};

void comparePitch(const std::filesystem::path& praat,
                  const std::filesystem::path& wav,
                  const PitchSettings& settings,
                  const testing::TempDir& dir) {
    const auto rows = runPraatTable(praat,
                                    settings.method == PitchMethod::kFilteredAc
                                        ? filteredPitchScript(wav, settings)
                                        : pitchScript(wav, settings),
                                    dir.path());
    const PitchTrack ours = analysePitch(load(wav), settings);
    ASSERT_EQ(static_cast<long>(rows.size()), ours.frames()) << wav;
    PitchAgreement a;
    for (std::size_t i = 0; i < rows.size(); ++i) {
        ASSERT_NEAR(rows[i][0], ours.firstTime + static_cast<double>(i) * ours.timeStep, 1e-9)
            << "frame " << i;
        const bool praatVoiced = !std::isnan(rows[i][1]);
        const bool ourVoiced = ours.frequency[i] > 0.0;
        ++a.frames;
        if (praatVoiced != ourVoiced) {
            ++a.voicingMismatch;
            continue;
        }
        if (!praatVoiced) continue;
        ++a.bothVoiced;
        const double d = std::fabs(rows[i][1] - ours.frequency[i]);
        a.maxDifference = std::max(a.maxDifference, d);
        if (d <= 0.1) ++a.within;
    }
    std::cout << fmt::format(
        "[ parity ] {}: {} frames, {} voiced in both, {} voicing mismatches, {} beyond 0.1 Hz, max "
        "{:.2e} Hz\n",
        wav.filename().string(), a.frames, a.bothVoiced, a.voicingMismatch, a.bothVoiced - a.within,
        a.maxDifference);
    EXPECT_LE(a.voicingMismatch, a.frames / 100) << wav;
    EXPECT_GE(a.within * 100, a.bothVoiced * 99) << wav;
}

void compareIntensity(const std::filesystem::path& praat,
                      const std::filesystem::path& wav,
                      const IntensitySettings& settings,
                      const testing::TempDir& dir) {
    const auto rows = runPraatTable(praat, intensityScript(wav, settings), dir.path());
    const IntensityTrack ours = analyseIntensity(load(wav), settings);
    ASSERT_EQ(static_cast<long>(rows.size()), ours.frames()) << wav;
    double worst = 0.0;
    for (std::size_t i = 0; i < rows.size(); ++i) {
        ASSERT_NEAR(rows[i][0], ours.firstTime + static_cast<double>(i) * ours.timeStep, 1e-9)
            << "frame " << i;
        worst = std::max(worst, std::fabs(rows[i][1] - ours.db[i]));
    }
    std::cout << fmt::format("[ parity ] {}: {} intensity frames, max difference {:.2e} dB\n",
                             wav.filename().string(), rows.size(), worst);
    EXPECT_LE(worst, 0.01) << wav;
}

std::filesystem::path writeSynthetic(const testing::TempDir& dir,
                                     const std::string& name,
                                     double rate,
                                     double snrDb) {
    const auto voice = testing::synthVoice({{0.15, 0, 0},
                                            {0.6, 110, 220, 1.0},
                                            {0.1, 0, 0},
                                            {0.5, 260, 140, 0.5},
                                            {0.08, 0, 0},
                                            {0.4, 180, 180, 0.25},
                                            {0.3, 120, 90, 0.8},
                                            {0.2, 0, 0}},
                                           rate, snrDb);
    std::vector<float> samples(voice.samples.begin(), voice.samples.end());
    const auto path = dir / name;
    testing::writeAudio(path, samples, static_cast<int>(rate), 1);
    return path;
}

const char* const kAeWavs[] = {"emu-ae/ae_emuDB/0000_ses/msajc003_bndl/msajc003.wav",
                               "emu-ae/ae_emuDB/0000_ses/msajc010_bndl/msajc010.wav",
                               "emu-ae/ae_emuDB/0000_ses/msajc012_bndl/msajc012.wav"};

TEST(PraatParityTest, PitchMatchesPraatOnTheAeSpeech) {
    PROSODB_REQUIRE_PRAAT(praat);
    testing::TempDir dir;
    for (const char* relative : kAeWavs) {
        PROSODB_SHARED_FILE(wav, relative);
        comparePitch(praat, wav, PitchSettings{}, dir);
    }
}

TEST(PraatParityTest, IntensityMatchesPraatOnTheAeSpeech) {
    PROSODB_REQUIRE_PRAAT(praat);
    testing::TempDir dir;
    for (const char* relative : kAeWavs) {
        PROSODB_SHARED_FILE(wav, relative);
        compareIntensity(praat, wav, IntensitySettings{}, dir);
    }
}

TEST(PraatParityTest, PitchMatchesPraatOnSyntheticVoicesAt16And44kHzCleanAndNoisy) {
    PROSODB_REQUIRE_PRAAT(praat);
    testing::TempDir dir;
    for (double rate : {16000.0, 44100.0})
        for (double snr : {std::numeric_limits<double>::infinity(), 10.0, 0.0})
            comparePitch(praat,
                         writeSynthetic(dir, fmt::format("synth_{}_{}.wav", rate, snr), rate, snr),
                         PitchSettings{}, dir);
}

TEST(PraatParityTest, IntensityMatchesPraatOnSyntheticVoicesAt16And44kHz) {
    PROSODB_REQUIRE_PRAAT(praat);
    testing::TempDir dir;
    for (double rate : {16000.0, 44100.0})
        compareIntensity(praat, writeSynthetic(dir, fmt::format("synth_{}.wav", rate), rate, 20.0),
                         IntensitySettings{}, dir);
}

// A tone at 0.45 of the sample rate makes autocorrelation peaks at lag 2, which Praat refines
// with its sinc-700 over the full lag range: those frames take the longer FFT.
TEST(PraatParityTest, PitchMatchesPraatOnAVoiceWithATopOctaveToneAt44kHz) {
    PROSODB_REQUIRE_PRAAT(praat);
    testing::TempDir dir;
    const double rate = 44100;
    auto voice = testing::synthVoice(
        {{0.1, 0, 0}, {0.6, 120, 200, 1.0}, {0.1, 0, 0}, {0.5, 220, 150, 0.6}, {0.1, 0, 0}}, rate,
        30.0);
    for (std::size_t i = 0; i < voice.samples.size(); ++i)
        voice.samples[i] += 0.1 * std::sin(2 * std::numbers::pi * 0.45 * static_cast<double>(i));
    const std::vector<float> samples(voice.samples.begin(), voice.samples.end());
    const auto wav = dir / "voice_and_tone.wav";
    testing::writeAudio(wav, samples, static_cast<int>(rate), 1);
    comparePitch(praat, wav, PitchSettings{}, dir);
}

TEST(PraatParityTest, PitchMatchesPraatWithNonDefaultSettings) {
    PROSODB_REQUIRE_PRAAT(praat);
    testing::TempDir dir;
    PitchSettings s;
    s.timeStep = 0.005;
    s.pitchFloor = 100;
    s.pitchCeiling = 400;
    s.veryAccurate = true;
    comparePitch(praat, writeSynthetic(dir, "synth_accurate.wav", 16000.0, 20.0), s, dir);
}

TEST(PraatParityTest, FilteredPitchMatchesPraatsLowPassThenRawAcOnTheAeSpeechAndASyntheticVoice) {
    PROSODB_REQUIRE_PRAAT(praat);
    testing::TempDir dir;
    PitchSettings s = PitchSettings::filteredAcDefaults();
    s.timeStep = 0.01;
    comparePitch(praat, writeSynthetic(dir, "synth_filtered.wav", 16000.0, 20.0), s, dir);
    for (const char* relative : kAeWavs) {
        PROSODB_SHARED_FILE(wav, relative);
        comparePitch(praat, wav, s, dir);
    }
}

}  // namespace
}  // namespace prosodb::dsp
