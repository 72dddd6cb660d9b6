// tests/db/internal/eql/hit_sets_test.cpp: queries the engine runs as a plan (functions,
// domination), on the generated thesis hierarchy, with answers worked out from the generator's
// linking rule.
#include <vector>

#include <gtest/gtest.h>

#include "db/eql/query_engine.h"
#include "db/hierarchy_store.h"
#include "tests/db/corpus_fixture.h"
#include "tests/support/annotation_generator.h"

namespace prosodb::db::eql {
namespace {

// thesisAnnotation(200): 8 Words and 20 Syllables; Syllable j belongs to Word floor(j * 8 / 20),
// so Words 0, 2, 4, 6 have three Syllables (0-2, 5-7, 10-12, 15-17) and Words 1, 3, 5, 7 two
// (3-4, 8-9, 13-14, 18-19). Item i of a level is labelled with the level's first two letters and
// i % 40 ("Wo2", "Sy13").
class EqlHitSetsTest : public CorpusFixture {
protected:
    void SetUp() override {
        CorpusFixture::SetUp();
        corpus->hierarchy().writeAnnotation(bundleId, testing::thesisAnnotation(200, 100));
        engine.emplace(dir / "c.prosodb");
    }

    // The store's places (from 0) of the hits; rows number them as emuR does, from 1.
    std::vector<std::int64_t> seqOf(const std::string& eql) {
        std::vector<std::int64_t> out;
        for (const ResultRow& r : engine->query(eql))
            out.push_back(r.startItemSeqIdx - db::eql::kEmuRSeqIdxBase);
        return out;
    }

    std::optional<QueryEngine> engine;
};

TEST_F(EqlHitSetsTest, NumComparesEachWordsSyllableCount) {
    EXPECT_EQ(seqOf("Num(Word, Syllable) == 3"), (std::vector<std::int64_t>{0, 2, 4, 6}));
    EXPECT_EQ(seqOf("Num(Word, Syllable) < 3"), (std::vector<std::int64_t>{1, 3, 5, 7}));
    EXPECT_TRUE(seqOf("Num(Word, Syllable) > 3").empty());
}

TEST_F(EqlHitSetsTest, StartMedialAndEndPickEachWordsSyllablesByPlace) {
    EXPECT_EQ(seqOf("Start(Word, Syllable) == 1"),
              (std::vector<std::int64_t>{0, 3, 5, 8, 10, 13, 15, 18}));
    EXPECT_EQ(seqOf("Medial(Word, Syllable) == 1"), (std::vector<std::int64_t>{1, 6, 11, 16}));
    EXPECT_EQ(seqOf("End(Word, Syllable) == 1"),
              (std::vector<std::int64_t>{2, 4, 7, 9, 12, 14, 17, 19}));
    EXPECT_EQ(seqOf("End(Word, Syllable) == 0").size(), 12u);
}

TEST_F(EqlHitSetsTest, FunctionRowsCarryTheirLabels) {
    const ResultList rows = engine->query("Start(Word, Syllable) == 1");
    ASSERT_EQ(rows.size(), 8u);
    EXPECT_EQ(rows[1].labels, "Sy3");
    EXPECT_EQ(rows[1].level, "Syllable");
    EXPECT_EQ(rows[1].bundle, "msajc003");
}

TEST_F(EqlHitSetsTest, ProjectedDominationGivesTheDominatedItems) {
    EXPECT_EQ(seqOf("[Word == Wo2 ^ #Syllable =~ .*]"), (std::vector<std::int64_t>{5, 6, 7}));
    EXPECT_EQ(seqOf("[Syllable == Sy6 ^ Word =~ .*]"), (std::vector<std::int64_t>{6}));
    EXPECT_EQ(seqOf("[Word =~ 'Wo[01]' ^ Syllable =~ .*]"), (std::vector<std::int64_t>{0, 1}));
}

TEST_F(EqlHitSetsTest, FunctionsCombineWithDominationAndLabels) {
    EXPECT_EQ(seqOf("[Num(Word, Syllable) == 3 ^ #Syllable =~ .*]"),
              (std::vector<std::int64_t>{0, 1, 2, 5, 6, 7, 10, 11, 12, 15, 16, 17}));
    EXPECT_EQ(seqOf("[Num(Word, Syllable) == 2 ^ Start(Word, Syllable) == 1]"),
              (std::vector<std::int64_t>{1, 3, 5, 7}));
    EXPECT_EQ(seqOf("[Syllable =~ Sy1.* & Start(Word, Syllable) == 1]"),
              (std::vector<std::int64_t>{10, 13, 15, 18}));
}

}  // namespace
}  // namespace prosodb::db::eql
