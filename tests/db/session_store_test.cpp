// tests/db/session_store_test.cpp: speakers, sessions and bundles.
#include "db/session_store.h"

#include <gtest/gtest.h>

#include "tests/db/corpus_fixture.h"

namespace prosodb::db {
namespace {

using schema::ErrorKind;
using SessionStoreTest = CorpusFixture;

TEST_F(SessionStoreTest, SessionKeepsSpeakerConditionAndRepetition) {
    schema::Session s;
    s.name = "loud_1";
    s.speakerName = "JS";
    s.condition = "loud";
    s.repetition = 2;
    corpus->sessions().addSession(s);
    const auto found = corpus->sessions().findSession("loud_1");
    ASSERT_TRUE(found.has_value());
    EXPECT_EQ(found->speakerName, "JS");
    EXPECT_EQ(found->condition, "loud");
    EXPECT_EQ(found->repetition, 2);
    EXPECT_EQ(corpus->sessions().speakers().size(), 1u);
}

TEST_F(SessionStoreTest, DuplicateSessionNameIsAConflict) {
    EXPECT_EQ(errorKindOf([&] {
                  corpus->sessions().addSession({0, "0000", {}, "", "normal", 1, "{}"});
              }),
              ErrorKind::kConflict);
}

TEST_F(SessionStoreTest, RepetitionBelowOneIsRefused) {
    EXPECT_EQ(errorKindOf([&] {
                  corpus->sessions().addSession({0, "s", {}, "", "normal", 0, "{}"});
              }),
              ErrorKind::kInvalidArgument);
}

TEST_F(SessionStoreTest, SpeakerIsAddedOnceAndFoundAgain) {
    const auto a = corpus->sessions().ensureSpeaker("JS");
    EXPECT_EQ(corpus->sessions().ensureSpeaker("JS"), a);
    EXPECT_EQ(errorKindOf([&] { corpus->sessions().ensureSpeaker(""); }),
              ErrorKind::kInvalidArgument);
}

TEST_F(SessionStoreTest, SpeakerMetadataIsReplacedAndUnknownSpeakersAddedOnlyWhenAsked) {
    corpus->sessions().ensureSpeaker("JS");
    const std::vector<schema::Speaker> update{{0, "JS", R"({"sex":"m"})"}};
    corpus->sessions().setSpeakerMetadata(update, false);
    ASSERT_EQ(corpus->sessions().speakers().size(), 1u);
    EXPECT_EQ(corpus->sessions().speakers()[0].metadata, R"({"sex":"m"})");
    // An unknown name refuses the whole update: JS keeps its metadata.
    const std::vector<schema::Speaker> two{{0, "JS", R"({"sex":"f"})"}, {0, "AB", "{}"}};
    EXPECT_EQ(errorKindOf([&] { corpus->sessions().setSpeakerMetadata(two, false); }),
              ErrorKind::kNotFound);
    EXPECT_EQ(corpus->sessions().speakers()[0].metadata, R"({"sex":"m"})");
    corpus->sessions().setSpeakerMetadata(two, true);
    const auto speakers = corpus->sessions().speakers();
    ASSERT_EQ(speakers.size(), 2u);
    EXPECT_EQ(speakers[0].name, "AB");
    EXPECT_EQ(speakers[1].metadata, R"({"sex":"f"})");
    const std::vector<schema::Speaker> bad{{0, "JS", "m"}};
    EXPECT_EQ(errorKindOf([&] { corpus->sessions().setSpeakerMetadata(bad, true); }),
              ErrorKind::kInvalidArgument);
}

TEST_F(SessionStoreTest, BundleReadsBackWithRateSamplesChannelsAndMedia) {
    const schema::Bundle b = corpus->sessions().bundle(bundleId);
    EXPECT_EQ(b.name, "msajc003");
    EXPECT_EQ(b.sessionName, "0000");
    EXPECT_DOUBLE_EQ(b.sampleRate, 20000);
    EXPECT_EQ(b.samples, 58089);
    EXPECT_DOUBLE_EQ(b.durationSeconds(), 2.90445);
    EXPECT_EQ(b.media.path, "msajc003.wav");
    EXPECT_FALSE(b.media.embedded);
    EXPECT_TRUE(corpus->sessions().findBundle("0000", "msajc003").has_value());
    EXPECT_FALSE(corpus->sessions().findBundle("0001", "msajc003").has_value());
}

TEST_F(SessionStoreTest, APromptIsKeptOnTheBundleAndCanBeCleared) {
    EXPECT_EQ(corpus->sessions().bundle(bundleId).prompt, "");
    corpus->sessions().setPrompt(bundleId, "amongst her friends she was considered beautiful");
    EXPECT_EQ(corpus->sessions().bundle(bundleId).prompt,
              "amongst her friends she was considered beautiful");
    corpus->sessions().setPrompt(bundleId, "");
    EXPECT_EQ(corpus->sessions().bundle(bundleId).prompt, "");
    EXPECT_EQ(errorKindOf([&] { corpus->sessions().setPrompt(bundleId + 99, "x"); }),
              schema::ErrorKind::kNotFound);
}

TEST_F(SessionStoreTest, DuplicateBundleInASessionIsAConflict) {
    EXPECT_EQ(errorKindOf([&] { addBundle("msajc003", 10); }), ErrorKind::kConflict);
}

TEST_F(SessionStoreTest, BundleWithoutPositiveRateOrChannelsIsRefused) {
    schema::Bundle b = corpus->sessions().bundle(bundleId);
    b.name = "other";
    b.sampleRate = 0;
    EXPECT_EQ(errorKindOf([&] { corpus->sessions().addBundle(b); }), ErrorKind::kInvalidArgument);
    b.sampleRate = 16000;
    b.channels = 0;
    EXPECT_EQ(errorKindOf([&] { corpus->sessions().addBundle(b); }), ErrorKind::kInvalidArgument);
}

TEST_F(SessionStoreTest, BundleInAnUnknownSessionIsNotFound) {
    schema::Bundle b = corpus->sessions().bundle(bundleId);
    b.name = "other";
    b.sessionId = 999;
    EXPECT_EQ(errorKindOf([&] { corpus->sessions().addBundle(b); }), ErrorKind::kNotFound);
}

TEST_F(SessionStoreTest, EmbeddedMediaBytesComeBack) {
    schema::Bundle b = corpus->sessions().bundle(bundleId);
    b.name = "embedded";
    b.media.embedded = true;
    b.media.path.clear();
    const std::vector<std::uint8_t> bytes{'R', 'I', 'F', 'F', 0, 1, 2};
    const auto id = corpus->sessions().addBundle(b, bytes);
    EXPECT_TRUE(corpus->sessions().bundle(id).media.embedded);
    EXPECT_EQ(corpus->sessions().embeddedMedia(id), bytes);
    EXPECT_TRUE(corpus->sessions().embeddedMedia(bundleId).empty());
}

TEST_F(SessionStoreTest, BundlesListBySessionAndName) {
    addBundle("b", 10);
    addBundle("a", 10);
    schema::Session other;
    other.name = "0001";
    const auto otherId = corpus->sessions().addSession(other);
    schema::Bundle b = corpus->sessions().bundle(bundleId);
    b.sessionId = otherId;
    corpus->sessions().addBundle(b);
    const auto all = corpus->sessions().bundles();
    ASSERT_EQ(all.size(), 4u);
    EXPECT_EQ(all[0].name, "a");
    EXPECT_EQ(all[3].sessionName, "0001");
    EXPECT_EQ(corpus->sessions().bundles(otherId).size(), 1u);
}

TEST_F(SessionStoreTest, RemovedBundleIsGoneAndUnknownOneIsNotFound) {
    corpus->sessions().removeBundle(bundleId);
    EXPECT_TRUE(corpus->sessions().bundles().empty());
    EXPECT_EQ(errorKindOf([&] { corpus->sessions().removeBundle(bundleId); }),
              ErrorKind::kNotFound);
}

}  // namespace
}  // namespace prosodb::db
