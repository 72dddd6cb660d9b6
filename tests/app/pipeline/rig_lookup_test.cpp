// tests/app/pipeline/rig_lookup_test.cpp: rigs and viseme-target tables read by the pipeline are
// checked against the model's rules, the errors naming file, part and problem.
#include "app/pipeline/rig_lookup.h"

#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "app/analysis/fitted_rig.h"
#include "importers/rig_file.h"
#include "schema/error.h"
#include "tests/support/temp_dir.h"

namespace prosodb {
namespace {

TEST(RigLookupTest, ARigThatParsesButBreaksTheModelsRulesIsRefusedWithinItsSource) {
    nlohmann::json doc = nlohmann::json::parse(importers::rigToJson(pipeline::loadRig("default")));
    doc["bounds"]["OPEN_JAW"] = {1, 0};
    try {
        analysis::rigFromJson(doc.dump(), "bad.json");
        FAIL() << "no error";
    } catch (const schema::Error& e) {
        EXPECT_EQ(e.kind(), schema::ErrorKind::kInvalidArgument);
        EXPECT_EQ(e.where(), "bad.json: rig default");
        EXPECT_EQ(e.message(), "bounds of OPEN_JAW: [1, 0] is not an interval");
    }
}

TEST(RigLookupTest, ARigFilesParseErrorsNameThePath) {
    const testing::TempDir dir;
    std::ofstream(dir / "rig.json") << "{\"name\": \"x\"}";
    try {
        pipeline::loadRig((dir / "rig.json").string());
        FAIL() << "no error";
    } catch (const schema::Error& e) {
        EXPECT_EQ(e.kind(), schema::ErrorKind::kParse);
        EXPECT_EQ(e.where(), (dir / "rig.json").string());
        EXPECT_EQ(e.message(), "missing member \"jaw\"");
    }
}

TEST(RigLookupTest, ANegativeThetaIsRefusedNamingTheFileAndThePhoneme) {
    const testing::TempDir dir;
    std::ofstream(dir / "t.json") << R"({"phonemes": {"W": {"theta_before": -3}}})";
    try {
        pipeline::loadVisemeTargets((dir / "t.json").string());
        FAIL() << "no error";
    } catch (const schema::Error& e) {
        EXPECT_EQ(e.kind(), schema::ErrorKind::kInvalidArgument);
        EXPECT_EQ(e.where(), (dir / "t.json").string() + ": viseme table");
        EXPECT_EQ(e.message(), "W OPEN_JAW: theta must be positive (got -3 before, 25 after)");
    }
}

TEST(RigLookupTest, TheShippedRigAndTableLoadByName) {
    EXPECT_EQ(pipeline::loadRig("default").name, "default");
    EXPECT_GE(pipeline::loadVisemeTargets("default").phonemes.size(), 39u);
}

}  // namespace
}  // namespace prosodb
