// tests/studio/models/result_table_model_test.cpp: the results model's own sorting and filtering:
// order, stability, case folding, number cells, missing rows, and agreement with the cells' display
// text.
#include "app/studio/models/result_table_model.h"

#include <QItemSelectionModel>
#include <QPersistentModelIndex>

#include <gtest/gtest.h>

#include "db/eql/query_engine.h"
#include "tests/studio/qt_app.h"

namespace prosodb::studio {
namespace {

db::eql::ResultRow hit(const std::string& labels, double startMs, const std::string& bundle) {
    db::eql::ResultRow r;
    r.labels = labels;
    r.startMs = startMs;
    r.endMs = startMs + 10;
    r.session = "0000";
    r.bundle = bundle;
    r.level = "Phonetic";
    r.attribute = "Phonetic";
    r.type = "SEGMENT";
    r.sampleStart = static_cast<std::int64_t>(startMs * 20);
    r.sampleEnd = static_cast<std::int64_t>(startMs * 20 + 199);
    r.sampleRate = 20000;
    return r;
}

std::vector<std::string> labelsOf(const ResultTableModel& m) {
    std::vector<std::string> out;
    for (int r = 0; r < m.rowCount(); ++r) out.push_back(m.row(r).labels);
    return out;
}

class ResultTableModelTest : public ::testing::Test {
protected:
    void SetUp() override {
        testing::ensureQtApp();
        db::eql::ResultRow missing;
        missing.missing = true;
        missing.session = "0001";
        missing.bundle = "Beta";
        missing.labels = "zz";
        missing.sampleRate = 44100;
        model.setRows({hit("n", 894.975, "msajc012"), hit("B", 10.5, "msajc003"),
                       hit("a", 300, "msajc010"), hit("n", 12.25, "msajc003"), missing});
    }
    ResultTableModel model;
};

TEST_F(ResultTableModelTest, TextColumnsSortByTheirBytesKeepingTheQueryOrderOfEqualLabels) {
    // The missing row shows no labels, so it sorts as empty text.
    model.sort(0, Qt::AscendingOrder);
    EXPECT_EQ(labelsOf(model), (std::vector<std::string>{"zz", "B", "a", "n", "n"}));
    // The two "n" rows keep the query's order: 894.975 ms before 12.25 ms.
    EXPECT_DOUBLE_EQ(*model.row(3).startMs, 894.975);
    model.sort(0, Qt::DescendingOrder);
    EXPECT_EQ(labelsOf(model), (std::vector<std::string>{"n", "n", "a", "B", "zz"}));
    EXPECT_DOUBLE_EQ(*model.row(0).startMs, 894.975);
    model.sort(-1);
    EXPECT_EQ(labelsOf(model), (std::vector<std::string>{"n", "B", "a", "n", "zz"}));
}

TEST_F(ResultTableModelTest, NumberColumnsSortByValueWithAMissingTimeFirst) {
    model.sort(1, Qt::AscendingOrder);
    EXPECT_EQ(labelsOf(model), (std::vector<std::string>{"zz", "B", "n", "a", "n"}));
}

TEST_F(ResultTableModelTest, TheFilterIgnoresCaseAndFindsNumbersAsTheyAreShown) {
    model.setFilter("MSAJC003");
    EXPECT_EQ(model.rowCount(), 2);
    model.setFilter("894.975");  // start, as displayed with three decimals
    EXPECT_EQ(labelsOf(model), std::vector<std::string>{"n"});
    model.setFilter("12.250");
    EXPECT_EQ(labelsOf(model), std::vector<std::string>{"n"});
    model.setFilter("17899");  // sample_start of the first row
    EXPECT_EQ(model.rowCount(), 1);
    // A missing row shows only its session, bundle and sample rate.
    model.setFilter("zz");
    EXPECT_EQ(model.rowCount(), 0);
    model.setFilter("44100");
    EXPECT_EQ(labelsOf(model), std::vector<std::string>{"zz"});
    model.setFilter("beta");
    EXPECT_EQ(model.rowCount(), 1);
    model.setFilter(QString());
    EXPECT_EQ(model.rowCount(), 5);
}

TEST_F(ResultTableModelTest, NonAsciiFilterTextFoldsCaseAsUnicodeDoes) {
    db::eql::ResultList rows{hit("Ärger", 1, "b1"), hit("ärger", 2, "b2"), hit("arger", 3, "b3")};
    model.setRows(std::move(rows));
    model.setFilter(QStringLiteral("ÄRG"));
    EXPECT_EQ(model.rowCount(), 2);
}

TEST_F(ResultTableModelTest, NewRowsKeepTheSortAndTheFilter) {
    model.sort(1, Qt::DescendingOrder);
    model.setFilter("msajc0");
    model.setRows({hit("x", 1, "msajc001"), hit("y", 3, "other"), hit("z", 2, "msajc002")});
    EXPECT_EQ(labelsOf(model), (std::vector<std::string>{"z", "x"}));
}

TEST_F(ResultTableModelTest, ASelectedRowStaysSelectedWhenTheTableIsSorted) {
    QItemSelectionModel selection(&model);
    selection.select(model.index(2, 0),
                     QItemSelectionModel::Select | QItemSelectionModel::Rows);  // "a"
    model.sort(0, Qt::AscendingOrder);
    const QModelIndexList rows = selection.selectedRows();
    ASSERT_EQ(rows.size(), 1);
    EXPECT_EQ(model.row(rows[0].row()).labels, "a");
    EXPECT_EQ(rows[0].row(), 2);
}

TEST_F(ResultTableModelTest, FilteredRowsAreThoseWhoseDisplayedCellsContainTheText) {
    PROSODB_AE_CORPUS(ae);
    db::eql::QueryEngine engine(ae);
    const db::eql::ResultList all = engine.query("[Syllable =~ .* ^ #Phonetic =~ .*]");
    ASSERT_GT(all.size(), 100u);
    model.setRows(all);
    for (const QString& needle :
         {QStringLiteral("msajc0"), QStringLiteral("4.9"), QStringLiteral("20000"),
          QStringLiteral("S"), QStringLiteral("-"), QStringLiteral("1"), QStringLiteral("seg"),
          QStringLiteral("ITEM")}) {
        int expected = 0;
        for (const db::eql::ResultRow& r : all) {
            bool any = false;
            for (int c = 0; c < model.columnCount() && !any; ++c)
                any = ResultTableModel::cellText(r, c).contains(needle, Qt::CaseInsensitive);
            expected += any;
        }
        model.setFilter(needle);
        EXPECT_EQ(model.rowCount(), expected) << needle.toStdString();
    }
}

// Hits of bundle `bundleId` whose chain is item row `item`.
db::eql::ResultRow bundleHit(const std::string& labels,
                             double startMs,
                             schema::RowId bundleId,
                             schema::RowId item) {
    db::eql::ResultRow r = hit(labels, startMs, "b" + std::to_string(bundleId));
    r.bundleId = bundleId;
    r.startRowId = r.endRowId = item;
    return r;
}

TEST_F(ResultTableModelTest, ReplacedRowsOfABundleKeepTheirPlaceAndFollowTheFilter) {
    model.setRows(
        {bundleHit("a", 10, 1, 11), bundleHit("b", 40, 1, 12), bundleHit("c", 70, 2, 21)});
    model.setFilter("40.000");
    ASSERT_EQ(labelsOf(model), (std::vector<std::string>{"b"}));
    // b's start moved: the filter no longer finds it; moved back, it does again.
    ASSERT_TRUE(model.replaceBundleRows(1, {bundleHit("a", 10, 1, 11), bundleHit("b", 45, 1, 12)}));
    EXPECT_TRUE(labelsOf(model).empty());
    ASSERT_TRUE(model.replaceBundleRows(1, {bundleHit("a", 10, 1, 11), bundleHit("b", 40, 1, 12)}));
    EXPECT_EQ(labelsOf(model), (std::vector<std::string>{"b"}));
    model.setFilter({});
    EXPECT_EQ(labelsOf(model), (std::vector<std::string>{"a", "b", "c"}));
    EXPECT_FALSE(model.replaceBundleRows(3, {}));
    EXPECT_EQ(model.allRows().size(), 3u);
}

TEST_F(ResultTableModelTest, ABundleWithOtherHitsGetsThemInTheOldOnesPlace) {
    model.setRows({bundleHit("c", 5, 2, 21), bundleHit("a", 10, 1, 11), bundleHit("b", 20, 1, 12),
                   bundleHit("d", 30, 3, 31)});
    ASSERT_TRUE(model.replaceBundleRows(
        1, {bundleHit("a", 10, 1, 11), bundleHit("a2", 15, 1, 13), bundleHit("b", 20, 1, 12)}));
    EXPECT_EQ(labelsOf(model), (std::vector<std::string>{"c", "a", "a2", "b", "d"}));
    ASSERT_TRUE(model.replaceBundleRows(1, {bundleHit("a", 10, 1, 11)}));
    EXPECT_EQ(labelsOf(model), (std::vector<std::string>{"c", "a", "d"}));
}

}  // namespace
}  // namespace prosodb::studio
