// tests/db/internal/eql/item_reader_test.cpp: the EQL engine's id index, id arrays and batch item
// reads.
#include "db/internal/eql/item_reader.h"

#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <sqlite3.h>

#include "db/hierarchy_store.h"
#include "db/internal/sqlite.h"
#include "tests/db/corpus_fixture.h"
#include "tests/support/annotation_generator.h"

namespace prosodb::db::eql {
namespace {

TEST(EqlIdIndexTest, FindsThePositionOfEachIdOfANarrowRange) {
    const std::vector<schema::RowId> ids{12, 10, 15};
    const IdIndex index(ids);
    EXPECT_EQ(index.find(10), 1);
    EXPECT_EQ(index.find(15), 2);
    EXPECT_EQ(index.find(11), -1);
    EXPECT_EQ(index.find(9), -1);
    EXPECT_EQ(index.find(16), -1);
}

TEST(EqlIdIndexTest, FindsThePositionOfEachIdOfAWideRange) {
    const std::vector<schema::RowId> ids{5000000, 1, 70000};
    const IdIndex index(ids);
    EXPECT_EQ(index.find(5000000), 0);
    EXPECT_EQ(index.find(1), 1);
    EXPECT_EQ(index.find(70000), 2);
    EXPECT_EQ(index.find(69999), -1);
}

TEST(EqlIdArrayTest, IsAJsonArrayOfTheIds) {
    EXPECT_EQ(idArray(std::vector<schema::RowId>{1, 22, 333}), "[1,22,333]");
    EXPECT_EQ(idArray(std::vector<schema::RowId>{}), "[]");
}

TEST(EqlIdRunArrayTest, JoinsIdsAtMostTheGapApartIntoOneRunOfFirstIdAndLength) {
    // 10..12 and 14 are one run with gap 1 (13 is read and skipped); 17 is three rows on.
    const IdRuns runs = idRunArray(std::vector<schema::RowId>{10, 11, 12, 14, 17}, 1);
    EXPECT_EQ(runs.array, fmt::format("[{},{}]", (10LL << 20) | 4, 17LL << 20));
    EXPECT_EQ(runs.runs, 2u);
    EXPECT_EQ(idRunArray(std::vector<schema::RowId>{10, 14, 17}, 0).array,
              fmt::format("[{},{},{}]", 10LL << 20, 14LL << 20, 17LL << 20));
    EXPECT_EQ(idRunArray(std::vector<schema::RowId>{}, 2).array, "[]");
}

TEST(EqlIdRunArrayTest, SplitsRunsLongerThanTwoToTheTwentiethIds) {
    std::vector<schema::RowId> ids((1 << 20) + 1);
    for (std::size_t i = 0; i < ids.size(); ++i) ids[i] = static_cast<schema::RowId>(i) + 1;
    EXPECT_EQ(idRunArray(ids, 0).array,
              fmt::format("[{},{}]", (1LL << 20) | ((1 << 20) - 1), (1LL + (1 << 20)) << 20));
}

TEST(EqlIdRunArrayTest, RefusesIdsOfTwoToTheFortyThirdOrMore) {
    const std::vector<schema::RowId> ids{1, schema::RowId{1} << 43};
    try {
        idRunArray(ids, 2);
        FAIL() << "no error";
    } catch (const schema::Error& e) {
        EXPECT_EQ(e.kind(), schema::ErrorKind::kUnsupported);
    }
    EXPECT_NO_THROW(idRunArray(std::vector<schema::RowId>{1, (schema::RowId{1} << 43) - 1}, 2));
}

class EqlItemReaderTest : public CorpusFixture {
protected:
    void SetUp() override {
        CorpusFixture::SetUp();
        // 85 Phonetic segments: item i starts at i * 101 samples, lasts 100, is labelled "Ph<i %
        // 40>".
        corpus->hierarchy().writeAnnotation(bundleId, testing::thesisAnnotation(200, 100));
        db.emplace((dir / "c.prosodb").string(), SQLITE_OPEN_READONLY, "c.prosodb");
        internal::Statement q(*db,
                              "SELECT i.id, a.id FROM item i JOIN level_def l ON l.id = i.level_id "
                              "JOIN attribute_def a ON a.level_id = l.id AND a.position = 0 "
                              "WHERE l.name = 'Phonetic' ORDER BY i.seq_idx");
        while (q.step()) {
            phonetic.push_back(q.int64(0));
            attribute = q.int64(1);
        }
    }

