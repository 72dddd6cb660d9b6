// tests/db/eql/query_engine_ae_test.cpp: EQL queries on the ae database against answers worked out
// by hand from its _annot.json files (counts, ids, seq_idx and sample positions read off the
// files).
#include "tests/db/eql/ae_fixture.h"

namespace prosodb {
namespace {

using db::eql::QueryOptions;
using db::eql::ResultList;
using db::eql::ResultRow;

class EqlAeTest : public EqlAeFixture {};

using schema::ErrorKind;

TEST_F(EqlAeTest, SegmentLabelQueryGivesEmuRsColumnsForEveryHit) {
    const ResultList rows = q("Phonetic == n");
    ASSERT_EQ(rows.size(), 12u);
    const ResultRow& r = rows[0];
    EXPECT_EQ(r.labels, "n");
    EXPECT_DOUBLE_EQ(*r.startMs, 1031.925);  // (20639 - 0.5) / 20 kHz
    EXPECT_DOUBLE_EQ(*r.endMs, 1195.925);    // (20639 + 3279 + 0.5) / 20 kHz
    EXPECT_EQ(r.session, "0000");
    EXPECT_EQ(r.bundle, "msajc003");
    EXPECT_EQ(r.startItemId, 158);
    EXPECT_EQ(r.endItemId, 158);
    EXPECT_EQ(r.level, "Phonetic");
    EXPECT_EQ(r.attribute, "Phonetic");
    EXPECT_EQ(r.startItemSeqIdx, 12);  // emuR counts from 1: the 12th Phonetic of msajc003.
    EXPECT_EQ(r.endItemSeqIdx, 12);
    EXPECT_EQ(r.type, "SEGMENT");
    EXPECT_EQ(*r.sampleStart, 20639);
    EXPECT_EQ(*r.sampleEnd, 23918);
    EXPECT_EQ(r.sampleRate, 20000.0);
    EXPECT_EQ(rows[1].startItemId, 168);
    EXPECT_EQ(rows[2].bundle, "msajc010");
    EXPECT_EQ(rows[2].startItemId, 170);
    EXPECT_EQ(rows[2].startItemSeqIdx, 20);
}

TEST_F(EqlAeTest, RowsComeInSessionBundleAndSeqIdxOrder) {
    const ResultList rows = q("Phonetic =~ .*");
    ASSERT_EQ(rows.size(), 253u);
    for (std::size_t i = 1; i < rows.size(); ++i) {
        const bool ordered = rows[i - 1].bundle < rows[i].bundle ||
                             (rows[i - 1].bundle == rows[i].bundle &&
                              rows[i - 1].startItemSeqIdx < rows[i].startItemSeqIdx);
        ASSERT_TRUE(ordered) << "row " << i;
    }
}

TEST_F(EqlAeTest, AlternativesAndLabelGroupsMatchAnyOfTheirLabels) {
    EXPECT_EQ(q("Phonetic = m | n").size(), 19u);
    const ResultList nasal = q("Phonetic == nasal");
    ASSERT_EQ(nasal.size(), 19u);
    EXPECT_EQ(nasal[0].labels, "m");
    EXPECT_EQ(nasal[0].startItemId, 148);
    EXPECT_EQ(q("Phoneme == vowel").size(), 83u);
}

TEST_F(EqlAeTest, QuotedGroupNameIsALiteralLabel) {
    EXPECT_EQ(q("Phonetic == 'nasal'").size(), 0u);
}

TEST_F(EqlAeTest, NotEqualMatchesNoneOfTheAlternatives) {
    EXPECT_EQ(q("Phonetic != n").size(), 241u);
    EXPECT_EQ(q("Phonetic != nasal").size(), 234u);
}

TEST_F(EqlAeTest, RegexIsAnUnanchoredSearchAsInEmuR) {
    EXPECT_EQ(q("Phonetic == H").size(), 26u);
    EXPECT_EQ(q("Phonetic =~ H").size(), 28u);  // H, and also dH and NH
    EXPECT_EQ(q("Phonetic =~ '^H'").size(), 26u);
    const ResultList d = q("Phonetic =~ '^d'");
    ASSERT_EQ(d.size(), 8u);
    EXPECT_EQ(d[1].labels, "db");
    EXPECT_EQ(d[2].labels, "dH");
}

TEST_F(EqlAeTest, NegatedRegexKeepsLabelsWithNoMatch) {
    EXPECT_EQ(q("Phonetic !~ '[aeiouAEIOU@]'").size(), 169u);
}

TEST_F(EqlAeTest, ItemLevelTimesComeFromTheSegmentsBelow) {
    const ResultList rows = q("Text == amongst");
    ASSERT_EQ(rows.size(), 1u);
    const ResultRow& r = rows[0];
    EXPECT_EQ(r.labels, "amongst");
    EXPECT_EQ(r.level, "Word");
    EXPECT_EQ(r.attribute, "Text");
    EXPECT_EQ(r.type, "ITEM");
    EXPECT_EQ(r.startItemId, 2);
    EXPECT_EQ(*r.sampleStart, 3749);  // Phonetic 147 V
    EXPECT_EQ(*r.sampleEnd, 13483);   // Phonetic 153 H: 11934 + 1549
    EXPECT_DOUBLE_EQ(*r.startMs, 187.425);
    EXPECT_DOUBLE_EQ(*r.endMs, 674.175);
}

TEST_F(EqlAeTest, NoTimesLeavesItemRowsWithoutTimes) {
    QueryOptions options;
    options.calcTimes = false;
    const ResultList rows = q("Text == amongst", options);
    ASSERT_EQ(rows.size(), 1u);
    EXPECT_FALSE(rows[0].startMs);
    EXPECT_FALSE(rows[0].sampleEnd);
    EXPECT_EQ(q("Phonetic == n", options)[0].sampleStart, 20639);
}

TEST_F(EqlAeTest, TimeReferenceMustBeASegmentLevelBelow) {
    QueryOptions options;
    options.timeRefLevel = "Phonetic";
    EXPECT_EQ(*q("Text == amongst", options)[0].sampleStart, 3749);
    options.timeRefLevel = "Tone";
    EXPECT_THROW(q("Text == amongst", options), schema::Error);
}

TEST_F(EqlAeTest, EventRowsHaveTheirPointAndEndZero) {
    const ResultList rows = q("Tone == H*");
    ASSERT_EQ(rows.size(), 20u);
    EXPECT_EQ(rows[0].type, "EVENT");
    EXPECT_EQ(rows[0].startItemId, 181);
    EXPECT_EQ(*rows[0].sampleStart, 8382);
    EXPECT_EQ(*rows[0].sampleEnd, 8382);
    EXPECT_DOUBLE_EQ(*rows[0].startMs, 419.1);
    EXPECT_EQ(*rows[0].endMs, 0.0);
}

TEST_F(EqlAeTest, ConjunctionReportsTheFirstTermsAttribute) {
    const ResultList a = q("[Text == always & Accent == S]");
    ASSERT_EQ(a.size(), 1u);
    EXPECT_EQ(a[0].bundle, "msajc022");
    EXPECT_EQ(a[0].labels, "always");
    EXPECT_EQ(a[0].attribute, "Text");
    const ResultList b = q("[Accent == S & Text == always]");
    ASSERT_EQ(b.size(), 1u);
    EXPECT_EQ(b[0].labels, "S");
    EXPECT_EQ(q("Accent == S").size(), 25u);
    EXPECT_EQ(q("[Text == always & Accent == W]").size(), 0u);
}

TEST_F(EqlAeTest, ThreeItemSequenceSpansFromFirstToLast) {
    const ResultList rows = q("[[Phonetic == N -> Phonetic == s] -> Phonetic == t]");
    ASSERT_EQ(rows.size(), 1u);
    const ResultRow& r = rows[0];
    EXPECT_EQ(r.labels, "N->s->t");
    EXPECT_EQ(r.startItemId, 150);
    EXPECT_EQ(r.endItemId, 152);
    EXPECT_EQ(r.startItemSeqIdx, 4);
    EXPECT_EQ(r.endItemSeqIdx, 6);
    EXPECT_EQ(*r.sampleStart, 8534);
    EXPECT_EQ(*r.sampleEnd, 11933);
    EXPECT_DOUBLE_EQ(*r.startMs, 426.675);
    EXPECT_DOUBLE_EQ(*r.endMs, 596.675);
}

TEST_F(EqlAeTest, ItemLevelSequenceJoinsLabelsWithArrows) {
    const ResultList rows = q("[Text == more -> Text == customers]");
    ASSERT_EQ(rows.size(), 1u);
    EXPECT_EQ(rows[0].bundle, "msajc057");
    EXPECT_EQ(rows[0].labels, "more->customers");
    EXPECT_EQ(rows[0].startItemId, 65);
    EXPECT_EQ(rows[0].endItemId, 73);
}

TEST_F(EqlAeTest, ProjectionPicksOneSideOfASequence) {
    const ResultList left = q("[#Text == more -> Text == customers]");
    ASSERT_EQ(left.size(), 1u);
    EXPECT_EQ(left[0].labels, "more");
    EXPECT_EQ(left[0].endItemId, 65);
    const ResultList right = q("[Text == more -> #Text == customers]");
    ASSERT_EQ(right.size(), 1u);
    EXPECT_EQ(right[0].labels, "customers");
    EXPECT_EQ(right[0].startItemId, 73);
}

TEST_F(EqlAeTest, DominationReturnsTheLeftItemsOnce) {
    const ResultList rows = q("[Syllable == S ^ Phonetic == s]");
    ASSERT_EQ(rows.size(), 9u);
    EXPECT_EQ(rows[0].level, "Syllable");
    EXPECT_EQ(rows[0].startItemId, 103);
}

TEST_F(EqlAeTest, ProjectedDominationReturnsEveryDominatedItem) {
    const ResultList rows = q("[Syllable == S ^ #Phonetic == s]");
    ASSERT_EQ(rows.size(), 10u);
    EXPECT_EQ(rows[0].level, "Phonetic");
    EXPECT_EQ(rows[0].startItemId, 151);
    EXPECT_EQ(rows[0].startItemSeqIdx, 5);
}

TEST_F(EqlAeTest, DominationWorksUpwardsToo) {
    const ResultList rows = q("[Phonetic == s ^ Syllable == S]");
    ASSERT_EQ(rows.size(), 10u);
    EXPECT_EQ(rows[0].level, "Phonetic");
}

TEST_F(EqlAeTest, DominationAcrossSeveralLevels) {
    EXPECT_EQ(q("[Word =~ .* ^ #Phonetic == s]").size(), 16u);
    EXPECT_EQ(q("[Word =~ .* ^ Phonetic == s]").size(), 14u);
    EXPECT_EQ(q("[Intermediate =~ .* ^ Phonetic == n]").size(), 9u);
    EXPECT_EQ(q("[Utterance =~ .* ^ Phonetic == n]").size(), 6u);
}

TEST_F(EqlAeTest, DominationThroughManyToManyLinks) {
    const ResultList rows = q("[Phoneme == t ^ Phonetic == H]");
    ASSERT_EQ(rows.size(), 14u);
    EXPECT_EQ(rows[0].startItemId, 119);
}

TEST_F(EqlAeTest, DominationOfEvents) {
    EXPECT_EQ(q("[Syllable == S ^ Tone == H*]").size(), 20u);
}

TEST_F(EqlAeTest, NumCountsTheDominatedSpan) {
    const ResultList two = q("Num(Word, Syllable) >= 2");
    ASSERT_EQ(two.size(), 19u);
    EXPECT_EQ(two[0].level, "Word");
    EXPECT_EQ(two[0].startItemId, 2);
    EXPECT_EQ(q("Num(Word, Syllable) == 1").size(), 35u);
    EXPECT_EQ(q("Num(Word, Syllable) = 3").size(), 7u);
    EXPECT_EQ(q("Num(Word, Syllable) < 1").size(), 0u);
    EXPECT_EQ(q("Num(Word, Phoneme) > 4").size(), 18u);
    EXPECT_EQ(q("Num(Syllable, Phonetic) == 1").size(), 8u);
}

TEST_F(EqlAeTest, StartMedialAndEndPickChildrenByPlace) {
    const ResultList start = q("Start(Word, Syllable) == 1");
    ASSERT_EQ(start.size(), 54u);
    EXPECT_EQ(start[0].level, "Syllable");
    EXPECT_EQ(start[0].startItemSeqIdx, 1);
    EXPECT_EQ(start[1].startItemSeqIdx, 3);
    // 83 syllables, one of which (msajc010 111) belongs to no word and never matches.
    EXPECT_EQ(q("Start(Word, Syllable) = 0").size(), 28u);
    EXPECT_EQ(q("Medial(Word, Syllable) = 1").size(), 9u);
    EXPECT_EQ(q("Medial(Word, Syllable) = 0").size(), 73u);
    EXPECT_EQ(q("End(Word, Syllable) = T").size(), 54u);
    EXPECT_EQ(q("End(Word, Syllable) = FALSE").size(), 28u);
}

TEST_F(EqlAeTest, FunctionsCombineWithLabelsInAConjunction) {
    EXPECT_EQ(q("[Phoneme == n & Start(Syllable, Phoneme) = 1]").size(), 4u);
    EXPECT_EQ(q("[Syllable == S & Num(Syllable, Phoneme) == 3]").size(), 10u);
}

TEST_F(EqlAeTest, SessionAndBundlePatternsFilterRows) {
    QueryOptions options;
    options.bundlePattern = "msajc003";
    EXPECT_EQ(q("Phonetic == n", options).size(), 2u);
    options.bundlePattern = "";
    options.sessionPattern = "^0000$";
    EXPECT_EQ(q("Phonetic == n", options).size(), 12u);
    options.sessionPattern = "1";
    EXPECT_EQ(q("Phonetic == n", options).size(), 0u);
}

TEST_F(EqlAeTest, UnknownAttributeIsAParseErrorPointingAtIt) {
    EXPECT_EQ(failure("[Syllable == S ^ Phonetik == s]"), std::make_pair(ErrorKind::kParse, 18));
    EXPECT_EQ(failure("Num(Word, Sylable) > 1"), std::make_pair(ErrorKind::kParse, 11));
}

TEST_F(EqlAeTest, BadRegexPointsAtTheLabel) {
    EXPECT_EQ(failure("Phonetic =~ 'a('"), std::make_pair(ErrorKind::kParse, 13));
}

TEST_F(EqlAeTest, SemanticErrorsPointAtTheOperator) {
    EXPECT_EQ(failure("[Phonetic == s ^ Phonetic == n]"),
              std::make_pair(ErrorKind::kInvalidArgument, 16));
    EXPECT_EQ(failure("[Phonetic == s -> Phoneme == n]"),
              std::make_pair(ErrorKind::kInvalidArgument, 16));
    EXPECT_EQ(failure("[Tone == H* ^ Phoneme == s]"),
              std::make_pair(ErrorKind::kInvalidArgument, 13));
    EXPECT_EQ(failure("[Phonetic == s & Phoneme == s]"),
              std::make_pair(ErrorKind::kInvalidArgument, 18));
    EXPECT_EQ(failure("Num(Syllable, Word) >= 1"), std::make_pair(ErrorKind::kInvalidArgument, 15));
}

}  // namespace
}  // namespace prosodb
