// tests/dsp/formant_parity_test.cpp: frame-by-frame agreement with Debian's praat (6.3) "To
// Formant (burg)..." on audio not used in development: Festival's ked voice (text2wave), the
// ae recordings (real speech, 20 kHz) and noisy synthetic vowels. Required: Praat's frame
// times (within 1e-9 s, its printed precision); the same number of formants in >= 99 % of
// frames; F1-F3 within 1 Hz of Praat's in >= 99 % of the frames where both have them;
// bandwidths B1-B3 within 2 Hz in >= 98 %.
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "dsp/formant.h"
#include "tests/support/praat.h"
#include "tests/support/signals.h"
#include "tests/support/temp_dir.h"
#include "tests/support/vowel_synth.h"

namespace prosodb::dsp {
namespace {

using testing::praatQuoted;

struct PraatFrame {
    double time = 0.0;
    int count = 0;
    std::vector<double> frequency, bandwidth;  // Per formant, NaN where undefined.
};

// Praat's Formant via "Down to Table" (10 decimals), read back from its CSV.
std::vector<PraatFrame> praatFormants(const std::filesystem::path& praat,
                                      const std::filesystem::path& wav,
                                      const FormantSettings& s,
                                      const std::filesystem::path& dir) {
    const auto csv = dir / "formants.csv";
    testing::runPraatTable(
        praat,
        fmt::format("Read from file: {}\n"
                    "To Formant (burg): {:.17g}, {:.17g}, {:.17g}, {:.17g}, {:.17g}\n"
                    "Down to Table: \"no\", \"yes\", 10, \"no\", 3, \"yes\", 10, \"yes\"\n"
                    "Save as comma-separated file: {}\n"
                    "writeFile: out$, \"0\"\n",
                    praatQuoted(wav), s.timeStep, s.maxFormants, s.ceiling, s.windowLength,
                    s.preEmphasisFrom, praatQuoted(csv)),
        dir);
    std::ifstream in(csv);
    std::string line;
    std::getline(in, line);  // header
    std::vector<PraatFrame> frames;
    while (std::getline(in, line)) {
        std::stringstream cells(line);
        std::string cell;
        std::vector<double> v;
        while (std::getline(cells, cell, ','))
            v.push_back(cell.find("undefined") != std::string::npos ? std::nan("")
                                                                    : std::stod(cell));
        PraatFrame f;
        f.time = v.at(0);
        f.count = static_cast<int>(v.at(1));
        for (std::size_t k = 2; k + 1 < v.size(); k += 2) {
            f.frequency.push_back(v[k]);
            f.bandwidth.push_back(v[k + 1]);
        }
        frames.push_back(std::move(f));
    }
    return frames;
}

struct Agreement {
    long frames = 0, sameCount = 0;
    long frequencyFrames = 0, frequencyWithin = 0;
    long bandwidthFrames = 0, bandwidthWithin = 0;
    double worstTime = 0.0;
    // Over every formant both have (F1-F5), in frames with the same count: for the record.
    double worstFrequency = 0.0, worstBandwidth = 0.0;

