// tests/dsp/mfcc_test.cpp: our cepstra against sphinx_fe's for the same 16-bit file, and the
// 1s_c_d_dd features' known answers.
#include "dsp/mfcc.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "dsp/sphinx_features.h"
#include "schema/error.h"
#include "tests/support/temp_dir.h"
#include "tests/support/voice.h"

namespace prosodb::dsp {
namespace {

namespace fs = std::filesystem;

// 16-bit mono PCM WAV of `samples` (integers in [-32768, 32767]).
void writeWav16(const fs::path& file, const std::vector<std::int16_t>& samples, int rateHz) {
    std::ofstream out(file, std::ios::binary);
    auto u32 = [&](std::uint32_t v) { out.write(reinterpret_cast<const char*>(&v), 4); };
    auto u16 = [&](std::uint16_t v) { out.write(reinterpret_cast<const char*>(&v), 2); };
    const auto bytes = static_cast<std::uint32_t>(samples.size() * 2);
    out.write("RIFF", 4);
    u32(36 + bytes);
    out.write("WAVEfmt ", 8);
    u32(16);
    u16(1);
    u16(1);
    u32(static_cast<std::uint32_t>(rateHz));
    u32(static_cast<std::uint32_t>(rateHz * 2));
    u16(2);
    u16(16);
    out.write("data", 4);
    u32(bytes);
    out.write(reinterpret_cast<const char*>(samples.data()), static_cast<std::streamsize>(bytes));
}

// A Sphinx .mfc file: an int32 count of floats, then the floats (little-endian here).
std::vector<float> readMfc(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::int32_t n = 0;
    in.read(reinterpret_cast<char*>(&n), 4);
    std::vector<float> v(static_cast<std::size_t>(std::max(0, n)));
    in.read(reinterpret_cast<char*>(v.data()), static_cast<std::streamsize>(v.size() * 4));
    return v;
}

// Synthetic speech-like sound quantised to 16 bits, with the same integers as a Sound.
struct Quantised {
    std::vector<std::int16_t> ints;
    Sound sound;
};

Quantised speechLike(double seconds) {
    const testing::Voice v = testing::synthVoice(
        {{0.2, 0.0, 0.0}, {seconds - 0.4, 120.0, 180.0}, {0.2, 0.0, 0.0}}, 16000.0, 30.0, 7);
    Quantised q;
    std::vector<double> mono;
    for (double x : v.samples) {
        const auto k =
            static_cast<std::int16_t>(std::clamp(std::lround(x * 32768.0), -32768L, 32767L));
        q.ints.push_back(k);
        mono.push_back(k / 32768.0);
    }
    q.sound = Sound(std::move(mono), 16000.0);
    return q;
}

schema::AcousticFrontEnd enUsFrontEnd() {
    schema::AcousticFrontEnd fe;  // pocketsphinx-en-us's feat.params.
    fe.lowerHz = 130;
    fe.upperHz = 6800;
    fe.filters = 25;
    fe.transform = "dct";
    fe.lifter = 22;
    return fe;
}

// The largest difference between our cepstra and sphinx_fe's for the same file.
double sphinxFeDifference(bool removeNoise) {
    testing::TempDir tmp;
    const Quantised q = speechLike(1.2345);
    writeWav16(tmp / "x.wav", q.ints, 16000);
    const std::string command = fmt::format(
        "sphinx_fe -i '{}' -o '{}' -mswav yes -dither no -remove_noise {} -remove_silence no "
        "-samprate 16000 -lowerf 130 -upperf 6800 -nfilt 25 -transform dct -lifter 22 "
        ">'{}' 2>&1",
        (tmp / "x.wav").string(), (tmp / "x.mfc").string(), removeNoise ? "yes" : "no",
        (tmp / "log").string());
    EXPECT_EQ(std::system(command.c_str()), 0) << command;
    const std::vector<float> reference = readMfc(tmp / "x.mfc");
    schema::AcousticFrontEnd fe = enUsFrontEnd();
    fe.removeNoise = removeNoise;
    const FeatureMatrix ours = computeMfcc(q.sound, mfccSettingsFor(fe));
    EXPECT_EQ(ours.dims, 13);
    EXPECT_EQ(static_cast<std::size_t>(ours.frames) * 13, reference.size());
    double worst = 0.0;
    for (std::size_t i = 0; i < std::min(reference.size(), ours.values.size()); ++i)
        worst = std::max(worst, std::fabs(static_cast<double>(ours.values[i] - reference[i])));
    std::printf("sphinx_fe parity (remove_noise %s): %d frames, max abs difference %.3g\n",
                removeNoise ? "yes" : "no", ours.frames, worst);
    return worst;
}

bool haveSphinxFe() {
    return std::system("command -v sphinx_fe >/dev/null 2>&1") == 0;
}

TEST(MfccTest, MatchesSphinxFeForTheEnUsSettings) {
    if (!haveSphinxFe())
        GTEST_SKIP() << "needs sphinx_fe (apt install sphinxbase-utils), which is not installed";
    EXPECT_LT(sphinxFeDifference(false), 1e-3);
}

TEST(MfccTest, MatchesSphinxFeWithItsNoiseRemoval) {
    if (!haveSphinxFe())
        GTEST_SKIP() << "needs sphinx_fe (apt install sphinxbase-utils), which is not installed";
    EXPECT_LT(sphinxFeDifference(true), 1e-3);
}

TEST(MfccTest, FramesAreCentredOnTheirWindows) {
    const Quantised q = speechLike(1.0);
    const FeatureMatrix m = computeMfcc(q.sound, MfccSettings{});
    EXPECT_NEAR(m.firstTime, 205.0 / 16000.0, 1e-12);
    EXPECT_NEAR(m.step, 0.01, 1e-12);
    EXPECT_EQ(m.frames, 1 + (16000 - 410) / 160 + 1);
}

TEST(MfccTest, BadSettingsAreInvalidArguments) {
    const Quantised q = speechLike(1.0);
    MfccSettings s;
    s.fftSize = 300;
    EXPECT_THROW(computeMfcc(q.sound, s), schema::Error);
    s = {};
    s.upperHz = 9000.0;
    EXPECT_THROW(computeMfcc(q.sound, s), schema::Error);
    s = {};
    s.cepstra = 50;
    EXPECT_THROW(computeMfcc(q.sound, s), schema::Error);
}

TEST(MfccTest, DynamicFeaturesAreCmnDeltasAndDeltaDeltasWithRepeatedEdges) {
    FeatureMatrix cep;
    cep.frames = 8;
    cep.dims = 1;
    cep.step = 0.01;
    for (int t = 0; t < 8; ++t) cep.values.push_back(static_cast<float>(t * t));  // Mean 17.5.
    schema::AcousticFrontEnd fe;
    fe.feature = "1s_c_d_dd";
    fe.cmn = "batch";
    const FeatureMatrix f = sphinxDynamicFeatures(cep, fe);
    ASSERT_EQ(f.dims, 3);
    EXPECT_FLOAT_EQ(f.row(4)[0], 16.0f - 17.5f);
    EXPECT_FLOAT_EQ(f.row(4)[1], 36.0f - 4.0f);                     // c[6] - c[2].
    EXPECT_FLOAT_EQ(f.row(4)[2], (49.0f - 9.0f) - (25.0f - 1.0f));  // c[7]-c[3] - (c[5]-c[1]).
    EXPECT_FLOAT_EQ(f.row(0)[1], 4.0f - 0.0f);                      // c[2] - c[0] (padded).
    EXPECT_FLOAT_EQ(f.row(7)[1], 49.0f - 25.0f);                    // c[7] (padded) - c[5].
    fe.feature = "s2_4x";
    EXPECT_THROW(sphinxDynamicFeatures(cep, fe), schema::Error);
}

TEST(MfccTest, ASoundAtAnotherRateIsRefused) {
    Sound s(std::vector<double>(20000, 0.0), 20000.0);
    try {
        computeSphinxFeatures(s, enUsFrontEnd());
        FAIL();
    } catch (const schema::Error& e) {
        EXPECT_EQ(e.kind(), schema::ErrorKind::kInvalidArgument);
    }
}

}  // namespace
}  // namespace prosodb::dsp
