// tests/importers/rig_file_test.cpp: the rig JSON reader and writer: round trips, the shipped rig's
// serialisation, defaults, and refusals naming file, JSON path and problem.
#include "importers/rig_file.h"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "schema/error.h"
#include "tests/support/temp_dir.h"

namespace prosodb {
namespace {

const std::filesystem::path kSourceDir = std::filesystem::path(PROSODB_FIXTURES) / ".." / "..";

std::string rigFileText(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

// A rig document with every required member and nothing optional; `muscles` and `bounds` as
// given, or the defaults: one muscle on MENTALIS and [0, 1] for every parameter.
std::string minimalRig(const std::string& muscles = "", const std::string& bounds = "") {
    std::string b = bounds;
    if (b.empty()) {
        for (const std::string& name : schema::rigParameterNames())
            b += (b.empty() ? "" : ", ") + ("\"" + name + "\": [0, 1]");
        b = "{" + b + "}";
    }
    const std::string m =
        muscles.empty()
            ? R"([{"parameter": "MENTALIS", "attachment": [0, 10, 24], "insertion": [0, -24, 0],
                                    "radius_mm": 22, "strength_mm": 6}])"
            : muscles;
    return R"({"name": "minimal", "jaw": {"pivot": [0, 20, -85]}, "muscles": )" + m +
           R"(, "sphincter": {"parameter": "ORB_ORIS", "centre": [0, 0, 0], "radii_mm": [32, 18, 22]},
              "lip_rolls": [], "bounds": )" +
           b + R"(, "markers": [{"name": "chin", "rest": [0, -38, -1]}]})";
}

schema::Error rigParseError(const std::string& json) {
    try {
        importers::parseRig(json, "bad.json");
    } catch (const schema::Error& e) {
        return e;
    }
    ADD_FAILURE() << "no error";
    return schema::Error(schema::ErrorKind::kInvalidArgument, "", "");
}

TEST(RigFileTest, TheShippedDefaultRigSerialisesByteForByteAsBeforeTheMoveToImporters) {
    // default_rig_serialised.json is rigToJson(parseRig(fitting/rigs/default_rig.json)) as
    // app/pipeline/rig_file.cpp wrote it at 33d964d, before the rig file moved here.
    const schema::RigDefinition rig =
        importers::readRigFile(kSourceDir / "fitting/rigs/default_rig.json");
    EXPECT_EQ(importers::rigToJson(rig),
              rigFileText(std::filesystem::path(PROSODB_FIXTURES) / "default_rig_serialised.json"));
}

TEST(RigFileTest, TheShippedDefaultRigReadsBackEqual) {
    const schema::RigDefinition rig =
        importers::readRigFile(kSourceDir / "fitting/rigs/default_rig.json");
    EXPECT_EQ(rig.name, "default");
    EXPECT_FALSE(rig.muscles.empty());
    EXPECT_FALSE(rig.markers.empty());
    EXPECT_EQ(importers::parseRig(importers::rigToJson(rig), "round trip"), rig);
}

TEST(RigFileTest, ARigBuiltInCodeReadsBackEqualWithItsOptionalPartsAndExactNumbers) {
    schema::RigDefinition rig;
    rig.name = "built";
    rig.description = "two muscles, one roll";
    rig.landmarks = {{"chin", "chin"}, {"nose_tip", "nose"}};  // In role order, as they read back.
    rig.jaw.axis = {0.9999999999999999, 1e-17, -0.1};
    rig.muscles.push_back({"L_RIS", 4, {72, -2, -42}, {25, 0.1, -8}, 24, 9, true});
    rig.muscles.push_back({"DEP_INF", 12, {0, -40, 4}, {0, -8, 2}, 17, -7.25, false});
    rig.rolls.push_back({"INCISIVE_SUP", 17, {0, 13, -6}, {1, 0, 0}, 25, {0, 6, 1}, {26, 8, 12}});
    for (std::size_t i = 0; i < rig.upper.size(); ++i) {
        rig.lower[i] = -0.1 * static_cast<double>(i);
        rig.upper[i] = 1.0 / 3.0 + static_cast<double>(i);
    }
    rig.markers.push_back({"nose", {0, 32, 22}, std::nullopt});
    rig.markers.push_back({"chin", {0, -38, -1}, 0.75});
    EXPECT_EQ(importers::parseRig(importers::rigToJson(rig), "round trip"), rig);
}

TEST(RigFileTest, LandmarksReadBackInRoleOrder) {
    schema::RigDefinition rig = importers::parseRig(minimalRig(), "minimal.json");
    rig.landmarks = {{"nose_tip", "chin"}, {"chin", "chin"}};
    const schema::RigDefinition back = importers::parseRig(importers::rigToJson(rig), "round trip");
    const decltype(rig.landmarks) sorted{{"chin", "chin"}, {"nose_tip", "chin"}};
    EXPECT_EQ(back.landmarks, sorted);
}

