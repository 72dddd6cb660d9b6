// tests/app/pipeline/demo_test.cpp: `prosodb demo` end to end on a few prompts in two sessions
// (needs Festival).
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "app/pipeline/import_festival.h"
#include "tests/support/cli_runner.h"
#include "tests/support/temp_dir.h"

namespace prosodb {
namespace {

using nlohmann::json;
using testing::runCli;

std::string readText(const std::filesystem::path& file) {
    std::ifstream in(file);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

// One demo for the suite, whose tests run in one process (tests/CMakeLists.txt): five prompts
// (marry, judgment, later, about, become: AH0 and AH1 both occur) in a normal and a loud session.
class DemoTest : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        if (!pipeline::findFestival()) return;
        s_dir = std::make_unique<testing::TempDir>();
        s_run = runCli({"demo", (*s_dir / "demo").string(), "--items", "5", "--sessions",
                        "normal_1,loud", "--no-studio"});
    }
    static void TearDownTestSuite() { s_dir.reset(); }
    void SetUp() override {
        if (!s_dir)
            GTEST_SKIP() << "needs Festival (Debian packages festival, festvox-kallpc16k), which "
                            "is not installed";
        ASSERT_EQ(s_run.exitCode, 0) << s_run.err;
    }
    static std::filesystem::path dir() { return *s_dir / "demo"; }
    static json info() {
        return json::parse(
            runCli({"info", (dir() / "demo.prosodb").string(), "--format", "json"}).out);
    }

