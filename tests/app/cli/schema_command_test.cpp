// tests/app/cli/schema_command_test.cpp: `prosodb schema` end to end on a fresh import of ae:
// the walk-through (a label group, an EVENT level linked from Intonational, a Word
// attribute, export emudb and back), legal labels against set-label, undo, and refusals.
#include <filesystem>
#include <fstream>
#include <set>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/support/cli_runner.h"
#include "tests/support/temp_dir.h"

namespace prosodb {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using testing::runCli;

class SchemaCliTest : public ::testing::Test {
protected:
    void SetUp() override {
        const auto ae = testing::sharedData() / "emu-ae/ae_emuDB";
        if (testing::sharedData().empty() || !fs::exists(ae)) {
            GTEST_SKIP() << "needs ../shared/data/emu-ae/ae_emuDB, which is not there";
        }
        corpus = (dir / "ae.prosodb").string();
        ASSERT_EQ(runCli({"init", corpus}).exitCode, 0);
        ASSERT_EQ(runCli({"import", "emudb", corpus, ae.string(), "--no-tracks"}).exitCode, 0);
    }

    testing::CliResult schema(std::vector<std::string> args) {
        args.insert(args.begin(), {"schema", corpus});
        return runCli(args);
    }

    json config() {
        const auto r = schema({"--format", "json"});
        EXPECT_EQ(r.exitCode, 0) << r.err;
        return json::parse(r.out);
    }

    static const json* level(const json& config, const std::string& name) {
        for (const json& l : config["levelDefinitions"]) {
            if (l["name"] == name) return &l;
        }
        return nullptr;
    }

    std::size_t rows(const std::string& file, const std::string& eql) {
        const auto r = runCli({"query", file, eql, "--format", "json"});
        EXPECT_EQ(r.exitCode, 0) << r.err;
        return json::parse(r.out).size();
    }

