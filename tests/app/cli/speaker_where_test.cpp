// tests/app/cli/speaker_where_test.cpp: --speaker-where on query, tracks, compare and vowels
// through the program, on a corpus of two speakers with metadata, and its errors.
#include <filesystem>
#include <fstream>
#include <set>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "app/analysis/speaker_filter.h"
#include "schema/error.h"
#include "tests/app/analysis/track_corpus.h"
#include "tests/support/cli_runner.h"
#include "tests/support/temp_dir.h"

namespace prosodb {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using testing::runCli;

// Speakers a (sex m, age 40) and b (sex f, age 35.5), sessions sa and sb with a bundle each
// holding i1, a1 and u0 and an fm track; session sn has a bundle but no speaker.
class SpeakerWhereCliTest : public ::testing::Test {
protected:
    void SetUp() override {
        path = dir / "s.prosodb";
        db::CreateOptions create;
        create.hierarchy = testing::phoneToneHierarchy();
        db::Corpus corpus = db::Corpus::create(path, create);
        for (const char* speaker : {"a", "b", ""}) {
            schema::Session session;
            session.name = std::string("s") + (*speaker ? speaker : "n");
            session.speakerName = speaker;
            const schema::RowId bundle = testing::addPhoneBundle(
                corpus, corpus.sessions().addSession(session), "b", 20000,
                {{"i1", 2000, 2000}, {"a1", 8000, 2000}, {"u0", 14000, 2000}});
            std::vector<double> fm;
            for (int k = 0; k < 100; ++k) {
                fm.push_back(k < 33 ? 300 : k < 66 ? 750 : 320);
                fm.push_back(k < 33 ? 2300 : k < 66 ? 1300 : 800);
            }
            testing::putTrack(corpus, bundle, "fm", 0.0, 100, fm, 2, "Hz");
        }
        const std::vector<schema::Speaker> metadata{{0, "a", R"({"sex":"m","age":40})"},
                                                    {0, "b", R"({"sex":"f","age":35.5})"}};
        corpus.sessions().setSpeakerMetadata(metadata, false);
    }
    // The sessions of the hits of a query's JSON output.
    static std::multiset<std::string> sessionsOf(const std::string& out) {
        std::multiset<std::string> sessions;
        for (const json& row : json::parse(out)) sessions.insert(row["session"].get<std::string>());
        return sessions;
    }
    testing::TempDir dir;
    fs::path path;
};

TEST_F(SpeakerWhereCliTest, QueryKeepsOnlyTheHitsOfTheMatchingSpeaker) {
    const auto r = runCli(
        {"query", path.string(), "Phone =~ .*", "--speaker-where", "sex=f", "--format", "json"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(sessionsOf(r.out), (std::multiset<std::string>{"sb", "sb", "sb"}));
}

TEST_F(SpeakerWhereCliTest, NumbersCompareAsNumbers) {
    const auto r = runCli(
        {"query", path.string(), "Phone == i1", "--speaker-where", "age=40.0", "--format", "json"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(sessionsOf(r.out), (std::multiset<std::string>{"sa"}));
    const auto fraction = runCli(
        {"query", path.string(), "Phone == i1", "--speaker-where", "age=35.5", "--format", "json"});
    ASSERT_EQ(fraction.exitCode, 0) << fraction.err;
    EXPECT_EQ(sessionsOf(fraction.out), (std::multiset<std::string>{"sb"}));
}

TEST_F(SpeakerWhereCliTest, AllConditionsMustHoldAndNameIsTheSpeakersName) {
    const auto both = runCli({"query", path.string(), "Phone == i1", "--speaker-where", "name=a",
                              "--speaker-where", "sex=m", "--format", "json"});
    ASSERT_EQ(both.exitCode, 0) << both.err;
    EXPECT_EQ(sessionsOf(both.out), (std::multiset<std::string>{"sa"}));
    const auto none = runCli({"query", path.string(), "Phone == i1", "--speaker-where", "name=a",
                              "--speaker-where", "sex=f", "--format", "json"});
    ASSERT_EQ(none.exitCode, 0) << none.err;
    EXPECT_TRUE(sessionsOf(none.out).empty()) << none.out;
}

TEST_F(SpeakerWhereCliTest, WithoutTheOptionEverySessionIsKept) {
    const auto r = runCli({"query", path.string(), "Phone == i1", "--format", "json"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(sessionsOf(r.out), (std::multiset<std::string>{"sa", "sb", "sn"}));
}

TEST_F(SpeakerWhereCliTest, TracksKeepsOnlyTheFramesOfTheMatchingSpeaker) {
    const auto r = runCli({"tracks", path.string(), "Phone == i1", "--track", "fm", "--cut", "0.5",
                           "--speaker-where", "sex=m", "--format", "json"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const json frames = json::parse(r.out);
    ASSERT_EQ(frames.size(), 1u) << r.out;
    EXPECT_EQ(frames[0]["session"], "sa");
}

TEST_F(SpeakerWhereCliTest, CompareCountsOnlyTheMatchingSpeakersHits) {
    const auto r = runCli({"compare", path.string(), "Phone == i1", "Phone == a1", "--measure",
                           "duration", "--speaker-where", "sex=f", "--format", "json"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const json j = json::parse(r.out);
    ASSERT_EQ(j["groups"].size(), 2u) << r.out;
    EXPECT_EQ(j["groups"][0]["n"], 1);
    EXPECT_EQ(j["groups"][1]["n"], 1);
}

TEST_F(SpeakerWhereCliTest, VowelsGroupsOnlyTheMatchingSpeaker) {
    const auto r = runCli({"vowels", path.string(), "Phone == i1", "--by", "speaker",
                           "--speaker-where", "sex=m", "--format", "json"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const json j = json::parse(r.out);
    ASSERT_EQ(j["groups"].size(), 1u) << r.out;
    EXPECT_EQ(j["groups"][0]["n"], 1);
}

TEST_F(SpeakerWhereCliTest, AnUnknownKeyIsAnErrorNamingItAndTheKnownKeys) {
    const auto r = runCli({"query", path.string(), "Phone == i1", "--speaker-where", "dialect=x"});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("'dialect'"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("age, name, sex"), std::string::npos) << r.err;
    const auto tracks = runCli(
        {"tracks", path.string(), "Phone == i1", "--track", "fm", "--speaker-where", "dialect=x"});
    EXPECT_EQ(tracks.exitCode, 1);
    EXPECT_NE(tracks.err.find("'dialect'"), std::string::npos) << tracks.err;
}

TEST_F(SpeakerWhereCliTest, AConditionWithoutEqualsIsAUsageError) {
    for (const char* command : {"query", "vowels"}) {
        const auto r = runCli({command, path.string(), "Phone == i1", "--speaker-where", "sex"});
        EXPECT_EQ(r.exitCode, 2) << command;
        EXPECT_NE(r.err.find("KEY=VALUE"), std::string::npos) << r.err;
    }
    EXPECT_EQ(
        runCli({"compare", path.string(), "Phone == i1", "Phone == a1", "--speaker-where", "=f"})
            .exitCode,
        2);
}

TEST(SpeakerConditionTest, SplitsAtTheFirstEqualsSign) {
    const analysis::SpeakerCondition c = analysis::parseSpeakerCondition("dialect=a=b");
    EXPECT_EQ(c.key, "dialect");
    EXPECT_EQ(c.value, "a=b");
    EXPECT_THROW(analysis::parseSpeakerCondition("dialect"), schema::Error);
}

}  // namespace
}  // namespace prosodb