    static inline std::unique_ptr<testing::TempDir> s_dir;
    static inline testing::CliResult s_run;
};

TEST_F(DemoTest, SaysThatItsMotionCaptureIsSyntheticAndWhereTheReportIs) {
    EXPECT_NE(s_run.err.find("SYNTHETIC"), std::string::npos) << s_run.err;
    EXPECT_NE(s_run.err.find("the report is " + (dir() / "report" / "index.html").string()),
              std::string::npos)
        << s_run.err;
    EXPECT_NE(readText(dir() / "report" / "index.html")
                  .find("motion capture of this corpus is SYNTHETIC"),
              std::string::npos);
}

TEST_F(DemoTest, ItsMotionCaptureFilesSayTheyAreSynthetic) {
    const auto r = runCli(
        {"inspect", (dir() / "mocap" / "normal_1" / "ws_marry.c3d").string(), "--format", "json"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const json summary = json::parse(r.out);
    ASSERT_TRUE(summary.contains("synthetic")) << r.out;
    EXPECT_EQ(summary["synthetic"].get<std::string>().rfind("SYNTHETIC", 0), 0u);
}

TEST_F(DemoTest, SessionsCarryTheirConditionsAndEachHasEveryPrompt) {
    const json i = info();
    ASSERT_EQ(i["sessions"].size(), 2u);
    for (const auto& s : i["sessions"]) {
        EXPECT_EQ(s["bundles"], 5);
        EXPECT_EQ(s["condition"], s["name"] == "loud" ? "loud" : "normal");
    }
}

TEST_F(DemoTest, EveryBundleHasASyntheticTakeItsAlignedTakeAFitAndTracks) {
    const json i = info();
    EXPECT_EQ(i["bundles"].size(), 10u);
    EXPECT_EQ(i["takes"].size(), 20u);
    EXPECT_EQ(i["fits"].size(), 10u);
    std::set<std::string> names;
    for (const auto& t : i["tracks"]) names.insert(t["name"].get<std::string>());
    for (const char* name : {"f0", "intensity", "param:OPEN_JAW", "param:DEP_ORIS", "fit:error_mm",
                             "ws_marry-aligned.lip_aperture"}) {
        EXPECT_TRUE(names.count(name)) << name;
    }
}

TEST_F(DemoTest, TheCorpusIsSegmentedFromItsPromptsAndTheReportScoresTheAligner) {
    const json i = info();
    for (const auto& b : i["bundles"]) EXPECT_TRUE(b["prompt"].is_string()) << b.dump();
    const std::string html = readText(dir() / "report" / "index.html");
    const auto at = html.find("Phone boundaries: ");
    ASSERT_NE(at, std::string::npos);
    // The HMM aligner recovers most of Festival's phone boundaries within 20 ms.
    EXPECT_GE(std::stod(html.substr(at + 18)), 60.0) << html.substr(at, 80);
    const testing::CliResult review =
        runCli({"review", (dir() / "demo.prosodb").string(), "--limit", "3", "--format", "csv"});
    EXPECT_EQ(review.exitCode, 0) << review.err;
    EXPECT_EQ(std::count(review.out.begin(), review.out.end(), '\n'), 4);  // Header and 3 rows.
}

TEST_F(DemoTest, TheReportShowsTheStressEffectTheSynthesiserPutIn) {
    const json c = json::parse(readText(dir() / "report" / "ah0_vs_ah1.json"));
    ASSERT_EQ(c["groups"].size(), 2u);
    EXPECT_GT(c["groups"][0]["n"], 0);
    EXPECT_GT(c["groups"][1]["n"], 0);
    bool found = false;
    for (const auto& m : c["measures"]) {
        if (m["name"] != "param:OPEN_JAW:mid") continue;
        found = true;
        // Stressed AH1 opens the jaw further than unstressed AH0.
        EXPECT_GT(m["groups"][1]["mean"].get<double>(), m["groups"][0]["mean"].get<double>());
    }
    EXPECT_TRUE(found);
    for (const char* file : {"ah0_vs_ah1.csv", "stages.csv", "index.html", "visemes.json",
                             "visemes.csv", "visemes_evaluation.json", "visemes_evaluation.csv"}) {
        EXPECT_GT(std::filesystem::file_size(dir() / "report" / file), 100u) << file;
    }
}

TEST_F(DemoTest, TheReportHasTheVowelChartOfAh0AndAh1WithItsTable) {
    const json i = info();
    std::set<std::string> names;
    for (const auto& t : i["tracks"]) names.insert(t["name"].get<std::string>());
    EXPECT_TRUE(names.count("fm"));
    EXPECT_TRUE(names.count("bw"));
    // The table is what `prosodb vowels` measures on the demo corpus, with the distances added.
    const testing::CliResult vowels =
        runCli({"vowels", (dir() / "demo.prosodb").string(), "Phoneme =~ '^AH[01]$'", "--by",
                "phoneme+stress", "--format", "csv"});
    ASSERT_EQ(vowels.exitCode, 0) << vowels.err;
    std::istringstream cli(vowels.out);
    std::ifstream report(dir() / "report" / "vowels_ah.csv");
    std::string cliLine, reportLine;
    int rows = 0;
    while (std::getline(cli, cliLine) && std::getline(report, reportLine)) {
        EXPECT_EQ(reportLine.substr(0, cliLine.size()), cliLine);
        ++rows;
    }
    EXPECT_EQ(rows, 3);  // Header, AH0, AH1.
    const std::string html = readText(dir() / "report" / "index.html");
    EXPECT_NE(html.find("<h2>Vowel space: AH0 and AH1</h2>"), std::string::npos);
    EXPECT_NE(html.find("<tr><td>AH0</td><td>4</td>"), std::string::npos);
    EXPECT_NE(html.find("<tr><td>AH1</td><td>4</td>"), std::string::npos);
    // Vowel reduction: the unstressed AH0 nearer the centre of the vowel space than AH1.
    EXPECT_NE(html.find("the unstressed vowel is the more central"), std::string::npos);
    // A build with the charts library draws the chart too.
    if (std::filesystem::exists(dir() / "report" / "ah0_vs_ah1.png")) {
        EXPECT_NE(html.find("<img src=\"vowels_ah.png\""), std::string::npos);
        std::ifstream png(dir() / "report" / "vowels_ah.png", std::ios::binary);
        std::string magic(8, '\0');
        png.read(magic.data(), 8);
        EXPECT_EQ(magic, "\x89PNG\r\n\x1a\n");
        const std::string svg = readText(dir() / "report" / "vowels_ah.svg");
        EXPECT_NE(svg.find("<svg"), std::string::npos);
        EXPECT_NE(svg.find("AH1 (n = 4)"), std::string::npos);
    }
}

TEST_F(DemoTest, TheReportHasAVisemeLibraryPerPhonemeAndStressAndItsEvaluationPerWord) {
    const json library = json::parse(readText(dir() / "report" / "visemes.json"));
    EXPECT_EQ(library["format"], "prosodb-viseme-library");
    const json evaluation = json::parse(readText(dir() / "report" / "visemes_evaluation.json"));
    EXPECT_EQ(evaluation["words"].size(), 5u);  // marry, judgment, later, about, become.
    EXPECT_NE(readText(dir() / "report" / "index.html").find("predicted each of 5 words"),
              std::string::npos);
}

TEST_F(DemoTest, TheReportsDataFilesSayWhatComesFromItsSyntheticMotionCapture) {
    const json c = json::parse(readText(dir() / "report" / "ah0_vs_ah1.json"));
    ASSERT_TRUE(c["synthetic_note"].is_string());
    EXPECT_EQ(c["synthetic_note"].get<std::string>().rfind("SYNTHETIC motion capture", 0), 0u);
    // The fitted parameters are marked; duration, f0 and intensity, read from the audio, are not.
    for (const auto& m : c["measures"]) {
        const std::string name = m["name"];
        EXPECT_EQ(m["synthetic"], name.rfind("param:", 0) == 0 || name.rfind("jaw_", 0) == 0 ||
                                      name.rfind("lip_", 0) == 0)
            << name;
    }
    EXPECT_TRUE(
        json::parse(readText(dir() / "report" / "visemes.json"))["synthetic_note"].is_string());
    EXPECT_TRUE(
        json::parse(readText(dir() / "report" / "visemes_evaluation.json"))["synthetic_note"]
            .is_string());
    for (const char* file : {"ah0_vs_ah1.csv", "visemes.csv", "visemes_evaluation.csv"}) {
        const std::string text = readText(dir() / "report" / file);
        const std::string header = text.substr(0, text.find('\n'));
        EXPECT_EQ(header.substr(header.rfind(',') + 1), "synthetic") << file;
        EXPECT_NE(text.find(",true\n"), std::string::npos) << file;
    }
}

TEST_F(DemoTest, RunningAgainReplacesThePreviousDemo) {
    const auto other = *s_dir / "again";
    const auto first =
        runCli({"demo", other.string(), "--items", "1", "--sessions", "normal_1", "--no-studio"});
    ASSERT_EQ(first.exitCode, 0) << first.err;
    const auto again =
        runCli({"demo", other.string(), "--items", "1", "--sessions", "soft", "--no-studio"});
    ASSERT_EQ(again.exitCode, 0) << again.err;
    const json i =
        json::parse(runCli({"info", (other / "demo.prosodb").string(), "--format", "json"}).out);
    ASSERT_EQ(i["sessions"].size(), 1u);
    EXPECT_EQ(i["sessions"][0]["condition"], "soft");
}

TEST_F(DemoTest, ALargeCorpusHasTheAskedNumberOfBundles) {
#if defined(__SANITIZE_ADDRESS__)
    GTEST_SKIP() << "skipped under AddressSanitizer, where 75 demo bundles take minutes; the "
                    "release suite runs it "
                    "(the small demo covers the same code under the sanitizers)";
#endif
    const auto big = *s_dir / "big";
    const auto r = runCli({"demo", big.string(), "--bundles", "75", "--seed", "2", "--no-studio"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const json i =
        json::parse(runCli({"info", (big / "demo.prosodb").string(), "--format", "json"}).out);
    EXPECT_EQ(i["bundles"].size(), 75u);
    ASSERT_EQ(i["sessions"].size(), 2u);  // 71 prompts, then 4 more in the second session.
    EXPECT_EQ(i["fits"].size(), 75u);
}

TEST_F(DemoTest, AnUnknownSessionIsRefused) {
    const auto r =
        runCli({"demo", (*s_dir / "other").string(), "--sessions", "whispered", "--no-studio"});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("no session whispered"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace prosodb
