// tests/studio/studio_options_test.cpp: the studio's command line.
#include "app/studio/studio_options.h"

#include <gtest/gtest.h>

#include "schema/version.h"

namespace prosodb::studio {
namespace {

std::optional<StudioOptions> parse(QStringList args, QString* error) {
    args.prepend("prosodb-studio");
    return parseStudioOptions(args, error);
}

TEST(StudioOptionsTest, ScreenshotTakesSizeQueryBundleAndView) {
    QString error;
    const auto o = parse({"c.prosodb", "--screenshot", "a.png", "--size", "800x600", "--query",
                          "Phonetic == n", "--open", "0000/msajc003", "--view", "signal"},
                         &error);
    ASSERT_TRUE(o) << error.toStdString();
    EXPECT_EQ(o->corpus, "c.prosodb");
    EXPECT_EQ(o->screenshot, "a.png");
    EXPECT_EQ(o->size, QSize(800, 600));
    EXPECT_EQ(o->query, "Phonetic == n");
    EXPECT_EQ(o->open, "0000/msajc003");
    EXPECT_EQ(o->view, "signal");
}

TEST(StudioOptionsTest, VersionAnswersWithTheProjectVersion) {
    QString error;
    EXPECT_FALSE(parse({"--version"}, &error));
    EXPECT_EQ(error, QString::fromLatin1(schema::projectVersion()));
}

TEST(StudioOptionsTest, SizeDefaultsTo1600By1000) {
    QString error;
    const auto o = parse({"c.prosodb", "--screenshot", "a.png"}, &error);
    ASSERT_TRUE(o);
    EXPECT_EQ(o->size, QSize(1600, 1000));
    EXPECT_EQ(o->view, "main");
}

TEST(StudioOptionsTest, MalformedSizeIsRefusedNamingIt) {
    QString error;
    EXPECT_FALSE(parse({"c.prosodb", "--screenshot", "a.png", "--size", "1600by1000"}, &error));
    EXPECT_TRUE(error.contains("1600by1000"));
    EXPECT_FALSE(parse({"c.prosodb", "--screenshot", "a.png", "--size", "50x50"}, &error));
}

TEST(StudioOptionsTest, UnknownViewIsRefusedListingTheViews) {
    QString error;
    EXPECT_FALSE(parse({"c.prosodb", "--screenshot", "a.png", "--view", "face"}, &error));
    EXPECT_TRUE(error.contains("signal"));
}

TEST(StudioOptionsTest, TheReviewViewIsAccepted) {
    QString error;
    const auto o = parse({"c.prosodb", "--screenshot", "a.png", "--view", "review"}, &error);
    ASSERT_TRUE(o.has_value()) << error.toStdString();
    EXPECT_EQ(o->view, "review");
}

TEST(StudioOptionsTest, QueryWithoutCorpusIsRefused) {
    QString error;
    EXPECT_FALSE(parse({"--query", "Phonetic == n"}, &error));
    EXPECT_FALSE(parse({"a.prosodb", "b.prosodb"}, &error));
    EXPECT_FALSE(parse({"a.prosodb", "--bogus"}, &error));
}

TEST(StudioOptionsTest, CompareTakesTwoOrMoreQueriesWithOptionalLabels) {
    QString error;
    const auto o = parse(
        {"c.prosodb", "--screenshot", "a.png", "--view", "compare", "--compare", "Phoneme == AH0",
         "--compare", "Phoneme == AH1", "--compare-label", "AH0", "--compare-label", "AH1"},
        &error);
    ASSERT_TRUE(o) << error.toStdString();
    EXPECT_EQ(o->view, "compare");
    EXPECT_EQ(o->compare, (QStringList{"Phoneme == AH0", "Phoneme == AH1"}));
    EXPECT_EQ(o->compareLabels, (QStringList{"AH0", "AH1"}));
}

TEST(StudioOptionsTest, OneCompareQueryOrUnmatchedLabelsAreRefused) {
    QString error;
    EXPECT_FALSE(parse({"c.prosodb", "--compare", "Phoneme == AH0"}, &error));
    EXPECT_TRUE(error.contains("two or more"));
    EXPECT_FALSE(
        parse({"c.prosodb", "--compare", "A == a", "--compare", "A == b", "--compare-label", "a"},
              &error));
    EXPECT_TRUE(error.contains("1 --compare-label for 2"));
    EXPECT_FALSE(parse({"--compare", "A == a", "--compare", "A == b"}, &error));
}

TEST(StudioOptionsTest, VowelsTakesQueriesAndAGrouping) {
    QString error;
    const auto o =
        parse({"c.prosodb", "--screenshot", "a.png", "--view", "vowels", "--vowels",
               "Phoneme == AH0", "--vowels", "Phoneme == AH1", "--vowels-by", "phoneme+stress"},
              &error);
    ASSERT_TRUE(o) << error.toStdString();
    EXPECT_EQ(o->view, "vowels");
    EXPECT_EQ(o->vowels, (QStringList{"Phoneme == AH0", "Phoneme == AH1"}));
    EXPECT_EQ(o->vowelsBy, "phoneme+stress");
    EXPECT_EQ(parse({"c.prosodb", "--vowels", "Phoneme == AH0"}, &error)->vowelsBy, "phoneme");
}

TEST(StudioOptionsTest, AnUnknownVowelGroupingOrOneWithoutQueriesIsRefused) {
    QString error;
    EXPECT_FALSE(parse({"c.prosodb", "--vowels", "A == a", "--vowels-by", "word"}, &error));
    EXPECT_TRUE(error.contains("--vowels-by word")) << error.toStdString();
    EXPECT_FALSE(parse({"c.prosodb", "--vowels-by", "speaker"}, &error));
    EXPECT_TRUE(error.contains("needs --vowels")) << error.toStdString();
    EXPECT_FALSE(parse({"--vowels", "A == a"}, &error));
}

}  // namespace
}  // namespace prosodb::studio