    std::optional<internal::Database> db;
    std::vector<schema::RowId> phonetic;  // By seq_idx.
    std::int64_t attribute = 0;
};

TEST_F(EqlItemReaderTest, ReadsTheRowsOfSortedIdsInTheirOrder) {
    ASSERT_EQ(phonetic.size(), 85u);
    const std::vector<schema::RowId> ids{phonetic[0], phonetic[3], phonetic[4], phonetic[84]};
    ItemReader reader(*db);
    const std::vector<ItemColumns> items = reader.items(ids, schema::LevelType::kSegment);
    ASSERT_EQ(items.size(), 4u);
    const std::int64_t seq[] = {0, 3, 4, 84};
    for (std::size_t i = 0; i < 4; ++i) {
        EXPECT_EQ(items[i].id, ids[i]);
        EXPECT_EQ(items[i].bundleId, bundleId);
        EXPECT_EQ(items[i].seqIdx, seq[i]);
        EXPECT_EQ(items[i].sampleStart, seq[i] * 101);
        EXPECT_EQ(items[i].sampleDur, 100);
        EXPECT_FALSE(items[i].samplePoint);
    }
}

TEST_F(EqlItemReaderTest, ReadsIdsOfOneRunWithTheRowsBetweenThemSkipped) {
    ItemReader reader(*db);
    // phonetic[1] and [2] lie inside the run from [0] to [3] and are not asked for.
    ASSERT_EQ(phonetic[3] - phonetic[0], 3) << "the level was written as one run of ids";
    const std::vector<ItemColumns> items = reader.items(
        std::vector<schema::RowId>{phonetic[0], phonetic[3]}, schema::LevelType::kSegment);
    ASSERT_EQ(items.size(), 2u);
    EXPECT_EQ(items[0].seqIdx, 0);
    EXPECT_EQ(items[1].seqIdx, 3);
}

TEST_F(EqlItemReaderTest, LabelsAreTheSameBySeekAndByScan) {
    const std::vector<schema::RowId> ids{phonetic[1], phonetic[41], phonetic[80]};
    ItemReader reader(*db);
    const std::vector<std::string> expected{"Ph1", "Ph1", "Ph0"};
    EXPECT_EQ(reader.labels(ids, attribute, 1000), expected);  // Few ids: a seek each.
    EXPECT_EQ(reader.labels(ids, attribute, 3), expected);     // Most of the level: one scan.
}

TEST_F(EqlItemReaderTest, AnItemWithoutTheAttributeHasAnEmptyLabel) {
    ItemReader reader(*db);
    EXPECT_EQ(reader.labels(std::vector<schema::RowId>{phonetic[2]}, attribute + 1000, 10),
              std::vector<std::string>{""});
}

TEST_F(EqlItemReaderTest, AMissingIdIsACorruptStoreNamingIt) {
    ItemReader reader(*db);
    try {
        reader.items(std::vector<schema::RowId>{phonetic[0], 999999}, schema::LevelType::kSegment);
        FAIL() << "no error";
    } catch (const schema::Error& e) {
        EXPECT_EQ(e.kind(), schema::ErrorKind::kCorrupt);
        EXPECT_NE(e.message().find("999999"), std::string::npos) << e.message();
    }
}

}  // namespace
}  // namespace prosodb::db::eql
