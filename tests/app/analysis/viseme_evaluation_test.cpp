// tests/app/analysis/viseme_evaluation_test.cpp: leave-one-word-out evaluation on a synthesised
// corpus with a stress effect: every word reported, matching stress beats the other stress.
#include "app/analysis/viseme_evaluation.h"

#include <cmath>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "schema/error.h"
#include "tests/app/analysis/track_corpus.h"
#include "tests/app/analysis/viseme_corpus.h"
#include "tests/support/cli_runner.h"
#include "tests/support/temp_dir.h"

namespace prosodb {
namespace {

using analysis::StressChoice;
using analysis::VisemeGrouping;

class VisemeEvaluationTest : public ::testing::Test {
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

    static analysis::VisemeEvaluation evaluate(VisemeGrouping grouping, StressChoice stress) {
        analysis::VisemeLibraryOptions lib;
        lib.grouping = grouping;
        analysis::VisemeEvaluationOptions o;
        o.stress = stress;
        o.targets = testing::visemeTestTable();
        o.targetsName = "test table";
        return analysis::evaluateVisemeLibrary(*path, lib, o);
    }

    static const analysis::WordEvaluation& word(const analysis::VisemeEvaluation& e,
                                                const std::string& w) {
        for (const auto& x : e.words) {
            if (x.word == w) return x;
        }
        throw std::runtime_error("no word " + w);
    }

