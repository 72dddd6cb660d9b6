// tests/app/analysis/parameter_impact_test.cpp: parameter impact ranks on a synthesised corpus:
// varied parameters above still ones, per-word ranks, the CLI layouts.
#include "app/analysis/parameter_impact.h"

#include <numeric>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "schema/error.h"
#include "tests/app/analysis/viseme_corpus.h"
#include "tests/support/cli_runner.h"
#include "tests/support/temp_dir.h"

namespace prosodb {
namespace {

class ParameterImpactTest : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        dir = new testing::TempDir;
        path = new std::filesystem::path(*dir / "v.prosodb");
        testing::VisemeCorpusOptions o;
        o.conditions = {"normal"};
        testing::buildVisemeCorpus(*path, o);
    }
    static void TearDownTestSuite() {
        delete path;
        delete dir;
    }

    static const analysis::ParameterImpactEntry& entry(const analysis::ParameterImpact& r,
                                                       const std::string& name) {
        for (const auto& e : r.parameters) {
            if (e.name == name) return e;
        }
        throw std::runtime_error("no parameter " + name);
    }

    static testing::TempDir* dir;
    static std::filesystem::path* path;
};

testing::TempDir* ParameterImpactTest::dir = nullptr;
std::filesystem::path* ParameterImpactTest::path = nullptr;

// The synthesis table moves OPEN_JAW in every phoneme and never touches the platysma.
TEST_F(ParameterImpactTest, AVariedParameterRanksAboveOneThatWasNot) {
    const auto r = analysis::parameterImpact(*path, "Word =~ .*");
    const auto& jaw = entry(r, "OPEN_JAW");
    const auto& platysma = entry(r, "L_PLATYSMA");
    EXPECT_LT(jaw.rank, platysma.rank);
    EXPECT_EQ(jaw.rank, 1.0);
    EXPECT_GT(jaw.impactMm, 1.0);
    EXPECT_EQ(platysma.impactMm, 0.0);
    EXPECT_EQ(platysma.values.sd, 0.0);
    EXPECT_EQ(r.hits, 6u);
    EXPECT_GT(r.frames, 6u * 40u);
}

TEST_F(ParameterImpactTest, RanksArePermutationsWithTiesSharingTheirAverage) {
    const auto r = analysis::parameterImpact(*path, "Word =~ .*");
    ASSERT_EQ(r.parameters.size(), 19u);
    double sum = 0, shares = 0;
    for (const auto& e : r.parameters) {
        sum += e.rank;
        shares += e.sharePercent;
    }
    EXPECT_DOUBLE_EQ(sum, 190.0);  // 1 + 2 + ... + 19.
    EXPECT_NEAR(shares, 100.0, 1e-9);
    // Never moved (the table has no target for them): tied, sharing the mean of their places.
    EXPECT_EQ(entry(r, "L_PLATYSMA").rank, entry(r, "R_PLATYSMA").rank);
    EXPECT_GT(entry(r, "L_PLATYSMA").rank, 12.0);
    for (std::size_t i = 1; i < r.parameters.size(); ++i)
        EXPECT_LE(r.parameters[i - 1].rank, r.parameters[i].rank);
}

TEST_F(ParameterImpactTest, EachWordHasItsOwnRanksAndTheirAverage) {
    const auto r = analysis::parameterImpact(*path, "Word == sofa | become");
    ASSERT_EQ(r.labels, (std::vector<std::string>{"become", "sofa"}));
    const auto& orb = entry(r, "ORB_ORIS");
    const auto& ris = entry(r, "L_RIS");
    ASSERT_EQ(orb.labelRanks.size(), 2u);
    // sofa's rounded OW moves the orbicularis, become's IH spreads the lips (RIS), not the reverse.
    EXPECT_LT(orb.labelRanks[1], orb.labelRanks[0]);
    EXPECT_LT(ris.labelRanks[0], ris.labelRanks[1]);
    EXPECT_DOUBLE_EQ(orb.averageRank, (orb.labelRanks[0] + orb.labelRanks[1]) / 2);
}

TEST_F(ParameterImpactTest, AQueryWithoutFittedFramesIsNotFound) {
    EXPECT_THROW(analysis::parameterImpact(*path, "Phoneme == QQ"), schema::Error);
}

TEST_F(ParameterImpactTest, TheCliStatesItsMethodInEveryFormat) {
    const auto table = testing::runCli({"impact", path->string(), "Word =~ .*"});
    ASSERT_EQ(table.exitCode, 0) << table.err;
    EXPECT_EQ(table.out.rfind("method: one-at-a-time ablation", 0), 0u) << table.out;
    EXPECT_NE(table.out.find("OPEN_JAW"), std::string::npos);
    const auto csv = testing::runCli({"impact", path->string(), "Word =~ .*", "--format", "csv"});
    ASSERT_EQ(csv.exitCode, 0) << csv.err;
    EXPECT_EQ(csv.out.substr(0, csv.out.find('\n')).substr(0, 44),
              "method,rank,k,parameter,impact_mm,share_perc");
    EXPECT_NE(csv.out.find("\nablation-about-mean,1,0,OPEN_JAW,"), std::string::npos) << csv.out;
    EXPECT_EQ(std::count(csv.out.begin(), csv.out.end(), '\n'), 20);
    const auto jsonRun =
        testing::runCli({"impact", path->string(), "Word =~ .*", "--format", "json"});
    ASSERT_EQ(jsonRun.exitCode, 0) << jsonRun.err;
    const auto j = nlohmann::json::parse(jsonRun.out);
    EXPECT_EQ(j["method"], "ablation-about-mean");
    EXPECT_EQ(j["parameters"].size(), 19u);
    EXPECT_EQ(j["parameters"][0]["name"], "OPEN_JAW");
    EXPECT_EQ(j["labels"].size(), 6u);
}

TEST_F(ParameterImpactTest, AMissingQueryIsAUsageError) {
    EXPECT_EQ(testing::runCli({"impact", path->string()}).exitCode, 2);
}

}  // namespace
}  // namespace prosodb
