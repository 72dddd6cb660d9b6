// tests/app/cli/delimited_output_test.cpp: CSV quoting (RFC 4180), TSV's flattening and numbers as
// data, as the analysis commands print them.
#include "app/cli/delimited_output.h"

#include <cmath>
#include <limits>
#include <sstream>

#include <gtest/gtest.h>

namespace prosodb::cli {
namespace {

std::string line(const std::vector<std::string>& cells, Delimited kind) {
    std::ostringstream out;
    writeDelimitedLine(out, cells, kind);
    return out.str();
}

TEST(DelimitedOutputTest, CsvLeavesPlainCellsUnquoted) {
    EXPECT_EQ(line({"AH0", "12.5", ""}, Delimited::kCsv), "AH0,12.5,\n");
}

TEST(DelimitedOutputTest, CsvQuotesCellsWithCommasQuotesOrLineBreaksAndDoublesQuotes) {
    EXPECT_EQ(line({"a,b", "say \"hi\"", "two\nlines"}, Delimited::kCsv),
              "\"a,b\",\"say \"\"hi\"\"\",\"two\nlines\"\n");
}

TEST(DelimitedOutputTest, TsvTurnsTabsAndLineBreaksInsideCellsIntoSpaces) {
    EXPECT_EQ(line({"a\tb", "two\nlines", "c,d"}, Delimited::kTsv), "a b\ttwo lines\tc,d\n");
}

TEST(DelimitedOutputTest, ANumberIsTheShortestTextThatReadsBackExactly) {
    EXPECT_EQ(dataNumber(0.1), "0.1");
    EXPECT_EQ(dataNumber(1.0 / 3.0), "0.3333333333333333");
    EXPECT_EQ(std::stod(dataNumber(1.0 / 3.0)), 1.0 / 3.0);
    EXPECT_EQ(dataNumber(20000), "20000");
}

TEST(DelimitedOutputTest, MissingAndInfiniteNumbersAreWrittenAsRReadsThem) {
    EXPECT_EQ(dataNumber(std::numeric_limits<double>::quiet_NaN()), "NA");
    EXPECT_EQ(dataNumber(std::numeric_limits<double>::infinity()), "Inf");
    EXPECT_EQ(dataNumber(-std::numeric_limits<double>::infinity()), "-Inf");
}

}  // namespace
}  // namespace prosodb::cli
