// tests/schema/hierarchy_test.cpp: level and link type names, the thesis's hierarchy.
#include "schema/hierarchy.h"

#include <gtest/gtest.h>

#include "schema/error.h"
#include "schema/migrations.h"

namespace prosodb::schema {
namespace {

TEST(HierarchyTest, LevelTypeNamesRoundTrip) {
    for (LevelType t : {LevelType::kItem, LevelType::kSegment, LevelType::kEvent}) {
        EXPECT_EQ(levelTypeFromName(levelTypeName(t)), t);
    }
    EXPECT_FALSE(levelTypeFromName("segment").has_value());
}

TEST(HierarchyTest, LinkTypeNamesRoundTrip) {
    for (LinkType t : {LinkType::kOneToMany, LinkType::kManyToMany, LinkType::kOneToOne}) {
        EXPECT_EQ(linkTypeFromName(linkTypeName(t)), t);
    }
    EXPECT_FALSE(linkTypeFromName("MANY_TO_ONE").has_value());
}

TEST(HierarchyTest, ThesisHierarchyRunsFromUtteranceToTimedPhonetic) {
    const HierarchyDef def = thesisHierarchy();
    ASSERT_EQ(def.levels.size(), 6u);
    EXPECT_EQ(def.levels.front().name, "Utterance");
    EXPECT_EQ(def.levels.back().name, "Phonetic");
    EXPECT_EQ(def.levels.back().type, LevelType::kSegment);
    const LevelDef* word = def.findLevel("Word");
    ASSERT_NE(word, nullptr);
    ASSERT_EQ(word->attributes.size(), 3u);
    EXPECT_EQ(word->attributes[1].name, "Accent");
    EXPECT_EQ(word->attributes[2].name, "Text");
    EXPECT_EQ(def.findLevel("Syllable")->attributes[1].name, "Pitch_Accent");
    EXPECT_EQ(def.links.size(), 5u);
    EXPECT_EQ(def.findLevel("Tone"), nullptr);
}

TEST(HierarchyTest, ItemLabelFindsItsAttribute) {
    Item item;
    item.labels = {{"Word", "C"}, {"Text", "amongst"}};
    ASSERT_NE(item.label("Text"), nullptr);
    EXPECT_EQ(*item.label("Text"), "amongst");
    EXPECT_EQ(item.label("Accent"), nullptr);
}

TEST(ErrorTest, MessageNamesThePlaceAndWithinPrependsContext) {
    const Error e(ErrorKind::kParse, "a.TextGrid:42", "interval ends before it starts");
    EXPECT_STREQ(e.what(), "a.TextGrid:42: interval ends before it starts");
    const Error outer = e.within("import textgrid");
    EXPECT_EQ(outer.where(), "import textgrid: a.TextGrid:42");
    EXPECT_EQ(outer.kind(), ErrorKind::kParse);
    EXPECT_STREQ(errorKindName(ErrorKind::kBusy), "busy");
}

TEST(MigrationsTest, VersionsRunFromOneWithoutGaps) {
    int expected = 1;
    for (const Migration& m : migrations()) {
        EXPECT_EQ(m.version, expected++);
        EXPECT_FALSE(m.sql.empty());
    }
    EXPECT_EQ(currentSchemaVersion(), expected - 1);
    EXPECT_NE(migrations().front().sql.find("CREATE TABLE item"), std::string_view::npos);
}

}  // namespace
}  // namespace prosodb::schema