    testing::TempDir dir;
    std::string corpus;
};

TEST_F(SchemaCliTest, TheJsonFormIsEmuDbsDbConfigVocabulary) {
    const json c = config();
    ASSERT_TRUE(c.contains("levelDefinitions"));
    ASSERT_TRUE(c.contains("linkDefinitions"));
    ASSERT_TRUE(c.contains("labelGroups"));
    ASSERT_TRUE(c.contains("ssffTrackDefinitions"));
    EXPECT_FALSE(c.contains("EMUwebAppConfig"));
    const json* phonetic = level(c, "Phonetic");
    ASSERT_TRUE(phonetic);
    EXPECT_EQ((*phonetic)["type"], "SEGMENT");
    EXPECT_EQ((*phonetic)["attributeDefinitions"][0]["labelGroups"][0]["name"], "vowel");
    EXPECT_EQ(c["linkDefinitions"][0]["superlevelName"], "Utterance");
    const auto table = schema({});
    ASSERT_EQ(table.exitCode, 0) << table.err;
    EXPECT_NE(table.out.find("Phonetic      SEGMENT    253"), std::string::npos) << table.out;
    EXPECT_NE(table.out.find("Phoneme       Phonetic      MANY_TO_MANY"), std::string::npos);
}

TEST_F(SchemaCliTest, AGroupAnEventLevelAndAWordAttributeReachTheExportedEmuDbAndComeBack) {
    ASSERT_EQ(schema({"add-label-group", "Phonetic", "front", "i:", "I", "e:", "E"}).exitCode, 0);
    const std::size_t front = rows(corpus, "Phonetic == front");
    EXPECT_EQ(front, rows(corpus, "Phonetic == i:|I|e:|E"));
    EXPECT_GT(front, 0u);
    ASSERT_EQ(schema({"add-level", "Break", "--type", "EVENT"}).exitCode, 0);
    ASSERT_EQ(schema({"add-link", "Intonational", "Break"}).exitCode, 0);
    ASSERT_EQ(schema({"add-attribute", "Word", "Gloss"}).exitCode, 0);
    const auto add = runCli({"edit", corpus, "add-event", "--bundle", "msajc003", "--level",
                             "Break", "--to-sample", "20000", "4"});
    ASSERT_EQ(add.exitCode, 0) << add.err;
    EXPECT_EQ(rows(corpus, "[Intonational =~ .* ^ Break == 4]"), 1u);

    const fs::path out = dir / "out" / "ae2_emuDB";
    const auto exported = runCli({"export", "emudb", corpus, out.string(), "--no-tracks"});
    ASSERT_EQ(exported.exitCode, 0) << exported.err;
    std::ifstream in(out / "ae2_DBconfig.json");
    const json c = json::parse(in);
    const json* breaks = level(c, "Break");
    ASSERT_TRUE(breaks);
    EXPECT_EQ((*breaks)["type"], "EVENT");
    EXPECT_EQ(c["linkDefinitions"].back(), (json{{"type", "ONE_TO_MANY"},
                                                 {"superlevelName", "Intonational"},
                                                 {"sublevelName", "Break"}}));
    EXPECT_EQ((*level(c, "Word"))["attributeDefinitions"].back()["name"], "Gloss");
    EXPECT_EQ((*level(c, "Phonetic"))["attributeDefinitions"][0]["labelGroups"].back(),
              (json{{"name", "front"}, {"values", {"i:", "I", "e:", "E"}}}));

    const std::string again = (dir / "again.prosodb").string();
    ASSERT_EQ(runCli({"init", again}).exitCode, 0);
    const auto imported = runCli({"import", "emudb", again, out.string()});
    ASSERT_EQ(imported.exitCode, 0) << imported.err;
    EXPECT_EQ(rows(again, "Phonetic == front"), front);
    EXPECT_EQ(rows(again, "[Intonational =~ .* ^ Break == 4]"), 1u);
}

TEST_F(SchemaCliTest, LegalLabelsMakeAnIllegalSetLabelFailNamingTheSet) {
    const auto refused = schema({"set-legal-labels", "Tone", "H*", "L*"});
    EXPECT_EQ(refused.exitCode, 1);
    EXPECT_NE(refused.err.find("labels of Tone would not be legal"), std::string::npos)
        << refused.err;
    // Whatever ae holds, a set made of the labels it has is accepted.
    std::set<std::string> labels;
    const auto tones = runCli({"query", corpus, "Tone =~ .*", "--format", "json"});
    for (const json& row : json::parse(tones.out)) labels.insert(row["labels"].get<std::string>());
    std::vector<std::string> args{"set-legal-labels", "Tone:Tone"};
    args.insert(args.end(), labels.begin(), labels.end());
    ASSERT_EQ(schema(args).exitCode, 0);
    const auto illegal = runCli({"edit", corpus, "set-label", "--bundle", "msajc003", "--level",
                                 "Tone", "--item", "181", "Q*"});
    EXPECT_EQ(illegal.exitCode, 1);
    EXPECT_NE(illegal.err.find("label 'Q*' is not a legal label of Tone (legal: "),
              std::string::npos)
        << illegal.err;
    ASSERT_EQ(schema({"set-legal-labels", "Tone", "--clear"}).exitCode, 0);
    EXPECT_EQ(runCli({"edit", corpus, "set-label", "--bundle", "msajc003", "--level", "Tone",
                      "--item", "181", "Q*"})
                  .exitCode,
              0);
}

TEST_F(SchemaCliTest, EditUndoRevertsTheLastSchemaChangeAndTheLogNamesIt) {
    ASSERT_EQ(schema({"add-attribute", "Word", "Gloss"}).exitCode, 0);
    ASSERT_EQ(schema({"rename-level", "Foot", "Feet"}).exitCode, 0);
    const auto log = runCli({"edit", corpus, "log", "--format", "json"});
    const json entries = json::parse(log.out);
    ASSERT_EQ(entries.size(), 2u);
    EXPECT_EQ(entries[1]["operation"], "rename-level");
    EXPECT_EQ(entries[1]["change"], "renamed level Foot to Feet");
    const auto undo = runCli({"edit", corpus, "undo"});
    ASSERT_EQ(undo.exitCode, 0) << undo.err;
    EXPECT_TRUE(level(config(), "Foot"));
    EXPECT_FALSE(level(config(), "Feet"));
    EXPECT_EQ((*level(config(), "Word"))["attributeDefinitions"].back()["name"], "Gloss");
    EXPECT_EQ(rows(corpus, "Foot =~ .*"), 37u);
}

TEST_F(SchemaCliTest, RefusalsExitWithOneAClearMessageAndAnUnchangedCorpus) {
    const json before = config();
    struct Case {
        std::vector<std::string> args;
        std::string message;
    };
    const std::vector<Case> cases{
        {{"remove-level", "Phonetic"}, "level Phonetic holds 253 items"},
        {{"add-link", "Phonetic", "Word"}, "the link definitions form a cycle"},
        {{"add-link", "Word", "Nowhere"}, "no level Nowhere"},
        {{"add-attribute", "Nowhere", "Gloss"}, "no level Nowhere"},
        {{"rename-level", "Word", "Syllable"}, "a level Syllable exists already"},
        {{"remove-attribute", "Word", "Accent"}, "attribute Accent holds 54 labels"},
        {{"remove-link", "Word", "Syllable"}, "Word -> Syllable holds"},
        {{"add-label-group", "Phonetic", "vowel", "a"}, "has a label group vowel already"},
        {{"remove-label-group", "--global", "nothing"}, "has no label group nothing"},
        {{"autobuild-links", "Word", "Tone"}, "no link definition Word -> Tone"},
        {{"add-level", "Break", "--type", "POINT"}, ""},
    };
    for (const Case& c : cases) {
        const auto r = schema(c.args);
        EXPECT_NE(r.exitCode, 0) << c.args[0];
        EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args[0] << ": " << r.err;
    }
    EXPECT_EQ(config(), before);
    EXPECT_EQ(json::parse(runCli({"edit", corpus, "log", "--format", "json"}).out).size(), 0u);
}

TEST_F(SchemaCliTest, ForcedRemovalsAndAutobuildAreUndoneInTurn) {
    const std::size_t tones = rows(corpus, "[Syllable =~ .* ^ Tone =~ .*]");
    ASSERT_GT(tones, 0u);
    ASSERT_EQ(schema({"remove-link", "Syllable", "Tone", "--force"}).exitCode, 0);
    ASSERT_EQ(schema({"add-link", "Syllable", "Tone"}).exitCode, 0);
    const auto built = schema({"autobuild-links", "Syllable", "Tone"});
    ASSERT_EQ(built.exitCode, 0) << built.err;
    EXPECT_NE(built.err.find("linked Tone to Syllable by time"), std::string::npos) << built.err;
    EXPECT_GT(rows(corpus, "[Syllable =~ .* ^ Tone =~ .*]"), 0u);
    for (int i = 0; i < 3; ++i) ASSERT_EQ(runCli({"edit", corpus, "undo"}).exitCode, 0);
    EXPECT_EQ(rows(corpus, "[Syllable =~ .* ^ Tone =~ .*]"), tones);
    ASSERT_EQ(schema({"remove-level", "Tone", "--force"}).exitCode, 0);
    ASSERT_EQ(runCli({"edit", corpus, "undo"}).exitCode, 0);
    EXPECT_EQ(rows(corpus, "[Syllable =~ .* ^ Tone =~ .*]"), tones);
}

}  // namespace
}  // namespace prosodb
