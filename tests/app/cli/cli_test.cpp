// tests/app/cli/cli_test.cpp: the prosodb program end to end: init, import audio, info, inspect.
#include <filesystem>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/support/cli_runner.h"
#include "tests/support/signals.h"
#include "tests/support/temp_dir.h"

namespace prosodb {
namespace {

using nlohmann::json;
using testing::runCli;
namespace fs = std::filesystem;

class CliTest : public ::testing::Test {
protected:
    void SetUp() override {
        corpus = (dir / "c.prosodb").string();
        ASSERT_EQ(runCli({"init", corpus}).exitCode, 0);
    }
    json info() {
        const auto r = runCli({"info", corpus, "--format", "json"});
        EXPECT_EQ(r.exitCode, 0) << r.err;
        return json::parse(r.out);
    }
    std::string tone(const std::string& name,
                     int rate = 16000,
                     int channels = 1,
                     long frames = 8000) {
        const auto path = dir / name;
        testing::writeAudio(path, testing::sine(220, rate, frames, channels), rate, channels);
        return path.string();
    }

    testing::TempDir dir;
    std::string corpus;
};

TEST_F(CliTest, AeRecordingImportsWithItsRateChannelsAndSamples) {
    PROSODB_SHARED_FILE(wav, "emu-ae/ae_emuDB/0000_ses/msajc003_bndl/msajc003.wav");
    const auto r = runCli({"import", "audio", corpus, wav.string(), "--session", "0000"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const json summary = info();
    ASSERT_EQ(summary["bundles"].size(), 1u);
    const json& b = summary["bundles"][0];
    EXPECT_EQ(b["name"], "msajc003");
    EXPECT_EQ(b["session"], "0000");
    EXPECT_EQ(b["sample_rate"].get<double>(), 20000);
    EXPECT_EQ(b["channels"], 1);
    EXPECT_EQ(b["samples"], 58089);
    EXPECT_NEAR(b["duration"].get<double>(), 2.90445, 1e-9);
    EXPECT_EQ(b["media"]["status"], "ok");
    EXPECT_EQ(b["media"]["sha256"].get<std::string>().size(), 64u);
    EXPECT_EQ(summary["sessions"][0]["bundles"], 1);
}

TEST_F(CliTest, SeveralFilesOfAnyRateAndChannelsImportTogether) {
    const auto a = tone("a.wav", 44100, 2);
    const auto b = tone("b.flac", 8000, 1);
    const auto c = tone("c.aiff", 22050, 4);
    const auto r = runCli({"import", "audio", corpus, a, b, c, "--session", "loud_1", "--speaker",
                           "JS", "--condition", "loud"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const json summary = info();
    ASSERT_EQ(summary["bundles"].size(), 3u);
    EXPECT_EQ(summary["bundles"][0]["channels"], 2);
    EXPECT_EQ(summary["bundles"][1]["sample_rate"].get<double>(), 8000);
    EXPECT_EQ(summary["bundles"][2]["channels"], 4);
    EXPECT_EQ(summary["sessions"][0]["condition"], "loud");
    EXPECT_EQ(summary["sessions"][0]["speaker"], "JS");
    EXPECT_EQ(summary["bundles"][0]["media"]["path"], "a.wav");
}

TEST_F(CliTest, TruncatedFileFailsNamingItAndLeavesTheCorpusUnchanged) {
    const auto good = tone("good.wav");
    const auto full = tone("full.wav", 16000, 1, 16000);
    testing::truncateCopy(full, dir / "cut.wav", 9000);
    const auto r = runCli({"import", "audio", corpus, good, (dir / "cut.wav").string()});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("prosodb: error: "), std::string::npos);
    EXPECT_NE(r.err.find("cut.wav"), std::string::npos);
    EXPECT_NE(r.err.find("truncated"), std::string::npos);
    EXPECT_TRUE(info()["bundles"].empty());
    EXPECT_TRUE(info()["sessions"].empty());
}

TEST_F(CliTest, NonAudioFileFailsNamingIt) {
    testing::writeText(dir / "notes.txt", "hello\n");
    const auto r = runCli({"import", "audio", corpus, (dir / "notes.txt").string()});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("notes.txt"), std::string::npos);
    EXPECT_TRUE(info()["bundles"].empty());
}

TEST_F(CliTest, ImportingABundleTwiceIsAConflictAndChangesNothing) {
    const auto a = tone("a.wav");
    ASSERT_EQ(runCli({"import", "audio", corpus, a}).exitCode, 0);
    const auto b = tone("b.wav");
    const auto r = runCli({"import", "audio", corpus, b, a});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("bundle a"), std::string::npos) << r.err;
    EXPECT_EQ(info()["bundles"].size(), 1u);
}

TEST_F(CliTest, ConditionContradictingAnExistingSessionIsRefused) {
    ASSERT_EQ(
        runCli({"import", "audio", corpus, tone("a.wav"), "--session", "s1", "--condition", "fast"})
            .exitCode,
        0);
    const auto r = runCli(
        {"import", "audio", corpus, tone("b.wav"), "--session", "s1", "--condition", "slow"});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("condition"), std::string::npos);
    EXPECT_EQ(info()["bundles"].size(), 1u);
}

TEST_F(CliTest, EmbeddedMediaSurvivesTheFileBeingRemoved) {
    const auto a = tone("a.wav");
    ASSERT_EQ(runCli({"import", "audio", corpus, a, "--embed"}).exitCode, 0);
    fs::remove(a);
    const auto r = runCli({"info", corpus, "--format", "json"});
    EXPECT_EQ(r.exitCode, 0);
    EXPECT_EQ(r.err, "");
    EXPECT_EQ(json::parse(r.out)["bundles"][0]["media"]["status"], "embedded");
}

TEST_F(CliTest, MissingMediaIsAWarningNamingThePath) {
    const auto a = tone("a.wav");
    ASSERT_EQ(runCli({"import", "audio", corpus, a}).exitCode, 0);
    fs::remove(a);
    const auto r = runCli({"info", corpus, "--format", "json"});
    EXPECT_EQ(r.exitCode, 0);
    EXPECT_NE(r.err.find("prosodb: warning: "), std::string::npos);
    EXPECT_NE(r.err.find("a.wav"), std::string::npos);
    EXPECT_EQ(json::parse(r.out)["bundles"][0]["media"]["status"], "missing");
}

TEST_F(CliTest, TableInfoListsLevelsWithTheirItemCounts) {
    const auto r = runCli({"info", corpus});
    ASSERT_EQ(r.exitCode, 0);
    EXPECT_NE(r.out.find("Phonetic   SEGMENT"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("levels (6)"), std::string::npos);
}

TEST_F(CliTest, TableInfoSummarisesSessionsAndListsBundlesOnlyWhenAsked) {
    ASSERT_EQ(runCli({"import", "audio", corpus, tone("a.wav"), tone("b.wav"), "--session", "s1"})
                  .exitCode,
              0);
    const auto summary = runCli({"info", corpus});
    ASSERT_EQ(summary.exitCode, 0) << summary.err;
    EXPECT_NE(summary.out.find("sessions (1)"), std::string::npos) << summary.out;
    EXPECT_EQ(summary.out.find("bundles ("), std::string::npos) << summary.out;
    EXPECT_EQ(summary.out.find("a.wav"), std::string::npos) << summary.out;
    EXPECT_NE(summary.out.find("--bundles"), std::string::npos)
        << "the summary says how to list them";

    const auto listed = runCli({"info", corpus, "--bundles"});
    ASSERT_EQ(listed.exitCode, 0) << listed.err;
    EXPECT_NE(listed.out.find("bundles (2)"), std::string::npos) << listed.out;
    EXPECT_NE(listed.out.find("a.wav"), std::string::npos) << listed.out;
    EXPECT_EQ(listed.out.find("takes ("), std::string::npos) << "only the asked-for list";
}

TEST_F(CliTest, InfoAllListsEveryKindAndTheSessionsDuration) {
    ASSERT_EQ(runCli({"import", "audio", corpus, tone("a.wav"), "--session", "s1"}).exitCode, 0);
    const auto r = runCli({"info", corpus, "--all"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    for (const char* title : {"bundles (1)", "tracks (0)", "takes (0)", "fits (0)"})
        EXPECT_NE(r.out.find(title), std::string::npos) << title << " in\n" << r.out;
    EXPECT_EQ(r.out.find("--bundles"), std::string::npos) << "nothing is left to list";
    // 8,000 frames at 16 kHz.
    EXPECT_NE(r.out.find("0.5"), std::string::npos) << r.out;
}

TEST_F(CliTest, InfoOnAFileThatIsNotACorpusIsBadInput) {
    testing::writeText(dir / "x.prosodb", std::string(2048, 'x'));
    const auto r = runCli({"info", (dir / "x.prosodb").string()});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("not a prosodb corpus"), std::string::npos) << r.err;
}

TEST_F(CliTest, InitRefusesToOverwriteACorpus) {
    const auto r = runCli({"init", corpus});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("exists"), std::string::npos);
}

TEST_F(CliTest, BadUsageExitsWithTwoAndHelpWithZero) {
    EXPECT_EQ(runCli({}).exitCode, 2);
    EXPECT_EQ(runCli({"frobnicate"}).exitCode, 2);
    EXPECT_EQ(runCli({"info"}).exitCode, 2);
    EXPECT_EQ(runCli({"info", corpus, "--format", "yaml"}).exitCode, 2);
    const auto help = runCli({"import", "audio", "--help"});
    EXPECT_EQ(help.exitCode, 0);
    EXPECT_NE(help.out.find("--embed"), std::string::npos);
}

TEST_F(CliTest, InspectSummarisesAnAudioFile) {
    const auto a = tone("a.wav", 16000, 2, 16000);
    const auto r = runCli({"inspect", a, "--format", "json"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const json j = json::parse(r.out);
    EXPECT_EQ(j["kind"], "audio");
    EXPECT_EQ(j["channels"], 2);
    EXPECT_EQ(j["samples"], 16000);
    EXPECT_NEAR(j["peak"][0].get<double>(), 0.5, 1e-3);
    const auto bad = runCli({"inspect", (dir / "none.wav").string()});
    EXPECT_EQ(bad.exitCode, 1);
}

}  // namespace
}  // namespace prosodb
