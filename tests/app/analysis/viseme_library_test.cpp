// tests/app/analysis/viseme_library_test.cpp: viseme libraries from a synthesised corpus with a
// known stress effect, their JSON and CSV layouts and the CLI.
#include "app/analysis/viseme_library.h"

#include <cmath>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "app/analysis/viseme_library_json.h"
#include "fitting/rig_fit.h"
#include "schema/error.h"
#include "tests/app/analysis/viseme_corpus.h"
#include "tests/support/cli_runner.h"
#include "tests/support/temp_dir.h"

namespace prosodb {
namespace {

using analysis::VisemeGrouping;

class VisemeLibraryTest : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        dir = new testing::TempDir;
        path = new std::filesystem::path(*dir / "v.prosodb");
        testing::buildVisemeCorpus(*path);
    }
    static void TearDownTestSuite() {
        delete path;
        delete dir;
    }

    static analysis::VisemeLibrary build(VisemeGrouping grouping,
                                         const std::string& query = "Phoneme =~ .*") {
        analysis::VisemeLibraryOptions o;
        o.grouping = grouping;
        o.query = query;
        return analysis::buildVisemeLibrary(*path, o);
    }

    static const analysis::VisemeGroup& group(const analysis::VisemeLibrary& lib,
                                              const std::string& key) {
        for (const auto& g : lib.groups) {
            if (g.key == key) return g;
        }
        throw std::runtime_error("no group " + key);
    }

    static testing::TempDir* dir;
    static std::filesystem::path* path;
};

testing::TempDir* VisemeLibraryTest::dir = nullptr;
std::filesystem::path* VisemeLibraryTest::path = nullptr;

// AH1 tokens: above, become, butter, judgment; AH0: about, above, judgment, sofa; each in the
// three sessions (scales 0.9, 1, 1.1, mean 1, sd 0.1). So AH1's jaw is 0.4 × 1.2 = 0.48 with
// sd 0.48 √(0.08 / 11), AH0's 0.4 × 0.8 = 0.32; the neighbours pull a midpoint by < 0.1%.
TEST_F(VisemeLibraryTest, StressedAhOpensTheJawByTheSynthesisedFactor) {
    const auto lib = build(VisemeGrouping::kPhonemeStress);
    const auto& stressed = group(lib, "AH1");
    const auto& unstressed = group(lib, "AH0");
    EXPECT_EQ(stressed.n, 12u);
    EXPECT_EQ(unstressed.n, 12u);
    ASSERT_EQ(stressed.stress, 1);
    EXPECT_NEAR(stressed.midpoint[0].mean, 0.48, 0.002);
    EXPECT_NEAR(unstressed.midpoint[0].mean, 0.32, 0.002);
    EXPECT_NEAR(stressed.midpoint[0].mean / unstressed.midpoint[0].mean, 1.5, 0.01);
    EXPECT_NEAR(stressed.midpoint[0].sd, 0.48 * std::sqrt(0.08 / 11.0),
                0.002);  // Scales 0.9, 1, 1.1 × 4 words; divisor n − 1.
    EXPECT_NEAR(stressed.midpoint[12].mean, 0.12, 0.001);  // DEP_INF 0.1 × 1.2.
}

TEST_F(VisemeLibraryTest, GroupingByPhonemePoolsTheStresses) {
    const auto lib = build(VisemeGrouping::kPhoneme);
    const auto& ah = group(lib, "AH");
    EXPECT_EQ(ah.n, 24u);
    EXPECT_FALSE(ah.stress.has_value());
    EXPECT_NEAR(ah.midpoint[0].mean, 0.40, 0.002);
    EXPECT_EQ(group(lib, "B").n, 12u);  // about, above, become, butter × 3.
}

TEST_F(VisemeLibraryTest, GroupingByConditionSeparatesTheSessions) {
    const auto lib = build(VisemeGrouping::kPhonemeStressCondition);
    const auto& loud = group(lib, "AH1/loud");
    EXPECT_EQ(loud.n, 4u);
    EXPECT_EQ(loud.condition, "loud");
    EXPECT_NEAR(loud.midpoint[0].mean, 0.48 * 1.1, 0.002);
    EXPECT_NEAR(group(lib, "AH1/soft").midpoint[0].mean, 0.48 * 0.9, 0.002);
    EXPECT_LT(loud.midpoint[0].sd, 0.002);
}

TEST_F(VisemeLibraryTest, TheTrajectoryHasNPointsWithTheMidpointInTheMiddle) {
    const auto lib = build(VisemeGrouping::kPhonemeStress);
    const auto& g = group(lib, "AH1");
    ASSERT_EQ(g.trajectory.size(), 11u);
    EXPECT_NEAR(g.trajectory[5][0].mean, g.midpoint[0].mean, 1e-12);
    // At the segment's edges the blend is halfway to the neighbours: far less open.
    EXPECT_LT(g.trajectory[0][0].mean, 0.8 * g.midpoint[0].mean);
    EXPECT_LT(g.trajectory[10][0].mean, 0.8 * g.midpoint[0].mean);
}

