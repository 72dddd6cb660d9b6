// tests/db/bulk_load_test.cpp: a bulk load is all or nothing, indexes and foreign keys included.
#include "db/bulk_load.h"

#include <algorithm>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <sqlite3.h>

#include "db/hierarchy_store.h"
#include "tests/db/corpus_fixture.h"
#include "tests/support/annotation_generator.h"

namespace prosodb::db {
namespace {

class BulkLoadTest : public CorpusFixture {
protected:
    // Rows of a query, read through a second connection (what another process sees), joined by ",".
    std::vector<std::string> rows(const std::string& sql) {
        sqlite3* db = nullptr;
        EXPECT_EQ(sqlite3_open_v2((dir / "c.prosodb").c_str(), &db, SQLITE_OPEN_READONLY, nullptr),
                  SQLITE_OK);
        sqlite3_stmt* q = nullptr;
        EXPECT_EQ(sqlite3_prepare_v2(db, sql.c_str(), -1, &q, nullptr), SQLITE_OK)
            << sqlite3_errmsg(db);
        std::vector<std::string> out;
        while (sqlite3_step(q) == SQLITE_ROW) {
            std::string row;
            for (int c = 0; c < sqlite3_column_count(q); ++c) {
                const auto* text = sqlite3_column_text(q, c);
                if (c > 0) row += ',';
                row += text ? reinterpret_cast<const char*>(text) : "NULL";
            }
            out.push_back(row);
        }
        sqlite3_finalize(q);
        sqlite3_close(db);
        return out;
    }
    std::vector<std::string> indexes() {
        return rows("SELECT name, sql FROM sqlite_master WHERE type = 'index' ORDER BY name");
    }
    std::int64_t count(const std::string& table) {
        return std::stoll(rows("SELECT count(*) FROM " + table).at(0));
    }
    // The items of the last level (Phonetic) in the corpus's bundle.
    std::int64_t phonetic() { return corpus->hierarchy().itemCounts(bundleId).back().items; }
};

std::int64_t phoneticIn(const schema::Annotation& a) {
    return std::count_if(a.items.begin(), a.items.end(),
                         [](const schema::Item& i) { return i.level == "Phonetic"; });
}

TEST_F(BulkLoadTest, RollbackLeavesNoItemsAndEveryIndexAsItWas) {
    const auto before = indexes();
    {
        BulkLoad load = corpus->bulkLoad();
        corpus->hierarchy().writeAnnotation(bundleId, testing::thesisAnnotation(40));
        EXPECT_EQ(phonetic(), phoneticIn(testing::thesisAnnotation(40)));
    }
    EXPECT_EQ(count("item"), 0);
    EXPECT_EQ(count("dominance"), 0);
    EXPECT_EQ(indexes(), before);
}

TEST_F(BulkLoadTest, CommitKeepsTheItemsRecreatesTheIndexesAndLeavesNoDanglingReference) {
    const auto before = indexes();
    const schema::Annotation annotation = testing::thesisAnnotation(40);
    {
        BulkLoad load = corpus->bulkLoad();
        corpus->hierarchy().writeAnnotation(bundleId, annotation);
        load.commit();
    }
    EXPECT_EQ(indexes(), before);
    EXPECT_EQ(count("item"), 40);
    EXPECT_TRUE(rows("PRAGMA foreign_key_check").empty());
    EXPECT_EQ(corpus->hierarchy().readAnnotation(bundleId).links.size(), annotation.links.size());
}

TEST_F(BulkLoadTest, ForeignKeysCascadeAgainAfterTheLoad) {
    {
        BulkLoad load = corpus->bulkLoad();
        corpus->hierarchy().writeAnnotation(bundleId, testing::thesisAnnotation(40));
        load.commit();
    }
    corpus->sessions().removeBundle(bundleId);
    EXPECT_EQ(count("item"), 0);
    EXPECT_EQ(count("label"), 0);
    EXPECT_EQ(count("dominance"), 0);
}

TEST_F(BulkLoadTest, RefusesToReplaceABundlesItemsSinceNothingWouldCascade) {
    corpus->hierarchy().writeAnnotation(bundleId, testing::thesisAnnotation(40));
    BulkLoad load = corpus->bulkLoad();
    EXPECT_EQ(errorKindOf([&] {
                  corpus->hierarchy().writeAnnotation(bundleId, testing::thesisAnnotation(20));
              }),
              schema::ErrorKind::kConflict);
    EXPECT_EQ(phonetic(), phoneticIn(testing::thesisAnnotation(40)));
}

}  // namespace
}  // namespace prosodb::db
