// tests/db/eql/requery_test.cpp: requery along the sequence and the hierarchy on ae, with
// answers read off its _annot.json files; one output row per input row.
#include "tests/db/eql/ae_fixture.h"

namespace prosodb {
namespace {

using db::eql::HierRequery;
using db::eql::ResultList;
using db::eql::SeqRequery;

class EqlRequeryTest : public EqlAeFixture {};

TEST_F(EqlRequeryTest, SequenceOffsetAndLengthWidenEachHit) {
    SeqRequery how;
    how.offset = -2;
    how.length = 5;
    const ResultList rows = engine->requerySeq(q("[Phoneme == n -> Phoneme == t]"), how);
    ASSERT_EQ(rows.size(), 2u);
    EXPECT_EQ(rows[0].labels, "l->@->n->t->l");  // msajc012 Phoneme 144..148
    EXPECT_EQ(rows[0].startItemId, 144);
    EXPECT_EQ(rows[0].endItemId, 148);
    EXPECT_EQ(rows[1].labels, "s->@->n->t->ei");  // msajc023 Phoneme 101..105
}

TEST_F(EqlRequeryTest, SequenceCountsFromTheEndWhenAsked) {
    SeqRequery how;
    how.offset = 1;
    how.fromEnd = true;
    const ResultList rows = engine->requerySeq(q("[Phonetic == N -> Phonetic == s]"), how);
    ASSERT_EQ(rows.size(), 1u);
    EXPECT_EQ(rows[0].labels, "t");  // the item after msajc003's N s is Phonetic 152 t
    EXPECT_EQ(rows[0].startItemId, 152);
    EXPECT_EQ(*rows[0].sampleStart, 11339);
    EXPECT_EQ(*rows[0].sampleEnd, 11933);
}

TEST_F(EqlRequeryTest, LeavingTheLevelIsAnErrorUnlessIgnored) {
    SeqRequery how;
    how.offset = -1;
    const ResultList hits = q("Text == amongst");  // the first word of msajc003
    EXPECT_THROW(engine->requerySeq(hits, how), schema::Error);
    how.ignoreOutOfBounds = true;
    const ResultList rows = engine->requerySeq(hits, how);
    ASSERT_EQ(rows.size(), 1u);
    EXPECT_TRUE(rows[0].missing);
    EXPECT_EQ(rows[0].bundle, "msajc003");
}

TEST_F(EqlRequeryTest, LengthBelowOneIsRefused) {
    SeqRequery how;
    how.length = 0;
    EXPECT_THROW(engine->requerySeq(q("Text == amongst"), how), schema::Error);
}

TEST_F(EqlRequeryTest, HierarchyDownCollapsesToOneRowPerHit) {
    HierRequery how;
    how.level = "Phoneme";
    const ResultList rows = engine->requeryHier(q("Text =~ '^a[mn].*'"), how);
    ASSERT_FALSE(rows.empty());
    EXPECT_EQ(rows[0].labels, "V->m->V->N->s->t");  // amongst: Phoneme 114..119
    EXPECT_EQ(rows[0].startItemId, 114);
    EXPECT_EQ(rows[0].endItemId, 119);
    EXPECT_EQ(*rows[0].sampleStart, 3749);
}

TEST_F(EqlRequeryTest, HierarchyDownThroughManyToManyReachesSegments) {
    HierRequery how;
    how.level = "Phonetic";
    const ResultList rows = engine->requeryHier(q("Text == amongst"), how);
    ASSERT_EQ(rows.size(), 1u);
    EXPECT_EQ(rows[0].labels, "V->m->V->N->s->t->H");  // Phonetic 147..153
    EXPECT_EQ(*rows[0].sampleEnd, 13483);
}

TEST_F(EqlRequeryTest, HierarchyUpFindsTheDominatingItem) {
    HierRequery how;
    how.level = "Text";
    const ResultList rows = engine->requeryHier(q("Phonetic == n"), how);
    ASSERT_EQ(rows.size(), 12u);
    EXPECT_EQ(rows[0].labels, "friends");  // Phonetic 158 n lies in Word 30
    EXPECT_EQ(rows[0].startItemId, 30);
    EXPECT_EQ(rows[0].attribute, "Text");
}

TEST_F(EqlRequeryTest, WithoutCollapseEachLinkedItemIsARow) {
    HierRequery how;
    how.level = "Syllable";
    how.collapse = false;
    const ResultList rows = engine->requeryHier(q("Text == amongst"), how);
    ASSERT_EQ(rows.size(), 2u);
    EXPECT_EQ(rows[0].labels, "W");
    EXPECT_EQ(rows[1].labels, "S");
}

TEST_F(EqlRequeryTest, UnlinkedHitGivesAMissingRowAndKeepsRowsAligned) {
    HierRequery how;
    how.level = "Word";
    const ResultList rows = engine->requeryHier(q("Syllable =~ .*"), how);
    ASSERT_EQ(rows.size(), 83u);
    std::size_t missing = 0;
    for (const auto& r : rows) missing += r.missing ? 1 : 0;
    EXPECT_EQ(missing, 1u);  // msajc010 Syllable 111 belongs to no word
}

TEST_F(EqlRequeryTest, SameLevelRestoresTimesDroppedByNoTimes) {
    db::eql::QueryOptions options;
    options.calcTimes = false;
    const ResultList hits = q("Text == amongst", options);
    ASSERT_FALSE(hits[0].sampleStart);
    HierRequery how;
    how.level = "Text";
    const ResultList rows = engine->requeryHier(hits, how);
    EXPECT_EQ(*rows[0].sampleStart, 3749);
}

TEST_F(EqlRequeryTest, UnlinkedLevelsAreRefused) {
    HierRequery how;
    how.level = "Phoneme";
    EXPECT_THROW(engine->requeryHier(q("Tone == H*"), how), schema::Error);
    how.level = "Nope";
    EXPECT_THROW(engine->requeryHier(q("Tone == H*"), how), schema::Error);
}

}  // namespace
}  // namespace prosodb