    static testing::TempDir* dir;
    static std::filesystem::path* path;
};

testing::TempDir* VisemeEvaluationTest::dir = nullptr;
std::filesystem::path* VisemeEvaluationTest::path = nullptr;

TEST_F(VisemeEvaluationTest, EveryWordIsReportedWithItsTokensFramesAndErrors) {
    const auto e = evaluate(VisemeGrouping::kPhonemeStress, StressChoice::kMatching);
    ASSERT_EQ(e.words.size(), testing::visemeTestWords().size());
    for (const auto& w : e.words) {
        EXPECT_EQ(w.tokens, 3u) << w.word;
        EXPECT_GT(w.error.frames, 3u * 40u) << w.word;  // At least 0.4 s at 120 fps per token.
        EXPECT_TRUE(std::isfinite(w.error.parameterRmsAll)) << w.word;
        EXPECT_TRUE(std::isfinite(w.error.markerRmsMm)) << w.word;
        EXPECT_GT(w.hitsLeftOut, 0u) << w.word;
    }
    EXPECT_EQ(e.hitsWithoutWord, 36u);  // The pauses.
    EXPECT_FALSE(e.markers.empty());
    EXPECT_NE(e.compared.find("mm"), std::string::npos);
}

// The synthesis is the model itself, so a library from the other words predicts a word's
// parameters almost exactly; only its own hits (left out) would have been exact.
TEST_F(VisemeEvaluationTest, AMatchingLibraryPredictsTheParametersClosely) {
    const auto e = evaluate(VisemeGrouping::kPhonemeStress, StressChoice::kMatching);
    EXPECT_LT(e.overall.parameterRms[0], 0.01);  // OPEN_JAW, range 0..1.
    // Markers: what remains is the 0.05 mm noise per axis (√3 × 0.05 = 0.087 mm) and the
    // small prediction error; the perfect fit's floor is the noise alone.
    EXPECT_LT(e.overall.markerRmsMm, 0.5);
    EXPECT_NEAR(e.overall.fitMarkerRmsMm, 0.05 * std::sqrt(3.0), 0.01);
}

TEST_F(VisemeEvaluationTest, MatchingStressPredictsBetterThanTheOtherStress) {
    const auto matching = evaluate(VisemeGrouping::kPhonemeStress, StressChoice::kMatching);
    const auto opposite = evaluate(VisemeGrouping::kPhonemeStress, StressChoice::kOpposite);
    for (const char* w : {"about", "above", "become", "butter", "judgment", "sofa"}) {
        EXPECT_LT(word(matching, w).error.parameterRms[0], word(opposite, w).error.parameterRms[0])
            << w;
        EXPECT_LT(word(matching, w).error.markerRmsMm, word(opposite, w).error.markerRmsMm) << w;
    }
    EXPECT_LT(2.0 * matching.overall.markerRmsMm, opposite.overall.markerRmsMm);
}

TEST_F(VisemeEvaluationTest, PhonemeErrorsAreKeyedByTheHeldOutSegment) {
    const auto opposite = evaluate(VisemeGrouping::kPhonemeStress, StressChoice::kOpposite);
    const analysis::PhonemeEvaluation* ah1 = nullptr;
    const analysis::PhonemeEvaluation* b = nullptr;
    for (const auto& p : opposite.phonemes) {
        if (p.key == "AH1") ah1 = &p;
        if (p.key == "B") b = &p;
    }
    ASSERT_NE(ah1, nullptr);
    ASSERT_NE(b, nullptr);
    EXPECT_EQ(ah1->segments, 12u);
    // AH1 predicted from AH0: the jaw is 0.48 − 0.32 = 0.16 short at the vowel's centre.
    EXPECT_GT(ah1->error.parameterRms[0], 0.08);
    EXPECT_LT(b->error.parameterRms[0], ah1->error.parameterRms[0]);
}

TEST_F(VisemeEvaluationTest, PoolingTheStressesCostsAccuracyOnStressedVowels) {
    const auto pooled = evaluate(VisemeGrouping::kPhoneme, StressChoice::kMatching);
    const auto split = evaluate(VisemeGrouping::kPhonemeStress, StressChoice::kMatching);
    // By phoneme alone, the model's stress scaling is applied to the pooled mean, which the
    // synthesis also did: still close, but not closer than the split library.
    EXPECT_LT(split.overall.parameterRms[0], pooled.overall.parameterRms[0] + 1e-3);
}

TEST(VisemeEvaluationErrors, ACorpusWithoutAWordLevelCannotLeaveWordsOut) {
    testing::TempDir dir;
    db::CreateOptions create;
    create.hierarchy = testing::phoneToneHierarchy();
    db::Corpus::create(dir / "c.prosodb", create);
    analysis::VisemeLibraryOptions lib;
    lib.query = "Phone =~ .*";
    analysis::VisemeEvaluationOptions o;
    o.targets = testing::visemeTestTable();
    try {
        analysis::evaluateVisemeLibrary(dir / "c.prosodb", lib, o);
        FAIL() << "no error";
    } catch (const schema::Error& e) {
        EXPECT_NE(std::string(e.what()).find("no level Word"), std::string::npos) << e.what();
    }
}

TEST_F(VisemeEvaluationTest, TheCliAddsTheEvaluationToTheJson) {
    const auto r = testing::runCli(
        {"visemes", path->string(), "--by", "phoneme+stress", "--evaluate", "--points", "3"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    ASSERT_TRUE(j.contains("evaluation"));
    EXPECT_EQ(j["evaluation"]["method"], "leave-one-word-out");
    EXPECT_EQ(j["evaluation"]["stress"], "matching");
    EXPECT_EQ(j["evaluation"]["words"].size(), 6u);
    EXPECT_TRUE(j["evaluation"]["words"][0]["marker_rms_mm"].is_number());
    EXPECT_EQ(j["evaluation"]["words"][0]["parameter_rms_each"].size(), 19u);
}

TEST_F(VisemeEvaluationTest, TheCliWritesTheEvaluationAsCsvWithAWordRowEach) {
    const auto r = testing::runCli({"visemes", path->string(), "--by", "phoneme+stress",
                                    "--evaluate", "--opposite-stress", "--format", "csv"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(r.out.substr(0, r.out.find('\n')).substr(0, 40),
              "section,name,tokens,segments,frames,pool");
    for (const char* w : {"\nword,about,3,", "\nword,sofa,3,", "\nphoneme,AH1,0,12,", "\nall,,18,"})
        EXPECT_NE(r.out.find(w), std::string::npos) << w << "\n" << r.out;
}

TEST_F(VisemeEvaluationTest, OppositeStressWithoutEvaluateIsAUsageError) {
    EXPECT_EQ(testing::runCli({"visemes", path->string(), "--opposite-stress"}).exitCode, 2);
}

}  // namespace
}  // namespace prosodb