TEST_F(VisemeLibraryTest, TheCovarianceIsSymmetricWithTheVariancesOnItsDiagonal) {
    const auto lib = build(VisemeGrouping::kPhonemeStress);
    const auto& g = group(lib, "AH1");
    EXPECT_EQ(g.covarianceN, 12u);
    EXPECT_NEAR(g.covariance[0][0], g.midpoint[0].sd * g.midpoint[0].sd, 1e-12);
    EXPECT_EQ(g.covariance[0][12], g.covariance[12][0]);
    // Jaw and DEP_INF scale together with the condition: correlation near 1.
    EXPECT_GT(g.covariance[0][12] / std::sqrt(g.covariance[0][0] * g.covariance[12][12]), 0.99);
}

TEST_F(VisemeLibraryTest, ProvenanceNamesTheCorpusTheFitsAndTheRig) {
    const auto lib = build(VisemeGrouping::kPhoneme);
    db::Corpus corpus = db::Corpus::open(*path, db::OpenMode::kReadOnly);
    EXPECT_EQ(lib.corpusUuid, corpus.meta().uuid);
    EXPECT_EQ(lib.fits.size(), 18u);
    EXPECT_EQ(lib.fits[0].method, "lm");
    EXPECT_EQ(lib.fits[0].rigName, "default");
    EXPECT_EQ(lib.fits[0].rigSha256.size(), 64u);
    EXPECT_EQ(lib.created.size(), 20u);  // 2026-12-12T22:00:00Z
    EXPECT_EQ(lib.hits, 120u);           // (28 phonemes + 12 pauses) × 3 sessions.
    EXPECT_EQ(lib.hitsWithoutFit, 0u);
}

TEST_F(VisemeLibraryTest, TheLibraryAsATableHasTheMidpointMeansAsTargets) {
    const auto lib = build(VisemeGrouping::kPhonemeStress);
    const fitting::VisemeTable table =
        analysis::visemeTableFromLibrary(lib.groups, testing::visemeTestTable(), lib.grouping);
    ASSERT_TRUE(table.phonemes.count("AH1"));
    EXPECT_EQ(table.phonemes.at("AH1").target[0], group(lib, "AH1").midpoint[0].mean);
    EXPECT_EQ(table.phonemes.at("AH1").dominance[0].thetaBefore, 60.0);  // From the base's AH.
    EXPECT_EQ(table.stressScale[1], 1.0);  // Stress is measured, not modelled again.
}

TEST_F(VisemeLibraryTest, AQueryWithoutHitsIsNotFound) {
    EXPECT_THROW(build(VisemeGrouping::kPhoneme, "Phoneme == QQ"), schema::Error);
}

// A copy of the corpus where s_loud/about has no fit and s_loud/sofa's fit solved no frame.
TEST_F(VisemeLibraryTest, HitsWithoutAFitAreCountedAndUnsolvedFramesAreMissing) {
    const auto copy = *dir / "gaps.prosodb";
    std::filesystem::copy_file(*path, copy, std::filesystem::copy_options::overwrite_existing);
    {
        db::Corpus corpus = db::Corpus::open(copy);
        for (const char* name : {"about", "sofa"}) {
            const auto bundle = corpus.sessions().findBundle("s_loud", name);
            ASSERT_TRUE(bundle.has_value());
            const auto take = corpus.takes().list(bundle->id).front();
            const auto summary = corpus.fits().list(take.id).front();
            schema::Fit fit = corpus.fits().get(summary.id);
            corpus.fits().remove(summary.id);
            if (std::string(name) == "about") continue;
            fit.id = 0;
            std::fill(fit.outcomes.begin(), fit.outcomes.end(),
                      static_cast<std::uint8_t>(fitting::FitOutcome::kNoMarkers));
            std::fill(fit.values.begin(), fit.values.end(), std::nan(""));
            corpus.fits().add(fit);
        }
    }
    analysis::VisemeLibraryOptions o;
    o.grouping = VisemeGrouping::kPhonemeStress;
    const auto lib = analysis::buildVisemeLibrary(copy, o);
    EXPECT_EQ(lib.hitsWithoutFit, 6u);  // about's 4 phonemes and 2 pauses.
    const auto& ah0 = group(lib, "AH0");
    EXPECT_EQ(ah0.n, 11u);              // about/loud is out, sofa/loud is in ...
    EXPECT_EQ(ah0.midpoint[0].n, 10u);  // ... without values.
    EXPECT_EQ(ah0.covarianceN, 10u);
    EXPECT_NEAR(ah0.midpoint[0].mean, 0.32 * (4 * 0.9 + 4 * 1.0 + 2 * 1.1) / 10, 0.002);
}

