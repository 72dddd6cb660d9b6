// tests/importers/audio_file_test.cpp: audio through libsndfile, and what it refuses.
#include "importers/audio_file.h"

#include <cmath>

#include <gtest/gtest.h>

#include "importers/file_hash.h"
#include "schema/error.h"
#include "tests/support/signals.h"
#include "tests/support/temp_dir.h"

namespace prosodb::importers {
namespace {

using schema::ErrorKind;

ErrorKind kindOfReading(const std::filesystem::path& path) {
    try {
        readAudioInfo(path);
    } catch (const schema::Error& e) {
        EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
        return e.kind();
    }
    ADD_FAILURE() << path << " was accepted";
    return ErrorKind::kIo;
}

TEST(AudioFileTest, AeRecordingHasItsRateLengthAndChannel) {
    PROSODB_SHARED_FILE(wav, "emu-ae/ae_emuDB/0000_ses/msajc003_bndl/msajc003.wav");
    const schema::AudioInfo info = readAudioInfo(wav);
    EXPECT_DOUBLE_EQ(info.sampleRate, 20000);
    EXPECT_EQ(info.frames, 58089);
    EXPECT_EQ(info.channels, 1);
    EXPECT_NEAR(info.durationSeconds(), 2.90445, 1e-9);
    EXPECT_EQ(info.format, "WAV (Microsoft) / Signed 16 bit PCM");
}

class AudioFormatTest : public ::testing::TestWithParam<const char*> {};

TEST_P(AudioFormatTest, StereoSineReadsBackWithinOneQuantisationStep) {
    testing::TempDir dir;
    const auto path = dir / (std::string("tone.") + GetParam());
    const auto samples = testing::sine(440, 44100, 4410, 2);
    testing::writeAudio(path, samples, 44100, 2);
    const schema::AudioData audio = readAudio(path);
    EXPECT_DOUBLE_EQ(audio.info.sampleRate, 44100);
    EXPECT_EQ(audio.info.channels, 2);
    EXPECT_EQ(audio.info.frames, 4410);
    ASSERT_EQ(audio.samples.size(), samples.size());
    for (std::size_t i = 0; i < samples.size(); ++i) {
        ASSERT_NEAR(audio.samples[i], samples[i], 1.0 / 32768 + 1e-6) << "sample " << i;
    }
}

INSTANTIATE_TEST_SUITE_P(WavFlacAiff, AudioFormatTest, ::testing::Values("wav", "flac", "aiff"));

TEST(AudioFileTest, TruncatedWavIsRefused) {
    testing::TempDir dir;
    testing::writeAudio(dir / "full.wav", testing::sine(200, 16000, 16000), 16000, 1);
    testing::truncateCopy(dir / "full.wav", dir / "cut.wav", 20000);
    EXPECT_EQ(kindOfReading(dir / "cut.wav"), ErrorKind::kParse);
}

TEST(AudioFileTest, TruncatedFlacIsRefused) {
    testing::TempDir dir;
    testing::writeAudio(dir / "full.flac", testing::sine(200, 16000, 32000, 1, 0.3), 16000, 1);
    testing::truncateCopy(
        dir / "full.flac", dir / "cut.flac",
        static_cast<std::size_t>(std::filesystem::file_size(dir / "full.flac") / 2));
    EXPECT_EQ(kindOfReading(dir / "cut.flac"), ErrorKind::kParse);
}

TEST(AudioFileTest, TextFileIsNotAudio) {
    testing::TempDir dir;
    testing::writeText(dir / "notes.wav", "these are not samples\n");
    EXPECT_EQ(kindOfReading(dir / "notes.wav"), ErrorKind::kParse);
}

TEST(AudioFileTest, MissingFileOrFolderIsAnIoError) {
    testing::TempDir dir;
    EXPECT_EQ(kindOfReading(dir / "none.wav"), ErrorKind::kIo);
    EXPECT_EQ(kindOfReading(dir.path()), ErrorKind::kIo);
}

TEST(AudioFileTest, WrittenWavReadsBack) {
    testing::TempDir dir;
    schema::AudioData audio;
    audio.info.sampleRate = 16000;
    audio.info.channels = 1;
    audio.samples = testing::sine(100, 16000, 1600);
    writeWav(dir / "out.wav", audio, true);
    const schema::AudioData back = readAudio(dir / "out.wav");
    ASSERT_EQ(back.samples.size(), audio.samples.size());
    EXPECT_FLOAT_EQ(back.samples[123], audio.samples[123]);
    audio.info.channels = 3;
    EXPECT_THROW(writeWav(dir / "bad.wav", audio), schema::Error);
}

TEST(FileHashTest, Sha256OfKnownBytes) {
    const std::string abc = "abc";
    EXPECT_EQ(sha256(std::span(reinterpret_cast<const std::uint8_t*>(abc.data()), abc.size())),
              "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
    testing::TempDir dir;
    testing::writeText(dir / "abc", abc);
    EXPECT_EQ(sha256File(dir / "abc"),
              "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
    EXPECT_EQ(readFileBytes(dir / "abc").size(), 3u);
    EXPECT_THROW(sha256File(dir / "none"), schema::Error);
}

}  // namespace
}  // namespace prosodb::importers
