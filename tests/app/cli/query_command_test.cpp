// tests/app/cli/query_command_test.cpp: `prosodb query` and `prosodb requery` end to end on ae.
#include <filesystem>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/support/cli_runner.h"
#include "tests/support/temp_dir.h"

namespace prosodb {
namespace {

using testing::runCli;

class QueryCliTest : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        const auto ae = testing::sharedData() / "emu-ae/ae_emuDB";
        if (testing::sharedData().empty() || !std::filesystem::exists(ae)) return;
        s_dir = std::make_unique<testing::TempDir>();
        s_corpus = (*s_dir / "ae.prosodb").string();
        if (runCli({"init", s_corpus}).exitCode != 0 ||
            runCli({"import", "emudb", s_corpus, ae.string(), "--no-tracks"}).exitCode != 0) {
            s_dir.reset();
        }
    }
    static void TearDownTestSuite() { s_dir.reset(); }
    void SetUp() override {
        if (!s_dir) GTEST_SKIP() << "needs ../shared/data/emu-ae/ae_emuDB, which is not there";
    }
    static inline std::unique_ptr<testing::TempDir> s_dir;
    static inline std::string s_corpus;
};

TEST_F(QueryCliTest, CsvHasTheHeaderRowAndOneLinePerHit) {
    const auto r = runCli({"query", s_corpus, "[[Phonetic == N -> Phonetic == s] -> Phonetic == t]",
                           "--format", "csv"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(r.out,
              "labels,start,end,session,bundle,start_item_id,end_item_id,level,attribute,start_"
              "item_seq_idx,"
              "end_item_seq_idx,type,sample_start,sample_end,sample_rate\n"
              "N->s->t,426.675,596.675,0000,msajc003,150,152,Phonetic,Phonetic,4,6,SEGMENT,8534,"
              "11933,20000\n");
}

TEST_F(QueryCliTest, TsvSeparatesWithTabs) {
    const auto r = runCli({"query", s_corpus, "Text == amongst", "--format", "tsv"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("amongst\t187.425\t674."
                         "175\t0000\tmsajc003\t2\t2\tWord\tText\t1\t1\tITEM\t3749\t13483\t20000\n"),
              std::string::npos)
        << r.out;
}

TEST_F(QueryCliTest, JsonKeepsEmuRsColumnOrder) {
    const auto r =
        runCli({"query", s_corpus, "Tone == L%", "--format", "json", "--bundle", "msajc003"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto rows = nlohmann::ordered_json::parse(r.out);
    ASSERT_EQ(rows.size(), 1u);
    EXPECT_EQ(rows[0].begin().key(), "labels");
    EXPECT_EQ(rows[0]["start_item_id"], 187);
    EXPECT_EQ(rows[0]["sample_start"], 51553);
    EXPECT_EQ(rows[0]["end"], 0.0);
    EXPECT_EQ(rows[0]["type"], "EVENT");
}

TEST_F(QueryCliTest, NoTimesPrintsNa) {
    const auto r = runCli({"query", s_corpus, "Text == amongst", "--format", "csv", "--no-times"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("amongst,NA,NA,0000"), std::string::npos) << r.out;
}

TEST_F(QueryCliTest, SyntaxErrorExitsOneAndPointsAtTheCharacter) {
    const auto r = runCli({"query", s_corpus, "[Syllable == S ^ Phonetik == s]"});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_TRUE(r.out.empty());
    EXPECT_NE(
        r.err.find("prosodb: error: query, character 18: unknown level attribute name 'Phonetik'"),
        std::string::npos)
        << r.err;
    EXPECT_NE(r.err.find("\n  [Syllable == S ^ Phonetik == s]\n                   ^"),
              std::string::npos)
        << r.err;
}

TEST_F(QueryCliTest, UnknownFormatIsBadUsage) {
    EXPECT_EQ(runCli({"query", s_corpus, "Phonetic == n", "--format", "xml"}).exitCode, 2);
}

TEST_F(QueryCliTest, RequerySeqPrintsTheWidenedChains) {
    const auto r = runCli({"requery", s_corpus, "[Phoneme == n -> Phoneme == t]", "--seq", "-2,5",
                           "--format", "csv"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("\nl->@->n->t->l,"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("\ns->@->n->t->ei,"), std::string::npos) << r.out;
}

TEST_F(QueryCliTest, RequeryOutOfBoundsFailsOrGivesNaRows) {
    EXPECT_EQ(runCli({"requery", s_corpus, "Text == amongst", "--seq", "-1"}).exitCode, 1);
    const auto r = runCli({"requery", s_corpus, "Text == amongst", "--seq", "-1",
                           "--ignore-out-of-bounds", "--format", "csv"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("\nNA,NA,NA,NA,NA,NA,NA,NA,NA,NA,NA,NA,NA,NA,NA\n"), std::string::npos)
        << r.out;
}

TEST_F(QueryCliTest, RequeryHierCollapsesOrNot) {
    const auto r =
        runCli({"requery", s_corpus, "Text == amongst", "--hier", "Syllable", "--format", "csv"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("\nW->S,"), std::string::npos) << r.out;
    const auto split = runCli({"requery", s_corpus, "Text == amongst", "--hier", "Syllable",
                               "--no-collapse", "--format", "csv"});
    ASSERT_EQ(split.exitCode, 0) << split.err;
    EXPECT_NE(split.out.find("\nW,"), std::string::npos) << split.out;
    EXPECT_NE(split.out.find("\nS,"), std::string::npos) << split.out;
}

TEST_F(QueryCliTest, RequeryNeedsSeqOrHierButNotBoth) {
    EXPECT_EQ(runCli({"requery", s_corpus, "Text == amongst"}).exitCode, 2);
    EXPECT_EQ(
        runCli({"requery", s_corpus, "Text == amongst", "--seq", "1", "--hier", "Word"}).exitCode,
        2);
    EXPECT_EQ(runCli({"requery", s_corpus, "Text == amongst", "--seq", "x"}).exitCode, 1);
}

}  // namespace
}  // namespace prosodb
