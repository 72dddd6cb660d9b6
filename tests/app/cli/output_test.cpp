// tests/app/cli/output_test.cpp: the shared output options and forms: --format, aligned tables,
// JSON, numbers for people (up to 6 decimals).
#include "app/cli/output.h"

#include <sstream>

#include <CLI/CLI.hpp>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace prosodb::cli {
namespace {

// Parses `args` (after the program name) with a command holding --format.
Format parsedFormat(std::vector<std::string> args) {
    CLI::App app("test");
    Format format = Format::kTable;
    addFormatOption(app, format);
    std::reverse(args.begin(), args.end());  // CLI11 takes the arguments last to first.
    app.parse(args);
    return format;
}

TEST(OutputTest, TheFormatIsATableUnlessJsonIsAskedFor) {
    EXPECT_EQ(parsedFormat({}), Format::kTable);
    EXPECT_EQ(parsedFormat({"--format", "json"}), Format::kJson);
    EXPECT_EQ(parsedFormat({"--format", "table"}), Format::kTable);
}

TEST(OutputTest, AnUnknownFormatIsAUsageError) {
    EXPECT_THROW(parsedFormat({"--format", "xml"}), CLI::ParseError);
}

TEST(OutputTest, ATableAlignsColumnsAndRightAlignsNumbers) {
    Table table({"phoneme", "n"}, {false, true});
    table.add({"AH0", "7"});
    table.add({"AH1", "120"});
    std::ostringstream out;
    table.print(out);
    EXPECT_EQ(out.str(), "phoneme    n\nAH0        7\nAH1      120\n");
}

TEST(OutputTest, JsonIsIndentedByTwoSpacesAndEndsWithANewline) {
    std::ostringstream out;
    printJson(out, nlohmann::json{{"n", 2}});
    EXPECT_EQ(out.str(), "{\n  \"n\": 2\n}\n");
}

TEST(OutputTest, ANumberForPeopleHasNoTrailingZeros) {
    EXPECT_EQ(formatNumber(2.9044501), "2.90445");
    EXPECT_EQ(formatNumber(20000.0), "20000");
    EXPECT_EQ(formatNumber(0.5, 3), "0.5");
}

}  // namespace
}  // namespace prosodb::cli
