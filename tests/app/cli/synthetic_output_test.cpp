// tests/app/cli/synthetic_output_test.cpp: `prosodb compare` and `prosodb visemes` mark, in every
// output format, what they read from synthetic motion capture, and nothing else.
#include <fstream>
#include <iterator>
#include <map>
#include <set>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "app/analysis/synthetic_mark.h"
#include "tests/app/analysis/viseme_corpus.h"
#include "tests/support/cli_runner.h"
#include "tests/support/temp_dir.h"

namespace prosodb {
namespace {

using analysis::kSyntheticDataMarker;

// The six test words of one session, once with takes marked synthetic (as imported from
// prosodb synth-mocap) and once unmarked (as a capture would be), each with its fits.
class SyntheticOutputTest : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        dir = new testing::TempDir;
        for (const bool marked : {true, false}) {
            testing::VisemeCorpusOptions options;
            options.conditions = {"normal"};
            options.marked = marked;
            testing::buildVisemeCorpus(*dir / (marked ? "marked.prosodb" : "captured.prosodb"),
                                       options);
        }
    }
    static void TearDownTestSuite() { delete dir; }

    // AH0 against AH1: the jaw's curve, the durations and the jaw at the midpoint, unless
    // `durationOnly`.
    static testing::CliResult compare(const std::string& corpus,
                                      const std::string& format,
                                      bool durationOnly = false) {
        std::vector<std::string> args{"compare",        (*dir / corpus).string(),
                                      "Phoneme == AH0", "Phoneme == AH1",
                                      "--points",       "3",
                                      "--measure",      "duration",
                                      "--format",       format};
        if (!durationOnly) {
            for (const char* a : {"--measure", "param:OPEN_JAW:mid", "--track", "param:OPEN_JAW"})
                args.emplace_back(a);
        }
        return testing::runCli(args);
    }

    // The value of the last column (`synthetic`) of each CSV or TSV row, by the row's first
    // two cells ("measure,param:OPEN_JAW:mid"); the header under "section,name".
    static std::map<std::string, std::set<std::string>> lastColumn(const std::string& text,
                                                                   char separator) {
        std::map<std::string, std::set<std::string>> out;
        std::istringstream lines(text);
        for (std::string line; std::getline(lines, line);) {
            const auto second = line.find(separator, line.find(separator) + 1);
            out[line.substr(0, second)].insert(line.substr(line.rfind(separator) + 1));
        }
        return out;
    }

    static std::string read(const std::filesystem::path& file) {
        std::ifstream in(file, std::ios::binary);
        return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    }

    static testing::TempDir* dir;
};

testing::TempDir* SyntheticOutputTest::dir = nullptr;

TEST_F(SyntheticOutputTest, TheTableSaysFirstThatItIsSyntheticAndStarsWhatIs) {
    const auto r = compare("marked.prosodb", "table");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(r.out.rfind(std::string(kSyntheticDataMarker) + " (prosodb synth-mocap", 0), 0u)
        << r.out;
    EXPECT_NE(r.out.find("not a recording; the measures and curves marked * come from it"),
              std::string::npos)
        << r.out;
    EXPECT_NE(r.out.find("param:OPEN_JAW:mid *"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("curve param:OPEN_JAW *,"), std::string::npos) << r.out;
    EXPECT_EQ(r.out.find("duration *"), std::string::npos) << r.out;
}

TEST_F(SyntheticOutputTest, TheTableOfACaptureIsNotMarked) {
    const auto r = compare("captured.prosodb", "table");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("param:OPEN_JAW:mid"), std::string::npos) << r.out;
    EXPECT_EQ(r.out.find("SYNTHETIC"), std::string::npos) << r.out;
    EXPECT_EQ(r.out.find(" *"), std::string::npos) << r.out;
}

TEST_F(SyntheticOutputTest, DurationsAloneAreNotMarkedEvenOfSyntheticTakes) {
    const auto table = compare("marked.prosodb", "table", true);
    ASSERT_EQ(table.exitCode, 0) << table.err;
    EXPECT_EQ(table.out.find("SYNTHETIC"), std::string::npos) << table.out;
    const auto csv = compare("marked.prosodb", "csv", true);
    ASSERT_EQ(csv.exitCode, 0) << csv.err;
    for (const auto& [row, values] : lastColumn(csv.out, ',')) {
        if (row != "section,name") {
            EXPECT_EQ(values, std::set<std::string>{"false"}) << row;
        }
    }
}

TEST_F(SyntheticOutputTest, CsvHasASyntheticColumnTrueOnTheRowsOfSyntheticMeasuresAndCurves) {
    const auto r = compare("marked.prosodb", "csv");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(r.out.find('#'), std::string::npos) << "no comment lines: " << r.out;
    const auto column = lastColumn(r.out, ',');
    EXPECT_EQ(column.at("section,name"), std::set<std::string>{"synthetic"});
    EXPECT_EQ(column.at("measure,param:OPEN_JAW:mid"), std::set<std::string>{"true"});
    EXPECT_EQ(column.at("test,param:OPEN_JAW:mid"), std::set<std::string>{"true"});
    EXPECT_EQ(column.at("curve,param:OPEN_JAW"), std::set<std::string>{"true"});
    EXPECT_EQ(column.at("measure,duration"), std::set<std::string>{"false"});
    EXPECT_EQ(column.at("group,Phoneme == AH0"), std::set<std::string>{"false"});
}

TEST_F(SyntheticOutputTest, TsvHasTheSameColumn) {
    const auto r = compare("marked.prosodb", "tsv");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto column = lastColumn(r.out, '\t');
    EXPECT_EQ(column.at("section\tname"), std::set<std::string>{"synthetic"});
    EXPECT_EQ(column.at("curve\tparam:OPEN_JAW"), std::set<std::string>{"true"});
    EXPECT_EQ(column.at("measure\tduration"), std::set<std::string>{"false"});
}

