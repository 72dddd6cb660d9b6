// tests/app/cli/formants_command_test.cpp: `prosodb formants FILE` through the program: the
// columns of each format, Praat's frame count, empty cells for missing formants, errors.
#include <algorithm>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/support/cli_runner.h"
#include "tests/support/signals.h"
#include "tests/support/temp_dir.h"
#include "tests/support/vowel_synth.h"

namespace prosodb {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using testing::runCli;

class FormantsCliTest : public ::testing::Test {
protected:
    // 1 s of /a/ at 16 kHz: 152 frames at Praat's defaults.
    fs::path vowel() {
        const auto samples = testing::synthVowels(
            {{1.0, 120, 110, {{730, 80}, {1090, 90}, {2440, 120}, {3400, 200}, {4400, 250}}, {}}},
            16000, 30.0);
        const auto path = dir / "a.wav";
        testing::writeAudio(path, std::vector<float>(samples.begin(), samples.end()), 16000, 1);
        return path;
    }
    static std::vector<std::string> lines(const std::string& text) {
        std::vector<std::string> out;
        std::istringstream in(text);
        for (std::string line; std::getline(in, line);) out.push_back(line);
        return out;
    }
    testing::TempDir dir;
};

TEST_F(FormantsCliTest, CsvHasTimeThenFrequencyAndBandwidthPerFormant) {
    const auto r = runCli({"formants", vowel().string(), "--format", "csv"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto rows = lines(r.out);
    ASSERT_EQ(rows.size(), 153u);
    EXPECT_EQ(rows[0], "time,F1,B1,F2,B2,F3,B3,F4,B4,F5,B5");
    for (std::size_t i = 1; i < rows.size(); ++i)
        EXPECT_EQ(std::count(rows[i].begin(), rows[i].end(), ','), 10) << rows[i];
    // 152 frames 6.25 ms apart centred in the 1 s: the first at (1 - 151 × 0.00625) / 2.
    EXPECT_EQ(rows[1].rfind("0.028125000,", 0), 0u) << rows[1];
    const double f1 = std::stod(rows[80].substr(rows[80].find(',') + 1));
    EXPECT_NEAR(f1, 730.0, 40.0);
}

TEST_F(FormantsCliTest, TsvAndTableHaveTheSameColumns) {
    const auto tsv = runCli({"formants", vowel().string(), "--format", "tsv"});
    ASSERT_EQ(tsv.exitCode, 0) << tsv.err;
    EXPECT_EQ(lines(tsv.out)[0], "time\tF1\tB1\tF2\tB2\tF3\tB3\tF4\tB4\tF5\tB5");
    const auto table = runCli({"formants", vowel().string()});
    ASSERT_EQ(table.exitCode, 0) << table.err;
    const auto rows = lines(table.out);
    EXPECT_EQ(rows.size(), 153u);
    EXPECT_NE(rows[0].find("time"), std::string::npos);
    EXPECT_NE(rows[0].find("B5"), std::string::npos);
}

TEST_F(FormantsCliTest, AFractionalMaximumAddsAColumnLeftEmptyWhereAFrameHasFewer) {
    const auto r = runCli({"formants", vowel().string(), "--format", "csv", "--max-formants", "5.5",
                           "--ceiling", "5000"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto rows = lines(r.out);
    EXPECT_EQ(rows[0], "time,F1,B1,F2,B2,F3,B3,F4,B4,F5,B5,F6,B6");
    // Five resonators below 5 kHz leave the sixth formant empty in most frames.
    const auto empty = std::count_if(rows.begin() + 1, rows.end(), [](const std::string& row) {
        return row.size() >= 2 && row.substr(row.size() - 2) == ",,";
    });
    EXPECT_GT(empty, 0);
}

TEST_F(FormantsCliTest, JsonHasTheSettingsAndOneArrayPerColumn) {
    const auto r = runCli({"formants", vowel().string(), "--format", "json", "--time-step", "0.01",
                           "--window", "0.03", "--pre-emphasis", "60"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const json out = json::parse(r.out);
    EXPECT_EQ(out["algorithm"], "praat-burg");
    EXPECT_EQ(out["settings"]["time_step"], 0.01);
    EXPECT_EQ(out["settings"]["window_length"], 0.03);
    EXPECT_EQ(out["settings"]["pre_emphasis_from"], 60.0);
    EXPECT_DOUBLE_EQ(out["time_step"].get<double>(), 0.01);
    ASSERT_TRUE(out.contains("F5"));
    EXPECT_EQ(out["F1"].size(), out["time"].size());
    EXPECT_EQ(out["B3"].size(), out["time"].size());
}

TEST_F(FormantsCliTest, ANonPositiveCeilingIsAnError) {
    const auto r = runCli({"formants", vowel().string(), "--ceiling", "0"});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("formant ceiling"), std::string::npos) << r.err;
    EXPECT_TRUE(r.out.empty());
}

TEST_F(FormantsCliTest, AMissingFileIsAnError) {
    const auto r = runCli({"formants", (dir / "none.wav").string()});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_FALSE(r.err.empty());
}

TEST_F(FormantsCliTest, AnUnknownFormatIsBadUsage) {
    EXPECT_EQ(runCli({"formants", vowel().string(), "--format", "xml"}).exitCode, 2);
}

}  // namespace
}  // namespace prosodb
