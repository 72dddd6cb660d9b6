// tests/importers/prompt_list_test.cpp: prompt lists and prompt folders read, and refused.
#include "importers/prompt_list.h"

#include <optional>

#include <gtest/gtest.h>

#include "schema/error.h"
#include "tests/support/signals.h"
#include "tests/support/temp_dir.h"

namespace prosodb::importers {
namespace {

using schema::ErrorKind;

template <typename F>
std::optional<ErrorKind> errorKindOf(F&& f) {
    try {
        f();
    } catch (const schema::Error& e) {
        return e.kind();
    }
    return std::nullopt;
}

std::string failurePlace(const std::string& text) {
    try {
        parsePromptList(text, "prompts.tsv");
    } catch (const schema::Error& e) {
        return e.where();
    }
    return "";
}

TEST(PromptListTest, ALineGivesTheBundleAndItsTextWithWhitespaceFolded) {
    const auto prompts = parsePromptList(
        "\xEF\xBB\xBF# the ae prompts\r\n\r\nmsajc003\tamongst her  friends she\twas\r\n"
        "0001/b2\t  The  bird.  \n",
        "prompts.tsv");
    ASSERT_EQ(prompts.size(), 2u);
    EXPECT_EQ(prompts[0].bundle, "msajc003");
    EXPECT_EQ(prompts[0].text, "amongst her friends she was");
    EXPECT_EQ(prompts[0].where, "prompts.tsv:3");
    EXPECT_EQ(prompts[1].bundle, "0001/b2");
    EXPECT_EQ(prompts[1].text, "The bird.");
}

TEST(PromptListTest, AnEmptyTextIsKeptForTheSegmenterToReport) {
    const auto prompts = parsePromptList("b1\t\n", "p.tsv");
    ASSERT_EQ(prompts.size(), 1u);
    EXPECT_EQ(prompts[0].text, "");
}

TEST(PromptListTest, ALineWithoutATabIsRefusedWithItsLine) {
    EXPECT_EQ(failurePlace("b1\tone\nb2 two\n"), "prompts.tsv:2");
}

TEST(PromptListTest, AnEmptyBundleNameIsRefused) {
    EXPECT_EQ(failurePlace("\tone\n"), "prompts.tsv:1");
}

TEST(PromptListTest, ABundleNamedTwiceIsRefusedNamingBothLines) {
    try {
        parsePromptList("b1\tone\n# x\nb1\ttwo\n", "p.tsv");
        FAIL() << "no error";
    } catch (const schema::Error& e) {
        EXPECT_EQ(e.where(), "p.tsv:3");
        EXPECT_NE(std::string(e.what()).find("line 1"), std::string::npos) << e.what();
    }
}

TEST(PromptListTest, AFolderOfTxtAndLabFilesGivesOnePromptPerStem) {
    testing::TempDir dir;
    testing::writeText(dir / "b2.lab", "the cat\nsat\n");
    testing::writeText(dir / "b1.txt", "  Hello   world \n");
    testing::writeText(dir / "b1.wav", "not a prompt");
    const auto prompts = readPrompts(dir.path());
    ASSERT_EQ(prompts.size(), 2u);
    EXPECT_EQ(prompts[0].bundle, "b1");
    EXPECT_EQ(prompts[0].text, "Hello world");
    EXPECT_EQ(prompts[1].bundle, "b2");
    EXPECT_EQ(prompts[1].text, "the cat sat");
}

TEST(PromptListTest, AFolderWithTxtAndLabForOneBundleIsAConflict) {
    testing::TempDir dir;
    testing::writeText(dir / "b1.txt", "one");
    testing::writeText(dir / "b1.lab", "one");
    EXPECT_EQ(errorKindOf([&] { readPrompts(dir.path()); }), ErrorKind::kConflict);
}

TEST(PromptListTest, ATimedLabFileIsNotTakenForText) {
    testing::TempDir dir;
    testing::writeText(dir / "b1.lab", "0 3500000 sil\n3500000 5000000 ah\n");
    EXPECT_EQ(errorKindOf([&] { readPrompts(dir.path()); }), ErrorKind::kParse);
}

TEST(PromptListTest, AMissingPathOrAnEmptyFolderIsNotFound) {
    testing::TempDir dir;
    EXPECT_EQ(errorKindOf([&] { readPrompts(dir / "none.tsv"); }), ErrorKind::kNotFound);
    EXPECT_EQ(errorKindOf([&] { readPrompts(dir.path()); }), ErrorKind::kNotFound);
}

TEST(PromptListTest, AListFileIsReadAsAList) {
    testing::TempDir dir;
    testing::writeText(dir / "p.tsv", "b1\tone two\n");
    const auto prompts = readPrompts(dir / "p.tsv");
    ASSERT_EQ(prompts.size(), 1u);
    EXPECT_EQ(prompts[0].where, (dir / "p.tsv").string() + ":1");
}

}  // namespace
}  // namespace prosodb::importers
