// tests/app/pipeline/media_check_test.cpp: media found, missing, resized or changed since import.
#include "app/pipeline/media_check.h"

#include <gtest/gtest.h>

#include "app/pipeline/import_audio.h"
#include "db/session_store.h"
#include "schema/error.h"
#include "tests/support/signals.h"
#include "tests/support/temp_dir.h"

namespace prosodb::pipeline {
namespace {

class MediaCheckTest : public ::testing::Test {
protected:
    void SetUp() override {
        testing::writeAudio(dir / "a.wav", testing::sine(300, 16000, 1600), 16000, 1);
        corpus.emplace(db::Corpus::create(dir / "c.prosodb"));
        bundle = importAudio(*corpus, {dir / "a.wav"}, {}).at(0);
    }

    testing::TempDir dir;
    std::optional<db::Corpus> corpus;
    schema::Bundle bundle;
};

TEST_F(MediaCheckTest, UnchangedFileIsOkWithItsHash) {
    EXPECT_EQ(bundle.media.path, "a.wav");
    EXPECT_EQ(checkMedia(*corpus, bundle, true).state, MediaState::kOk);
}

TEST_F(MediaCheckTest, MissingFileIsReportedWithItsPath) {
    std::filesystem::remove(dir / "a.wav");
    const MediaStatus s = checkMedia(*corpus, bundle, true);
    EXPECT_EQ(s.state, MediaState::kMissing);
    EXPECT_NE(s.message.find("a.wav"), std::string::npos);
}

TEST_F(MediaCheckTest, ResizedFileIsReported) {
    testing::writeAudio(dir / "a.wav", testing::sine(300, 16000, 800), 16000, 1);
    EXPECT_EQ(checkMedia(*corpus, bundle, false).state, MediaState::kSizeChanged);
}

TEST_F(MediaCheckTest, SameSizeDifferentContentIsFoundOnlyByTheHash) {
    testing::writeAudio(dir / "a.wav", testing::sine(310, 16000, 1600), 16000, 1);
    EXPECT_EQ(checkMedia(*corpus, bundle, false).state, MediaState::kOk);
    EXPECT_EQ(checkMedia(*corpus, bundle, true).state, MediaState::kContentChanged);
}

TEST_F(MediaCheckTest, FailedImportOfSeveralFilesStoresNone) {
    testing::writeText(dir / "bad.wav", "not audio");
    testing::writeAudio(dir / "b.wav", testing::sine(300, 16000, 1600), 16000, 1);
    EXPECT_THROW(importAudio(*corpus, {dir / "b.wav", dir / "bad.wav"}, {}), schema::Error);
    EXPECT_EQ(corpus->sessions().bundles().size(), 1u);
}

}  // namespace
}  // namespace prosodb::pipeline
