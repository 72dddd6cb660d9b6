// tests/app/viseme_targets_file_test.cpp: the viseme-target JSON reader: defaults, overrides, and refusals naming the JSON path.
#include <string>

#include <gtest/gtest.h>

#include "app/pipeline/viseme_targets_file.h"
#include "schema/error.h"

namespace prosodb {
namespace {

std::string errorOf(const std::string& text) {
    try {
        pipeline::parseVisemeTargets(text, "t.json");
    } catch (const schema::Error& e) {
        return e.what();
    }
    return "";
}

TEST(VisemeTargetsFileTest, ListedTargetsTakeTheAlphaAndUnlistedOnesKeepRestWithTheirOwn) {
    const auto table = pipeline::parseVisemeTargets(
        R"({"defaults": {"alpha": 1, "alpha_unlisted": 0.25, "theta_before": 10, "theta_after": 30},
            "rest": {"targets": {"OPEN_JAW": 0.01}, "alpha": 2},
            "phonemes": {"B": {"targets": {"MENTALIS": 0.3}, "alpha": 7,
                               "dominance": {"ORB_ORIS": {"alpha": 0.6, "theta_before": 12}}}}})",
        "t.json");
    const fitting::Viseme& b = table.phonemes.at("B");
    EXPECT_DOUBLE_EQ(b.target[14], 0.3);        // MENTALIS
    EXPECT_DOUBLE_EQ(b.dominance[14].alpha, 7);
    EXPECT_DOUBLE_EQ(b.target[0], 0.01);        // OPEN_JAW unlisted: the rest target...
    EXPECT_DOUBLE_EQ(b.dominance[0].alpha, 0.25);  // ...with the unlisted alpha.
    EXPECT_DOUBLE_EQ(b.dominance[0].thetaAfter, 30);
    EXPECT_DOUBLE_EQ(b.dominance[3].alpha, 0.6);   // ORB_ORIS override.
    EXPECT_DOUBLE_EQ(b.dominance[3].thetaBefore, 12);
    EXPECT_DOUBLE_EQ(b.dominance[3].thetaAfter, 30);
    EXPECT_DOUBLE_EQ(table.rest.dominance[5].alpha, 2);
    EXPECT_DOUBLE_EQ(table.conditionScale.at("normal"), 1.0);
}

TEST(VisemeTargetsFileTest, TheShippedTableClosesBilabialsWithHighDominance) {
    const auto table = pipeline::loadVisemeTargets("default");
    EXPECT_GE(table.phonemes.size(), 39u);
    EXPECT_DOUBLE_EQ(table.phonemes.at("B").target[0], 0.0);
    EXPECT_GT(table.phonemes.at("B").dominance[0].alpha, 4 * table.phonemes.at("AA").dominance[0].alpha);
    EXPECT_GT(table.phonemes.at("UW").target[3], 0.5);
    EXPECT_DOUBLE_EQ(table.stressScale[1] / table.stressScale[0], 1.5);
    EXPECT_GT(table.conditionScale.at("loud"), 1.0);
    EXPECT_LT(table.conditionScale.at("soft"), 1.0);
}

TEST(VisemeTargetsFileTest, AnUnknownParameterIsRefusedWithItsJsonPath) {
    const std::string e = errorOf(R"({"phonemes": {"B": {"targets": {"LIP_SMACK": 1}}}})");
    EXPECT_NE(e.find("t.json"), std::string::npos) << e;
    EXPECT_NE(e.find("phonemes.B.targets.LIP_SMACK"), std::string::npos) << e;
}

TEST(VisemeTargetsFileTest, APhonemeKeyWithAStressDigitIsRefused) {
    EXPECT_NE(errorOf(R"({"phonemes": {"AH1": {}}})").find("phonemes.AH1"), std::string::npos);
}

TEST(VisemeTargetsFileTest, AnUnknownMemberIsRefused) {
    EXPECT_NE(errorOf(R"({"phonemes": {}, "stres": {}})").find("stres"), std::string::npos);
}

TEST(VisemeTargetsFileTest, ANegativeThetaIsRefusedNamingThePhoneme) {
    const std::string e = errorOf(R"({"phonemes": {"W": {"theta_before": -3}}})");
    EXPECT_NE(e.find("W"), std::string::npos) << e;
    EXPECT_NE(e.find("theta"), std::string::npos) << e;
}

TEST(VisemeTargetsFileTest, MalformedJsonIsAParseError) {
    try {
        pipeline::parseVisemeTargets("{\"phonemes\": ", "t.json");
        FAIL() << "no error";
    } catch (const schema::Error& e) {
        EXPECT_EQ(e.kind(), schema::ErrorKind::kParse);
    }
}

}  // namespace
}  // namespace prosodb
