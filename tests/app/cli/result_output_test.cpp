// tests/app/cli/result_output_test.cpp: EQL hits in emuR's columns as CSV, TSV and JSON, with NA
// for what is missing.
#include "app/cli/result_output.h"

#include <sstream>

#include <CLI/CLI.hpp>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace prosodb::cli {
namespace {

db::eql::ResultRow segmentRow() {
    db::eql::ResultRow row;
    row.labels = "n";
    row.startMs = 1031.875;
    row.endMs = 1195.8125;
    row.session = "0000";
    row.bundle = "msajc003";
    row.startItemId = 147;
    row.endItemId = 147;
    row.level = "Phonetic";
    row.attribute = "Phonetic";
    row.startItemSeqIdx = 2;
    row.endItemSeqIdx = 2;
    row.type = "SEGMENT";
    row.sampleStart = 20637;
    row.sampleEnd = 23915;
    row.sampleRate = 20000;
    return row;
}

std::string printed(const db::eql::ResultList& rows, ResultFormat format) {
    std::ostringstream out;
    printResults(out, rows, format);
    return out.str();
}

TEST(ResultOutputTest, CsvHasEmuRsColumnsInEmuRsOrder) {
    const std::string csv = printed({segmentRow()}, ResultFormat::kCsv);
    EXPECT_EQ(csv,
              "labels,start,end,session,bundle,start_item_id,end_item_id,level,attribute,start_"
              "item_seq_idx,"
              "end_item_seq_idx,type,sample_start,sample_end,sample_rate\n"
              "n,1031.875,1195.8125,0000,msajc003,147,147,Phonetic,Phonetic,2,2,SEGMENT,20637,"
              "23915,20000\n");
}

TEST(ResultOutputTest, TsvSeparatesTheSameCellsByTabs) {
    const std::string tsv = printed({segmentRow()}, ResultFormat::kTsv);
    EXPECT_EQ(
        tsv.substr(tsv.find('\n') + 1),
        "n\t1031.875\t1195."
        "8125\t0000\tmsajc003\t147\t147\tPhonetic\tPhonetic\t2\t2\tSEGMENT\t20637\t23915\t20000\n");
}

TEST(ResultOutputTest, AnItemWithoutTimesHasNaCellsAndJsonNulls) {
    db::eql::ResultRow row = segmentRow();
    row.type = "ITEM";
    row.startMs.reset();
    row.endMs.reset();
    row.sampleStart.reset();
    row.sampleEnd.reset();
    const std::vector<std::string> cells = resultCells(row);
    EXPECT_EQ(cells[1], "NA");
    EXPECT_EQ(cells[2], "NA");
    EXPECT_EQ(cells[12], "NA");
    const nlohmann::json json = nlohmann::json::parse(printed({row}, ResultFormat::kJson));
    ASSERT_EQ(json.size(), 1u);
    EXPECT_TRUE(json[0]["start"].is_null());
    EXPECT_EQ(json[0]["bundle"], "msajc003");
    EXPECT_EQ(json[0]["start_item_seq_idx"], 2);
}

TEST(ResultOutputTest, NoHitsGiveAHeaderAloneOrAnEmptyArray) {
    EXPECT_EQ(printed({}, ResultFormat::kCsv).find('\n') + 1,
              printed({}, ResultFormat::kCsv).size());
    EXPECT_EQ(nlohmann::json::parse(printed({}, ResultFormat::kJson)), nlohmann::json::array());
}

TEST(ResultOutputTest, TheFormatOptionTakesTheFourFormsAndRejectsOthers) {
    for (const auto& [name, expected] :
         std::vector<std::pair<std::string, ResultFormat>>{{"table", ResultFormat::kTable},
                                                           {"csv", ResultFormat::kCsv},
                                                           {"tsv", ResultFormat::kTsv},
                                                           {"json", ResultFormat::kJson}}) {
        CLI::App app("test");
        ResultFormat format = ResultFormat::kTable;
        addResultFormatOption(app, format);
        app.parse(std::vector<std::string>{name, "--format"});
        EXPECT_EQ(format, expected) << name;
    }
    CLI::App app("test");
    ResultFormat format = ResultFormat::kTable;
    addResultFormatOption(app, format);
    EXPECT_THROW(app.parse(std::vector<std::string>{"yaml", "--format"}), CLI::ParseError);
}

}  // namespace
}  // namespace prosodb::cli
