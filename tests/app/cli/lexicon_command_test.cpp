// tests/app/cli/lexicon_command_test.cpp: `prosodb lexicon`, `prosodb coverage` and `prosodb
// inspect` on dictionaries, answers worked out by hand.
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/support/cli_runner.h"
#include "tests/support/temp_dir.h"

namespace prosodb {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using testing::runCli;

const std::string kFestival =
    (fs::path(PROSODB_FIXTURES) / "festival_small.cmu_dictionary").string();
const std::string kPlain = (fs::path(PROSODB_FIXTURES) / "plain_small.cmu_dictionary").string();
const fs::path kDebian = "/usr/share/festival/dicts/cmu/cmudict-0.4.out";

TEST(LexiconCliTest, TablePrintsPhonemesAndSyllablesOfEachWord) {
    const auto r = runCli({"lexicon", "about", "Marry", "--dictionary", kFestival});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(r.out,
              "word   variant  pos  phonemes     syllables\n"
              "about        1  -    AH0 B AW1 T  AH0 - B AW1 T\n"
              "Marry        1  -    M EH1 R IY0  M EH1 - R IY0\n");
}

TEST(LexiconCliTest, JsonListsEveryVariantWithSyllableStress) {
    const auto r = runCli({"lexicon", "a", "--dictionary", kFestival, "--format", "json"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const json j = json::parse(r.out);
    ASSERT_EQ(j.size(), 2u);
    EXPECT_EQ(j[0]["pos"], "dt");
    EXPECT_EQ(j[0]["phonemes"], json({"AH0"}));
    EXPECT_EQ(j[1]["pos"], "n");
    EXPECT_EQ(j[1]["variant"], 2);
    EXPECT_EQ(j[1]["stress"], json({1}));
}

TEST(LexiconCliTest, PlainDictionaryKeepsSecondaryStress) {
    const auto r = runCli({"lexicon", "greenhouse", "--dictionary", kPlain, "--format", "json"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const json j = json::parse(r.out);
    EXPECT_EQ(j[0]["syllables"], json({{"G", "R", "IY1", "N"}, {"HH", "AW2", "S"}}));
    EXPECT_EQ(j[0]["stress"], json({1, 2}));
}

TEST(LexiconCliTest, UnknownWordIsBadInputAfterTheKnownOnes) {
    const auto r = runCli({"lexicon", "about", "xyzzy", "--dictionary", kFestival});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.out.find("AH0 B AW1 T"), std::string::npos);
    EXPECT_NE(r.err.find("prosodb: error: lexicon: word not in the dictionary: xyzzy"),
              std::string::npos)
        << r.err;
}

TEST(LexiconCliTest, MalformedDictionaryNamesFileAndLine) {
    testing::TempDir dir;
    std::ofstream(dir / "bad.dict") << "ABOUT  AH0 B AW1 T\nBEE  B IY\n";
    const auto r = runCli({"lexicon", "about", "--dictionary", (dir / "bad.dict").string()});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("bad.dict:2: vowel 'IY' lacks its stress digit"), std::string::npos)
        << r.err;
}

TEST(LexiconCliTest, MissingDictionaryFileIsBadInput) {
    const auto r = runCli({"lexicon", "about", "--dictionary", "/nonexistent/cmudict"});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("/nonexistent/cmudict: no such dictionary file"), std::string::npos)
        << r.err;
}

TEST(LexiconCliTest, DefaultDictionaryIsDebiansFestlexCmu) {
    if (!fs::exists(kDebian))
        GTEST_SKIP() << "needs Debian's festlex-cmu (" << kDebian << "), which is not installed";
    const auto r = runCli({"lexicon", "judgment", "--format", "json"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const json j = json::parse(r.out);
    EXPECT_EQ(j[0]["phonemes"], json({"JH", "AH1", "JH", "M", "AH0", "N",
                                      "T"}));  // As the thesis's Appendix A lists it.
}

// The words are about, greenhouse, marry, ma’rry (the thesis's stress mark: counted as marry)
// and xyzzy (not in the dictionary): AH0 B AW1 T + G R IY1 N HH AW2 S + 2 × M EH1 R IY0.
class CoverageCliTest : public ::testing::Test {
protected:
    void SetUp() override {
        std::ofstream(dir / "words.txt") << "About greenhouse,\nmarry ma\xE2\x80\x99rry xyzzy\n";
    }
    json coverage(const std::string& dictionary) {
        const auto r = runCli({"coverage", (dir / "words.txt").string(), "--dictionary", dictionary,
                               "--format", "json"});
        EXPECT_EQ(r.exitCode, 0) << r.err;
        return json::parse(r.out);
    }
    testing::TempDir dir;
};

TEST_F(CoverageCliTest, CountsEveryPhonemeTokenOfTheFoundWords) {
    const json j = coverage(kPlain);
    EXPECT_EQ(j["tokens"], 5);
    EXPECT_EQ(j["found"], 4);
    EXPECT_EQ(j["phonemes"]["R"], 3);
    EXPECT_EQ(j["phonemes"]["M"], 2);
    EXPECT_EQ(j["phonemes"]["AW"], 2);
    EXPECT_EQ(j["phonemes"]["HH"], 1);
    std::size_t total = 0;
    for (const auto& [name, n] : j["phonemes"].items()) total += n.get<std::size_t>();
    EXPECT_EQ(total, 19u);
}

TEST_F(CoverageCliTest, SplitsVowelsByStress) {
    const json j = coverage(kPlain);
    EXPECT_EQ(j["vowel_stress"]["IY"], json({2, 1, 0}));
    EXPECT_EQ(j["vowel_stress"]["AW"], json({0, 1, 1}));
    EXPECT_EQ(j["vowel_stress"]["EH"], json({0, 2, 0}));
    EXPECT_EQ(j["vowel_stress"]["AH"], json({1, 0, 0}));
}

TEST_F(CoverageCliTest, FlagsPhonemesWithoutTokensAndListsUnknownWords) {
    const json j = coverage(kPlain);
    EXPECT_EQ(j["missing_phonemes"].size(), 27u);  // 39 minus the 12 the words use.
    EXPECT_EQ(j["missing_phonemes"][0], "AA");
    EXPECT_EQ(j["missing_phonemes"].back(), "ZH");
    EXPECT_EQ(j["out_of_dictionary"], json({"xyzzy"}));
}

TEST_F(CoverageCliTest, FestivalDictionaryHasNoSecondaryStress) {
    const json j = coverage(kFestival);
    EXPECT_EQ(j["vowel_stress"]["AW"], json({0, 2, 0}));
}

TEST_F(CoverageCliTest, TableFlagsPhonemesWithNoTokens) {
    const auto r = runCli({"coverage", (dir / "words.txt").string(), "--dictionary", kPlain});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("words: 5 tokens, 4 in the dictionary"), std::string::npos) << r.out;
    const std::size_t zh = r.out.find("\nZH ");
    ASSERT_NE(zh, std::string::npos) << r.out;
    EXPECT_EQ(r.out.substr(zh + 1, r.out.find('\n', zh + 1) - zh - 1),
              "ZH" + std::string(12, ' ') + "0  NO TOKENS");
    const std::size_t r3 = r.out.find("\nR ");
    EXPECT_EQ(r.out.substr(r3 + 1, r.out.find('\n', r3 + 1) - r3 - 1),
              "R" + std::string(13, ' ') + "3  ");  // The empty note column keeps its separator.
    EXPECT_NE(r.out.find("not in the dictionary (1): xyzzy"), std::string::npos) << r.out;
    EXPECT_NE(r.err.find("\"xyzzy\" is not in the dictionary"), std::string::npos) << r.err;
}

TEST(InspectDictionaryTest, InspectSummarisesBothForms) {
    auto r = runCli({"inspect", kFestival, "--format", "json"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    json j = json::parse(r.out);
    EXPECT_EQ(j["kind"], "cmu-dictionary");
    EXPECT_EQ(j["form"], "festival");
    EXPECT_EQ(j["entries"], 9);
    EXPECT_EQ(j["words"], 8);
    r = runCli({"inspect", kPlain, "--format", "json"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    j = json::parse(r.out);
    EXPECT_EQ(j["form"], "plain");
    EXPECT_EQ(j["syllables"],
              17);  // 2 + 2 + 2 + 2 + 2 + 2 + 1 + 4 (the 8 entries' syllables, by hand).
}

}  // namespace
}  // namespace prosodb