    void add(const Agreement& o) {
        frames += o.frames;
        sameCount += o.sameCount;
        frequencyFrames += o.frequencyFrames;
        frequencyWithin += o.frequencyWithin;
        bandwidthFrames += o.bandwidthFrames;
        bandwidthWithin += o.bandwidthWithin;
        worstTime = std::max(worstTime, o.worstTime);
        worstFrequency = std::max(worstFrequency, o.worstFrequency);
        worstBandwidth = std::max(worstBandwidth, o.worstBandwidth);
    }
    std::string summary() const {
        return fmt::format(
            "{} frames: same count {:.2f} %, F1-F3 within 1 Hz {:.2f} % of {}, B1-B3 within 2 Hz "
            "{:.2f} % of {}, worst time {:.1e} s; worst |dF| {:.2e} Hz, |dB| {:.2e} Hz",
            frames, 100.0 * sameCount / std::max(1L, frames),
            100.0 * frequencyWithin / std::max(1L, frequencyFrames), frequencyFrames,
            100.0 * bandwidthWithin / std::max(1L, bandwidthFrames), bandwidthFrames, worstTime,
            worstFrequency, worstBandwidth);
    }
    void expectParity(const std::string& what) const {
        std::cout << what << ": " << summary() << "\n";
        ASSERT_GT(frames, 0) << what;
        EXPECT_GE(sameCount, 0.99 * frames) << what << ": " << summary();
        EXPECT_GE(frequencyWithin, 0.99 * frequencyFrames) << what << ": " << summary();
        EXPECT_GE(bandwidthWithin, 0.98 * bandwidthFrames) << what << ": " << summary();
        EXPECT_LT(worstTime, 1e-9) << what;
    }
};

Agreement compareWithPraat(const std::filesystem::path& praat,
                           const std::filesystem::path& wav,
                           const FormantSettings& s) {
    testing::TempDir dir;
    const auto theirs = praatFormants(praat, wav, s, dir.path());
    const auto data = testing::readWav(wav);
    const FormantTrack ours = analyseFormants(Sound(data.samples, data.channels, data.rate), s);
    Agreement a;
    EXPECT_EQ(ours.frames(), static_cast<std::int64_t>(theirs.size())) << wav;
    const std::int64_t n = std::min<std::int64_t>(ours.frames(), theirs.size());
    for (std::int64_t f = 0; f < n; ++f) {
        const PraatFrame& p = theirs[static_cast<std::size_t>(f)];
        ++a.frames;
        a.worstTime = std::max(a.worstTime, std::fabs(ours.time(f) - p.time));
        if (ours.count(f) == p.count) ++a.sameCount;
        const int both = std::min(ours.count(f), p.count);
        if (ours.count(f) == p.count)
            for (int k = 0; k < both; ++k) {
                a.worstFrequency = std::max(
                    a.worstFrequency,
                    std::fabs(ours.frequency(f, k) - p.frequency[static_cast<std::size_t>(k)]));
                a.worstBandwidth = std::max(
                    a.worstBandwidth,
                    std::fabs(ours.bandwidth(f, k) - p.bandwidth[static_cast<std::size_t>(k)]));
            }
        const int upTo = std::min(both, 3);
        if (upTo == 0) continue;
        bool frequencyOk = true, bandwidthOk = true;
        for (int k = 0; k < upTo; ++k) {
            frequencyOk = frequencyOk && std::fabs(ours.frequency(f, k) -
                                                   p.frequency[static_cast<std::size_t>(k)]) <= 1.0;
            bandwidthOk = bandwidthOk && std::fabs(ours.bandwidth(f, k) -
                                                   p.bandwidth[static_cast<std::size_t>(k)]) <= 2.0;
        }
        ++a.frequencyFrames;
        ++a.bandwidthFrames;
        a.frequencyWithin += frequencyOk;
        a.bandwidthWithin += bandwidthOk;
    }
    return a;
}

TEST(FormantParityTest, festivalKedVoiceMatchesPraat) {
    PROSODB_REQUIRE_PRAAT(praat);
    const char* voiceDir = "/usr/share/festival/voices/english/ked_diphone";
    if (!std::filesystem::exists(voiceDir) || std::system("command -v text2wave > /dev/null") != 0)
        GTEST_SKIP() << "needs text2wave and festvox-kdlpc16k (apt install festival "
                        "festvox-kdlpc16k), which are not installed";
    testing::TempDir dir;
    const auto text = dir / "text.txt";
    testing::writeText(text,
                       "Formants were measured on a voice that nobody tuned this code against. "
                       "Should the vowels of beat, bit, bet, bat, but, boot and bought differ, "
                       "the numbers will show it.");
    const auto wav = dir / "ked.wav";
    const std::string command = fmt::format("text2wave -eval '(voice_ked_diphone)' -o '{}' '{}'",
                                            wav.string(), text.string());
    ASSERT_EQ(std::system(command.c_str()), 0);
    Agreement total;
    for (const FormantSettings& s :
         {FormantSettings{}, FormantSettings{0.01, 5.0, 5000.0, 0.025, 50.0},
          FormantSettings{0.0, 5.5, 5500.0, 0.03, 50.0},
          FormantSettings{0.0, 4.0, 4000.0, 0.02, 100.0}})
        total.add(compareWithPraat(praat, wav, s));
    total.expectParity("festival ked");
}

TEST(FormantParityTest, aeRecordingsMatchPraat) {
    PROSODB_REQUIRE_PRAAT(praat);
    PROSODB_SHARED_FILE(ses, "emu-ae/ae_emuDB/0000_ses");
    Agreement total;
    for (const auto& bundle : std::filesystem::directory_iterator(ses))
        for (const auto& file : std::filesystem::directory_iterator(bundle.path()))
            if (file.path().extension() == ".wav") {
                total.add(compareWithPraat(praat, file.path(), {}));
                total.add(compareWithPraat(praat, file.path(), {0.005, 5.0, 5000.0, 0.025, 50.0}));
            }
    total.expectParity("ae");
}

TEST(FormantParityTest, noisySyntheticVowelsMatchPraat) {
    PROSODB_REQUIRE_PRAAT(praat);
    testing::TempDir dir;
    const std::vector<testing::VowelSpec> vowels = {
        {0.4, 110, 95, {{730, 90}, {1090, 110}, {2440, 170}, {3400, 250}, {4200, 300}}, {}},
        {0.3,
         210,
         240,
         {{270, 60}, {2290, 100}, {3010, 200}, {3700, 250}, {4500, 300}},
         {{390, 70}, {1990, 100}, {2550, 180}, {3600, 250}, {4400, 300}}},
        {0.35,
         130,
         100,
         {{300, 70}, {870, 90}, {2240, 150}, {3300, 250}, {4100, 300}},
         {{640, 80}, {1190, 100}, {2390, 160}, {3500, 250}, {4300, 300}}},
    };
    Agreement total;
    int k = 0;
    for (double rate : {16000.0, 22050.0, 44100.0})
        for (double snr : {30.0, 15.0}) {
            const auto samples = testing::synthVowels(vowels, rate, snr, 11 + k);
            const auto wav = dir / fmt::format("vowels_{}.wav", k++);
            testing::writeAudio(wav, std::vector<float>(samples.begin(), samples.end()),
                                static_cast<int>(rate), 1);
            total.add(compareWithPraat(praat, wav, {}));
            total.add(compareWithPraat(praat, wav, {0.0, 5.0, 5000.0, 0.025, 50.0}));
        }
    total.expectParity("synthetic vowels");
}

// 8 kHz is upsampled to twice the ceiling (Praat's sinc path, not its 2x upsampler); at 11025 Hz
// a ceiling of half the rate is analysed without resampling.
TEST(FormantParityTest, upsampledAndUnresampledVowelsMatchPraat) {
    PROSODB_REQUIRE_PRAAT(praat);
    testing::TempDir dir;
    const std::vector<testing::VowelSpec> vowels = {
        {0.5,
         120,
         150,
         {{650, 80}, {1200, 100}, {2500, 150}, {3300, 250}},
         {{400, 70}, {2000, 100}, {2700, 150}, {3400, 250}}},
    };
    Agreement total;
    const std::pair<double, double> cases[] = {
        {8000.0, 5500.0}, {11025.0, 5512.5}, {8000.0, 4000.0}};
    int k = 0;
    for (const auto& [rate, ceiling] : cases) {
        const auto samples = testing::synthVowels(vowels, rate, 25.0, 31 + k);
        const auto wav = dir / fmt::format("rate_{}.wav", k++);
        testing::writeAudio(wav, std::vector<float>(samples.begin(), samples.end()),
                            static_cast<int>(rate), 1);
        total.add(compareWithPraat(praat, wav, {0.0, 5.0, ceiling, 0.025, 50.0}));
    }
    total.expectParity("upsampled and unresampled vowels");
}

}  // namespace
}  // namespace prosodb::dsp
