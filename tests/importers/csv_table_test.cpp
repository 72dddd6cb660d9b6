// tests/importers/csv_table_test.cpp: CSV cells, quoting and the errors of a malformed table.
#include "importers/csv_table.h"

#include <gtest/gtest.h>

#include "schema/error.h"

namespace prosodb {
namespace {

TEST(CsvTable, CellsAreTrimmedAndQuotedCellsKeepCommasQuotesAndLineBreaks) {
    const auto t = importers::parseCsvTable(
        "speaker, sex ,age\r\nkal,m, 40\n\n\"Smith, J\",\"f\",\"said \"\"hi\"\"\nthen\"\n",
        "t.csv");
    ASSERT_EQ(t.columns, (std::vector<std::string>{"speaker", "sex", "age"}));
    ASSERT_EQ(t.rows.size(), 2u);
    EXPECT_EQ(t.rows[0], (std::vector<std::string>{"kal", "m", "40"}));
    EXPECT_EQ(t.rows[1][0], "Smith, J");
    EXPECT_EQ(t.rows[1][2], "said \"hi\"\nthen");
    EXPECT_EQ(t.lines, (std::vector<int>{2, 4}));
}

TEST(CsvTable, ALastRowWithoutLineEndAndEmptyCellsAreRead) {
    const auto t = importers::parseCsvTable("a,b\n1,", "t.csv");
    ASSERT_EQ(t.rows.size(), 1u);
    EXPECT_EQ(t.rows[0], (std::vector<std::string>{"1", ""}));
}

TEST(CsvTable, MalformedTablesAreParseErrorsNamingTheLine) {
    auto message = [](const std::string& text) {
        try {
            importers::parseCsvTable(text, "t.csv");
        } catch (const schema::Error& e) {
            EXPECT_EQ(e.kind(), schema::ErrorKind::kParse);
            return std::string(e.what());
        }
        return std::string("no error");
    };
    EXPECT_NE(message("a,b\n1,2,3\n").find("t.csv:2"), std::string::npos);
    EXPECT_NE(message("a,b\n1,\"2\n").find("unclosed quote"), std::string::npos);
    EXPECT_NE(message("a,a\n").find("twice"), std::string::npos);
    EXPECT_NE(message("a,,b\n").find("no name"), std::string::npos);
    EXPECT_NE(message("\n\n").find("no header"), std::string::npos);
}

}  // namespace
}  // namespace prosodb