TEST_F(SyntheticOutputTest, CsvOfACaptureIsFalseOnEveryRow) {
    const auto r = compare("captured.prosodb", "csv");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto column = lastColumn(r.out, ',');
    ASSERT_TRUE(column.count("measure,param:OPEN_JAW:mid")) << r.out;
    for (const auto& [row, values] : column) {
        if (row != "section,name") {
            EXPECT_EQ(values, std::set<std::string>{"false"}) << row;
        }
    }
}

TEST_F(SyntheticOutputTest, JsonCarriesTheNoteAndAFlagPerMeasureAndCurve) {
    const auto r = compare("marked.prosodb", "json");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    ASSERT_TRUE(j["synthetic_note"].is_string()) << r.out;
    EXPECT_EQ(j["synthetic_note"].get<std::string>().rfind(kSyntheticDataMarker, 0), 0u);
    ASSERT_EQ(j["measures"].size(), 2u);
    EXPECT_EQ(j["measures"][0]["name"], "duration");
    EXPECT_EQ(j["measures"][0]["synthetic"], false);
    EXPECT_EQ(j["measures"][1]["synthetic"], true);
    ASSERT_EQ(j["curves"].size(), 1u);
    EXPECT_EQ(j["curves"][0]["synthetic"], true);
}

TEST_F(SyntheticOutputTest, JsonOfACaptureHasANullNoteAndNoFlagSet) {
    const auto r = compare("captured.prosodb", "json");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_TRUE(j["synthetic_note"].is_null());
    EXPECT_EQ(j["measures"][1]["synthetic"], false);
    EXPECT_EQ(j["curves"][0]["synthetic"], false);
}

// The CLI draws with app/charts when it was built with Qt; without it there is nothing to mark.
TEST_F(SyntheticOutputTest, ThePlotIsTitledSyntheticOnlyForSyntheticTakes) {
    for (const std::string corpus : {"marked", "captured"}) {
        const std::filesystem::path file = *dir / (corpus + ".svg");
        const auto r = testing::runCli(
            {"compare", (*dir / (corpus + ".prosodb")).string(), "Phoneme == AH0", "Phoneme == AH1",
             "--measure", "duration", "--measure", "param:OPEN_JAW:mid", "--track",
             "param:OPEN_JAW", "--points", "3", "--plot", file.string()});
        if (r.exitCode == 1 &&
            r.err.find("built without the charts library") != std::string::npos) {
            GTEST_SKIP() << "this prosodb has no charts library (Qt): " << r.err;
        }
        ASSERT_EQ(r.exitCode, 0) << r.err;
        const std::string svg = read(file);
        ASSERT_NE(svg.find("<svg"), std::string::npos);
        if (corpus == "marked") {
            EXPECT_NE(svg.find(std::string(kSyntheticDataMarker) +
                               " (prosodb synth-mocap), not a recording"),
                      std::string::npos);
        } else {
            EXPECT_EQ(svg.find("SYNTHETIC"), std::string::npos);
        }
    }
}

TEST_F(SyntheticOutputTest, VisemeCsvHasASyntheticColumnTrueOnlyForSyntheticTakes) {
    for (const std::string corpus : {"marked", "captured"}) {
        const auto r =
            testing::runCli({"visemes", (*dir / (corpus + ".prosodb")).string(), "--format", "csv",
                             "--points", "3", "--query", "Phoneme == AH1"});
        ASSERT_EQ(r.exitCode, 0) << r.err;
        const auto column = lastColumn(r.out, ',');
        EXPECT_EQ(column.at("key,phoneme"), std::set<std::string>{"synthetic"}) << r.out;
        EXPECT_EQ(column.at("AH,AH"), std::set<std::string>{corpus == "marked" ? "true" : "false"})
            << corpus;
    }
}

TEST_F(SyntheticOutputTest, VisemeEvaluationCsvIsMarkedToo) {
    const auto r =
        testing::runCli({"visemes", (*dir / "marked.prosodb").string(), "--format", "csv",
                         "--points", "3", "--evaluate", "--query", "Phoneme == AH1"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto column = lastColumn(r.out, ',');
    EXPECT_EQ(column.at("section,name"), std::set<std::string>{"synthetic"}) << r.out;
    EXPECT_EQ(column.at("all,"), std::set<std::string>{"true"}) << r.out;
}

TEST_F(SyntheticOutputTest, VisemeJsonCarriesTheNoteOnlyForSyntheticTakes) {
    for (const std::string corpus : {"marked", "captured"}) {
        const auto r = testing::runCli({"visemes", (*dir / (corpus + ".prosodb")).string(),
                                        "--points", "3", "--query", "Phoneme == AH1"});
        ASSERT_EQ(r.exitCode, 0) << r.err;
        const auto j = nlohmann::json::parse(r.out);
        if (corpus == "marked") {
            ASSERT_TRUE(j["synthetic_note"].is_string()) << r.out;
            EXPECT_EQ(j["synthetic_note"].get<std::string>().rfind(kSyntheticDataMarker, 0), 0u);
        } else {
            EXPECT_TRUE(j["synthetic_note"].is_null());
        }
    }
}

TEST(SyntheticMarkerText, NamesTheSynthesisWithoutItsLeadingMark) {
    EXPECT_EQ(analysis::syntheticMarkerText("SYNTHETIC: prosodb synth-mocap, seed 7"),
              "SYNTHETIC motion capture (prosodb synth-mocap, seed 7), not a recording");
    EXPECT_EQ(analysis::syntheticMarkerText("SYNTHETIC"),
              "SYNTHETIC motion capture, not a recording");
}

}  // namespace
}  // namespace prosodb
