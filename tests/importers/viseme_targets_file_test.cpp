// tests/importers/viseme_targets_file_test.cpp: the viseme-target JSON reader: defaults, overrides,
// the shipped table, and refusals naming the JSON path.
#include "importers/viseme_targets_file.h"

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "schema/error.h"
#include "tests/support/temp_dir.h"

namespace prosodb {
namespace {

const std::filesystem::path kShippedTable =
    std::filesystem::path(PROSODB_FIXTURES) / ".." / ".." / "fitting/rigs/viseme_targets.json";

std::string targetsErrorText(const std::string& json) {
    try {
        importers::parseVisemeTargets(json, "t.json");
    } catch (const schema::Error& e) {
        return e.what();
    }
    return "";
}

schema::Error targetsError(const std::string& json) {
    try {
        importers::parseVisemeTargets(json, "t.json");
    } catch (const schema::Error& e) {
        return e;
    }
    ADD_FAILURE() << "no error";
    return schema::Error(schema::ErrorKind::kInvalidArgument, "", "");
}

TEST(VisemeTargetsFileTest, ListedTargetsTakeTheAlphaAndUnlistedOnesKeepRestWithTheirOwn) {
    const auto table = importers::parseVisemeTargets(
        R"({"defaults": {"alpha": 1, "alpha_unlisted": 0.25, "theta_before": 10, "theta_after": 30},
            "rest": {"targets": {"OPEN_JAW": 0.01}, "alpha": 2},
            "phonemes": {"B": {"targets": {"MENTALIS": 0.3}, "alpha": 7,
                               "dominance": {"ORB_ORIS": {"alpha": 0.6, "theta_before": 12}}}}})",
        "t.json");
    const schema::Viseme& b = table.phonemes.at("B");
    EXPECT_DOUBLE_EQ(b.target[14], 0.3);  // MENTALIS
    EXPECT_DOUBLE_EQ(b.dominance[14].alpha, 7);
    EXPECT_DOUBLE_EQ(b.target[0], 0.01);           // OPEN_JAW unlisted: the rest target...
    EXPECT_DOUBLE_EQ(b.dominance[0].alpha, 0.25);  // ...with the unlisted alpha.
    EXPECT_DOUBLE_EQ(b.dominance[0].thetaAfter, 30);
    EXPECT_DOUBLE_EQ(b.dominance[3].alpha, 0.6);  // ORB_ORIS override.
    EXPECT_DOUBLE_EQ(b.dominance[3].thetaBefore, 12);
    EXPECT_DOUBLE_EQ(b.dominance[3].thetaAfter, 30);
    EXPECT_DOUBLE_EQ(table.rest.dominance[5].alpha, 2);
    EXPECT_DOUBLE_EQ(table.conditionScale.at("normal"), 1.0);
}

TEST(VisemeTargetsFileTest, TheShippedTableClosesBilabialsWithHighDominance) {
    const auto table = importers::readVisemeTargetsFile(kShippedTable);
    EXPECT_GE(table.phonemes.size(), 39u);
    EXPECT_DOUBLE_EQ(table.phonemes.at("B").target[0], 0.0);
    EXPECT_GT(table.phonemes.at("B").dominance[0].alpha,
              4 * table.phonemes.at("AA").dominance[0].alpha);
    EXPECT_GT(table.phonemes.at("UW").target[3], 0.5);
    EXPECT_DOUBLE_EQ(table.stressScale[1] / table.stressScale[0], 1.5);
    EXPECT_GT(table.conditionScale.at("loud"), 1.0);
    EXPECT_LT(table.conditionScale.at("soft"), 1.0);
}

TEST(VisemeTargetsFileTest, AnUnknownParameterIsRefusedWithItsJsonPath) {
    const std::string e = targetsErrorText(R"({"phonemes": {"B": {"targets": {"LIP_SMACK": 1}}}})");
    EXPECT_NE(e.find("t.json"), std::string::npos) << e;
    EXPECT_NE(e.find("phonemes.B.targets.LIP_SMACK"), std::string::npos) << e;
}

TEST(VisemeTargetsFileTest, APhonemeKeyWithAStressDigitIsRefused) {
    EXPECT_NE(targetsErrorText(R"({"phonemes": {"AH1": {}}})").find("phonemes.AH1"),
              std::string::npos);
}

TEST(VisemeTargetsFileTest, AnUnknownMemberIsRefused) {
    EXPECT_NE(targetsErrorText(R"({"phonemes": {}, "stres": {}})").find("stres"),
              std::string::npos);
}

TEST(VisemeTargetsFileTest, ANegativeThetaIsTheModelsToRefuseNotTheReaders) {
    // fitting::validateVisemeTable refuses it (see tests/app/rig_lookup_test.cpp).
    const auto table =
        importers::parseVisemeTargets(R"({"phonemes": {"W": {"theta_before": -3}}})", "t.json");
    EXPECT_DOUBLE_EQ(table.phonemes.at("W").dominance[0].thetaBefore, -3);
}

TEST(VisemeTargetsFileTest, RefusalsNameTheFileThePathAndTheProblem) {
    schema::Error e = targetsError(R"({"phonemes": {"B": {"targets": {"LIP_SMACK": 1}}}})");
    EXPECT_EQ(e.kind(), schema::ErrorKind::kParse);
    EXPECT_EQ(e.where(), "t.json");
    EXPECT_EQ(e.message(),
              "phonemes.B.targets.LIP_SMACK: unknown parameter \"LIP_SMACK\" (expected OPEN_JAW "
              "... INCISIVE_INF)");
    EXPECT_EQ(targetsError(R"({"phonemes": {" B": {}}})").message(),
              "phonemes. B: phoneme names carry no stress digit or spaces (stress is scaled by "
              "\"stress\")");
    EXPECT_EQ(targetsError(R"({"phonemes": {"B": {"alpha": "x"}}})").message(),
              "phonemes.B.alpha: expected a number");
    EXPECT_EQ(
        targetsError(R"({"phonemes": {"B": {"dominance": {"MENTALIS": {"alpah": 1}}}}})").message(),
        "phonemes.B.dominance.MENTALIS.alpah: unknown member");
    EXPECT_EQ(targetsError(R"({"rest": {}})").message(), "missing member \"phonemes\"");
    EXPECT_EQ(targetsError(R"({"version": 2, "phonemes": {}})").message(),
              "version: only version 1 is supported");
}

TEST(VisemeTargetsFileTest, AKeyThatEndsInADigitAfterANonLetterIsAPhoneme) {
    EXPECT_EQ(importers::parseVisemeTargets(R"({"phonemes": {"X_1": {}, "": {}}})", "t.json")
                  .phonemes.size(),
              2u);
}

TEST(VisemeTargetsFileTest, AnUnreadableFileIsAnIoErrorNamingIt) {
    const testing::TempDir dir;
    try {
        importers::readVisemeTargetsFile(dir / "absent.json");
        FAIL() << "no error";
    } catch (const schema::Error& e) {
        EXPECT_EQ(e.kind(), schema::ErrorKind::kIo);
        EXPECT_EQ(e.where(), (dir / "absent.json").string());
        EXPECT_EQ(e.message(), "cannot read the viseme-target file");
    }
}

TEST(VisemeTargetsFileTest, MalformedJsonIsAParseError) {
    try {
        importers::parseVisemeTargets("{\"phonemes\": ", "t.json");
        FAIL() << "no error";
    } catch (const schema::Error& e) {
        EXPECT_EQ(e.kind(), schema::ErrorKind::kParse);
    }
}

}  // namespace
}  // namespace prosodb
