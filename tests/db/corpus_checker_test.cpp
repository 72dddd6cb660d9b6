// tests/db/corpus_checker_test.cpp: what `prosodb check` finds, and what repair rebuilds.
#include "db/corpus_checker.h"

#include <gtest/gtest.h>
#include <sqlite3.h>

#include "db/hierarchy_store.h"
#include "db/track_store.h"
#include "tests/db/corpus_fixture.h"
#include "tests/support/annotation_generator.h"

namespace prosodb::db {
namespace {

class CorpusCheckerTest : public CorpusFixture {
protected:
    void SetUp() override {
        CorpusFixture::SetUp();
        corpus->hierarchy().writeAnnotation(bundleId, testing::thesisAnnotation(200));
    }
    // Damages the corpus behind the store's back, as a crash or another tool might.
    void damage(const std::string& sql) {
        sqlite3* db = nullptr;
        ASSERT_EQ(sqlite3_open((dir / "c.prosodb").c_str(), &db), SQLITE_OK);
        ASSERT_EQ(sqlite3_exec(db, sql.c_str(), nullptr, nullptr, nullptr), SQLITE_OK)
            << sqlite3_errmsg(db);
        sqlite3_close(db);
    }
    std::vector<CheckProblem> errors() {
        std::vector<CheckProblem> out;
        for (auto& p : corpus->checker().run()) {
            if (p.severity == Severity::kError) out.push_back(p);
        }
        return out;
    }
};

TEST_F(CorpusCheckerTest, SoundCorpusHasNoErrors) {
    EXPECT_TRUE(errors().empty());
}

TEST_F(CorpusCheckerTest, MissingClosureRowsAreFoundAndRepaired) {
    damage("DELETE FROM dominance WHERE ancestor_id % 3 = 0 OR descendant_id % 5 = 0");
    auto found = errors();
    ASSERT_EQ(found.size(), 1u);
    EXPECT_TRUE(found[0].repairable);
    EXPECT_NE(found[0].message.find("dominance closure"), std::string::npos);
    EXPECT_EQ(corpus->checker().repair(), 1u);
    EXPECT_TRUE(errors().empty());
}

TEST_F(CorpusCheckerTest, WrongDerivedTimesAreFoundAndRepaired) {
    damage("UPDATE item SET derived_start = 7 WHERE local_id = 1");
    const auto found = errors();
    ASSERT_EQ(found.size(), 1u);
    EXPECT_NE(found[0].place.find("Utterance item 1"), std::string::npos);
    corpus->checker().repair();
    EXPECT_TRUE(errors().empty());
}

TEST_F(CorpusCheckerTest, OverlappingSegmentIsFoundWithItsPlace) {
    damage(
        "UPDATE item SET sample_start = sample_start - 50 WHERE local_id = "
        "(SELECT local_id FROM item i JOIN level_def l ON l.id = i.level_id WHERE l.name = "
        "'Phonetic' "
        "AND i.seq_idx = 3)");
    bool overlap = false;
    for (const auto& p : errors())
        overlap |= p.message.find("inside the previous segment") != std::string::npos;
    EXPECT_TRUE(overlap);
}

TEST_F(CorpusCheckerTest, LinkBetweenUndefinedLevelsIsFound) {
    damage(
        "INSERT INTO link (from_id, to_id) SELECT u.id, p.id FROM item u, item p "
        "WHERE u.local_id = 1 AND p.local_id = (SELECT max(local_id) FROM item)");
    bool found = false;
    for (const auto& p : errors())
        found |=
            p.message.find("no link is defined from Utterance to Phonetic") != std::string::npos;
    EXPECT_TRUE(found);
}

TEST_F(CorpusCheckerTest, TrackWhoseDataDoesNotMatchItsHeaderIsFound) {
    schema::Track t;
    t.bundleId = bundleId;
    t.name = "f0";
    t.values = {1, 2, 3, 4};
    corpus->tracks().put(t);
    damage("UPDATE track SET frames = 9");
    const auto found = errors();
    ASSERT_EQ(found.size(), 1u);
    EXPECT_NE(found[0].place.find("track f0"), std::string::npos);
}

TEST_F(CorpusCheckerTest, GapBetweenSegmentsIsAWarningOnly) {
    schema::Annotation a = testing::thesisAnnotation(200);
    for (schema::Item& item : a.items) {
        if (item.level == "Phonetic" && item.sampleStart == 2 * 101) {
            *item.sampleStart += 20;
            *item.sampleDur -= 20;
        }
    }
    corpus->hierarchy().writeAnnotation(bundleId, a);
    EXPECT_TRUE(errors().empty());
    bool gap = false;
    for (const auto& p : corpus->checker().run())
        gap |= p.message.find("gap of 20 samples") != std::string::npos;
    EXPECT_TRUE(gap);
}

}  // namespace
}  // namespace prosodb::db