TEST(RigFileTest, AbsentOptionalMembersTakeTheDefinitionsDefaults) {
    const schema::RigDefinition rig = importers::parseRig(minimalRig(), "minimal.json");
    const schema::RigDefinition defaults;
    EXPECT_EQ(rig.jaw.axis, defaults.jaw.axis);
    EXPECT_EQ(rig.jaw.inPerUnit, defaults.jaw.inPerUnit);
    EXPECT_EQ(rig.jaw.maxOpenDeg, defaults.jaw.maxOpenDeg);
    EXPECT_EQ(rig.sphincter.gainY, defaults.sphincter.gainY);
    ASSERT_EQ(rig.muscles.size(), 1u);
    EXPECT_EQ(rig.muscles[0].name, "MENTALIS");  // A muscle without a name takes its parameter's.
    EXPECT_FALSE(rig.muscles[0].mirrored);
    EXPECT_FALSE(rig.markers[0].jawWeight);
    EXPECT_TRUE(rig.landmarks.empty());
}

TEST(RigFileTest, AnUnknownParameterNameIsAParseErrorNamingFilePathAndName) {
    const schema::Error e = rigParseError(minimalRig(
        R"([{"parameter": "L_RIS", "attachment": [1, 0, 0], "insertion": [0, 0, 0], "radius_mm": 1, "strength_mm": 1},
            {"parameter": "R_RIS", "attachment": [1, 0, 0], "insertion": [0, 0, 0], "radius_mm": 1, "strength_mm": 1},
            {"parameter": "L_SMILE", "attachment": [1, 0, 0], "insertion": [0, 0, 0], "radius_mm": 1, "strength_mm": 1}])"));
    EXPECT_EQ(e.kind(), schema::ErrorKind::kParse);
    EXPECT_EQ(e.where(), "bad.json");
    EXPECT_EQ(
        e.message(),
        "muscles[2].parameter: unknown parameter \"L_SMILE\" (expected OPEN_JAW ... INCISIVE_INF)");
}

TEST(RigFileTest, AMissingBoundIsRefusedNamingTheParameter) {
    std::string bounds;
    for (const std::string& name : schema::rigParameterNames())
        if (name != "MENTALIS")
            bounds += (bounds.empty() ? "" : ", ") + ("\"" + name + "\": [0, 1]");
    const schema::Error e = rigParseError(minimalRig("", "{" + bounds + "}"));
    EXPECT_EQ(e.kind(), schema::ErrorKind::kParse);
    EXPECT_EQ(e.message(), "bounds: missing member \"MENTALIS\"");
}

TEST(RigFileTest, AnUnknownBoundIsRefused) {
    std::string bounds = "\"LIP_SMACK\": [0, 1]";
    for (const std::string& name : schema::rigParameterNames())
        bounds += ", \"" + name + "\": [0, 1]";
    EXPECT_EQ(rigParseError(minimalRig("", "{" + bounds + "}")).message(),
              "bounds.LIP_SMACK: unknown parameter");
}

TEST(RigFileTest, AVectorOfTwoNumbersIsRefusedWithItsUnit) {
    std::string text = minimalRig();
    text.replace(text.find("[0, 20, -85]"), 12, "[0, 20]");
    EXPECT_EQ(rigParseError(text).message(), "jaw.pivot: expected an array of 3 numbers (mm)");
}

TEST(RigFileTest, AMistypedNumberIsRefusedNamingItsIndex) {
    std::string text = minimalRig();
    text.replace(text.find("[0, -38, -1]"), 12, "[0, \"-38\", -1]");
    EXPECT_EQ(rigParseError(text).message(), "markers[0].rest[1]: expected a number");
}

TEST(RigFileTest, MalformedJsonIsAParseErrorAtTheTop) {
    const schema::Error e = rigParseError("{\"name\": ");
    EXPECT_EQ(e.kind(), schema::ErrorKind::kParse);
    EXPECT_EQ(e.message().rfind("not JSON: ", 0), 0u) << e.message();
    EXPECT_EQ(rigParseError("[1, 2]").message(), "a rig is a JSON object");
    EXPECT_EQ(rigParseError(R"({"format": "other"})").message(),
              "format: expected \"prosodb-rig\"");
}

TEST(RigFileTest, AnUnreadableFileIsAnIoErrorNamingIt) {
    const testing::TempDir dir;
    try {
        importers::readRigFile(dir / "absent.json");
        FAIL() << "no error";
    } catch (const schema::Error& e) {
        EXPECT_EQ(e.kind(), schema::ErrorKind::kIo);
        EXPECT_EQ(e.where(), (dir / "absent.json").string());
        EXPECT_EQ(e.message(), "cannot read the rig file");
    }
}

TEST(RigFileTest, AFilesParseErrorsNameThePath) {
    const testing::TempDir dir;
    std::ofstream(dir / "rig.json") << "{\"name\": 3}";
    try {
        importers::readRigFile(dir / "rig.json");
        FAIL() << "no error";
    } catch (const schema::Error& e) {
        EXPECT_EQ(e.where(), (dir / "rig.json").string());
        EXPECT_EQ(e.message(), "name: expected a string");
    }
}

TEST(RigFileTest, TheModelsRulesAreNotTheReadersToCheck) {
    // An upper bound below the lower one parses; fitting::validateRig refuses it.
    std::string bounds;
    for (const std::string& name : schema::rigParameterNames())
        bounds += (bounds.empty() ? "" : ", ") + ("\"" + name + "\": [1, 0]");
    EXPECT_EQ(importers::parseRig(minimalRig("", "{" + bounds + "}"), "t.json").lower[0], 1.0);
}

}  // namespace
}  // namespace prosodb
