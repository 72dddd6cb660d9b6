// tests/importers/emur_bundle_list_test.cpp: emuR's bundle-list JSON read and written.
#include "importers/emur_bundle_list.h"

#include <gtest/gtest.h>

#include "schema/error.h"

namespace prosodb::importers {
namespace {

std::string parseError(const std::string& text) {
    try {
        parseEmurBundleList(text, "anna_bundleList.json");
    } catch (const schema::Error& e) {
        return e.where() + ": " + e.message();
    }
    return "no error";
}

// As emuR's write_bundleList (jsonlite::write_json(pretty = TRUE)) writes it.
constexpr const char* kEmurWritten = R"([
  {
    "session": "0000",
    "name": "msajc003",
    "comment": "creaky at the end",
    "finishedEditing": true
  },
  {
    "session": "0000",
    "name": "msajc010",
    "comment": "",
    "finishedEditing": false
  }
]
)";

TEST(EmurBundleListTest, EmursShapeIsReadWithCommentsAndFinishedFlags) {
    const auto list = parseEmurBundleList(kEmurWritten, "x");
    ASSERT_EQ(list.size(), 2u);
    EXPECT_EQ(list[0].session, "0000");
    EXPECT_EQ(list[0].name, "msajc003");
    EXPECT_EQ(list[0].comment, "creaky at the end");
    EXPECT_TRUE(list[0].finishedEditing);
    EXPECT_FALSE(list[1].finishedEditing);
}

TEST(EmurBundleListTest, WrittenListIsEmursTextAndReadsBack) {
    const auto list = parseEmurBundleList(kEmurWritten, "x");
    EXPECT_EQ(emurBundleListJson(list), kEmurWritten);
}

TEST(EmurBundleListTest, CommentAndFlagAreOptionalAndTimeAnchorsIgnored) {
    const auto list = parseEmurBundleList(
        R"([{"session":"0000","name":"a","timeAnchors":[{"sample_start":1,"sample_end":2}]}])",
        "x");
    ASSERT_EQ(list.size(), 1u);
    EXPECT_EQ(list[0].comment, "");
    EXPECT_FALSE(list[0].finishedEditing);
}

TEST(EmurBundleListTest, BadEntriesNameTheirPlace) {
    EXPECT_EQ(parseError(R"({"session":"0000"})"),
              "anna_bundleList.json: expected an array of bundles");
    EXPECT_EQ(parseError(R"([{"session":"0000","name":"a"},{"session":"0000"}])"),
              "anna_bundleList.json: [1]: missing member \"name\"");
    EXPECT_EQ(parseError(R"([{"session":"0000","name":"a","finishedEditing":"yes"}])"),
              "anna_bundleList.json: [0].finishedEditing: expected true or false");
    EXPECT_EQ(parseError(R"([{"session":"0000","name":"a"},{"session":"0000","name":"a"}])"),
              "anna_bundleList.json: [1]: bundle 0000/a is listed twice");
    EXPECT_EQ(parseError("[{").rfind("anna_bundleList.json: not JSON: ", 0), 0u);
}

TEST(EmurBundleListTest, AnnotatorComesFromTheFileName) {
    EXPECT_EQ(bundleListAnnotator("db_emuDB/bundleLists/anna_bundleList.json"), "anna");
    EXPECT_EQ(bundleListAnnotator("list.json"), "");
    EXPECT_EQ(bundleListFileName("anna"), "anna_bundleList.json");
}

}  // namespace
}  // namespace prosodb::importers