TEST(VisemeLibraryUnfitted, ACorpusWithoutFitsSaysToRunFit) {
    testing::TempDir dir;
    testing::VisemeCorpusOptions o;
    o.conditions = {"normal"};
    o.fitted = false;
    testing::buildVisemeCorpus(dir / "u.prosodb", o);
    try {
        analysis::buildVisemeLibrary(dir / "u.prosodb");
        FAIL() << "no error";
    } catch (const schema::Error& e) {
        EXPECT_EQ(e.kind(), schema::ErrorKind::kNotFound);
        EXPECT_NE(std::string(e.what()).find("prosodb fit"), std::string::npos) << e.what();
    }
}

TEST(VisemeGroupingTest, NamesRoundTripAndUnknownNamesAreRefused) {
    for (auto g : {VisemeGrouping::kPhoneme, VisemeGrouping::kPhonemeStress,
                   VisemeGrouping::kPhonemeCondition, VisemeGrouping::kPhonemeStressCondition})
        EXPECT_EQ(analysis::visemeGroupingFromName(analysis::visemeGroupingName(g)), g);
    EXPECT_FALSE(analysis::visemeGroupingFromName("stress").has_value());
    EXPECT_EQ(analysis::visemeGroupKey("AH", 1, "loud", VisemeGrouping::kPhonemeStressCondition),
              "AH1/loud");
    EXPECT_EQ(analysis::visemeGroupKey("B", -1, "loud", VisemeGrouping::kPhonemeStress), "B");
}

TEST_F(VisemeLibraryTest, TheJsonLayoutHasItsVersionProvenanceAndArrays) {
    const auto r =
        testing::runCli({"visemes", path->string(), "--by", "phoneme+stress", "--points", "5"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["format"], "prosodb-viseme-library");
    EXPECT_EQ(j["version"], 1);
    EXPECT_EQ(j["grouping"], "phoneme+stress");
    EXPECT_EQ(j["parameters"].size(), 19u);
    EXPECT_EQ(j["parameters"][0], "OPEN_JAW");
    EXPECT_FALSE(j["corpus"]["uuid"].get<std::string>().empty());
    EXPECT_EQ(j["rigs"][0]["name"], "default");
    EXPECT_EQ(j["fits"][0]["settings"]["method"], "lm");
    EXPECT_EQ(j["times_norm"].size(), 5u);
    const auto& ah1 = *std::find_if(j["groups"].begin(), j["groups"].end(),
                                    [](const auto& g) { return g["key"] == "AH1"; });
    EXPECT_EQ(ah1["stress"], 1);
    EXPECT_TRUE(ah1["condition"].is_null());
    EXPECT_EQ(ah1["n"], 12);
    EXPECT_EQ(ah1["midpoint"]["mean"].size(), 19u);
    EXPECT_NEAR(ah1["midpoint"]["mean"][0].get<double>(), 0.48, 0.002);
    EXPECT_EQ(ah1["trajectory"]["mean"].size(), 5u);
    EXPECT_EQ(ah1["trajectory"]["mean"][0].size(), 19u);
    EXPECT_EQ(ah1["covariance"]["matrix"].size(), 19u);
    EXPECT_EQ(ah1["covariance"]["matrix"][3].size(), 19u);
}

TEST_F(VisemeLibraryTest, CsvHasOneRowPerGroupAndParameter) {
    const auto out = *dir / "lib.csv";
    const auto r = testing::runCli(
        {"visemes", path->string(), "--format", "csv", "--points", "3", "-o", out.string()});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    std::ifstream in(out);
    std::string header, line;
    std::getline(in, header);
    EXPECT_EQ(header.substr(0, 72),
              "key,phoneme,stress,condition,n,parameter,mid_mean,mid_sd,mid_n,traj_0,tr");
    EXPECT_NE(header.find(",traj_2,cov_OPEN_JAW,"), std::string::npos);
    std::size_t rows = 0;
    bool sawAh = false;
    while (std::getline(in, line)) {
        ++rows;
        const std::string prefix = "AH,AH,NA,NA,24,OPEN_JAW,";
        if (line.rfind(prefix, 0) == 0) {
            sawAh = true;
            EXPECT_NEAR(std::stod(line.substr(prefix.size())), 0.4, 0.002) << line;
        }
    }
    EXPECT_TRUE(sawAh);
    EXPECT_EQ(rows % 19, 0u);
}

TEST_F(VisemeLibraryTest, AnUnknownGroupingIsAUsageError) {
    const auto r = testing::runCli({"visemes", path->string(), "--by", "stress"});
    EXPECT_EQ(r.exitCode, 2) << r.err;
}

}  // namespace
}  // namespace prosodb
