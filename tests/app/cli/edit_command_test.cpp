// tests/app/cli/edit_command_test.cpp: `prosodb edit` end to end on a fresh import of ae's
// msajc003, and `prosodb edit ... track` on a constructed corpus read back through compare.
#include <filesystem>
#include <sstream>
#include <string>
#include <tuple>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/app/analysis/track_corpus.h"
#include "tests/support/cli_runner.h"
#include "tests/support/temp_dir.h"

namespace prosodb {
namespace {

using testing::runCli;

// From msajc003_annot.json: Phonetic 147 "V" starts at sample 3749 and lasts 1389 samples,
// 148 "m" follows at 5139 for 1664; Tone 181 "H*" is at 8382; Word 2 "amongst" spans 3749..13483.
class EditCliTest : public ::testing::Test {
protected:
    void SetUp() override {
        const auto ae = testing::sharedData() / "emu-ae/ae_emuDB";
        if (testing::sharedData().empty() || !std::filesystem::exists(ae)) {
            GTEST_SKIP() << "needs ../shared/data/emu-ae/ae_emuDB, which is not there";
        }
        corpus = (dir / "ae.prosodb").string();
        ASSERT_EQ(runCli({"init", corpus}).exitCode, 0);
        ASSERT_EQ(runCli({"import", "emudb", corpus, ae.string(), "--no-tracks"}).exitCode, 0);
    }

    std::string queryCsv(const std::string& eql) {
        const auto r = runCli({"query", corpus, eql, "--format", "csv", "--bundle", "msajc003"});
        EXPECT_EQ(r.exitCode, 0) << r.err;
        return r.out;
    }

    testing::TempDir dir;
    std::string corpus;
};

TEST_F(EditCliTest, MoveBoundaryMovesBothSegmentsAndTheWordsStartFollows) {
    const auto r =
        runCli({"edit", corpus, "--user", "jh", "move-boundary", "--bundle", "msajc003", "--level",
                "Phonetic", "--item", "147", "--side", "start", "--to-sample", "3800"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const std::string phones = queryCsv("Phonetic == V");
    EXPECT_NE(phones.find(",147,147,Phonetic,Phonetic,1,1,SEGMENT,3800,5138,20000"),
              std::string::npos)
        << phones;
    const std::string words = queryCsv("Text == amongst");
    EXPECT_NE(words.find(",ITEM,3800,13483,20000"), std::string::npos) << words;
}

TEST_F(EditCliTest, TheLogTableCutsASchemaEditsDefinitionsButJsonKeepsThemWhole) {
    ASSERT_EQ(runCli({"schema", corpus, "add-level", "Break", "--type", "EVENT"}).exitCode, 0);
    const auto table = runCli({"edit", corpus, "log"});
    ASSERT_EQ(table.exitCode, 0) << table.err;
    std::istringstream lines(table.out);
    std::string line;
    int rows = 0;
    while (std::getline(lines, line)) {
        EXPECT_LT(line.size(), 320u) << line;
        ++rows;
    }
    EXPECT_EQ(rows, 2);  // Header and the edit.
    EXPECT_NE(table.out.find("...  "), std::string::npos) << table.out;
    const auto whole = runCli({"edit", corpus, "log", "--format", "json"});
    ASSERT_EQ(whole.exitCode, 0) << whole.err;
    EXPECT_TRUE(nlohmann::json::parse(whole.out)[0]["after"].contains("definitions"));
}

TEST_F(EditCliTest, ACrossingBoundaryIsRefusedWithExitCodeOneAndAMessage) {
    const auto r = runCli({"edit", corpus, "move-boundary", "--bundle", "msajc003", "--level",
                           "Phonetic", "--item", "147", "--side", "end", "--to-sample", "7000"});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("prosodb: error: 0000/msajc003: Phonetic item 147"), std::string::npos)
        << r.err;
    EXPECT_NE(queryCsv("Phonetic == V").find(",SEGMENT,3749,5138,20000"), std::string::npos);
}

TEST_F(EditCliTest, UndoRedoAndTheLogWorkAcrossSeparateRuns) {
    ASSERT_EQ(runCli({"edit", corpus, "--user", "jh", "move-event", "--bundle", "msajc003",
                      "--level", "Tone", "--item", "181", "--to-sample", "8400"})
                  .exitCode,
              0);
    ASSERT_EQ(runCli({"edit", corpus, "--user", "jh", "set-label", "--bundle", "msajc003",
                      "--level", "Tone", "--item", "181", "L*"})
                  .exitCode,
              0);
    EXPECT_NE(queryCsv("Tone == L*").find(",181,181,Tone,Tone,1,1,EVENT,8400,8400,20000"),
              std::string::npos);

    ASSERT_EQ(runCli({"edit", corpus, "undo"}).exitCode, 0);
    EXPECT_NE(queryCsv("Tone == H*").find(",181,181,Tone,Tone,1,1,EVENT,8400,8400,20000"),
              std::string::npos);
    const auto log = runCli({"edit", corpus, "log", "--format", "json"});
    ASSERT_EQ(log.exitCode, 0) << log.err;
    const auto entries = nlohmann::json::parse(log.out);
    ASSERT_EQ(entries.size(), 2u);
    EXPECT_EQ(entries[0]["operation"], "move-event");
    EXPECT_EQ(entries[0]["user"], "jh");
    EXPECT_EQ(entries[0]["bundle"], "0000/msajc003");
    EXPECT_EQ(entries[1]["state"], "undone");
    EXPECT_EQ(entries[1]["after"][0]["labels"]["Tone"], "L*");

    ASSERT_EQ(runCli({"edit", corpus, "redo"}).exitCode, 0);
    EXPECT_NE(queryCsv("Tone == L*").find(",EVENT,8400,8400,20000"), std::string::npos);
    EXPECT_EQ(runCli({"edit", corpus, "redo"}).exitCode, 1);
}

TEST_F(EditCliTest, SplitThenMergeGivesBackTheSegmentWithTheJoinedLabel) {
    const auto split = runCli({"edit", corpus, "split", "--bundle", "msajc003", "--level",
                               "Phonetic", "--item", "147", "--to-sample", "4000", "zz"});
    ASSERT_EQ(split.exitCode, 0) << split.err;
    EXPECT_NE(queryCsv("Phonetic == V").find(",SEGMENT,3749,3999,20000"), std::string::npos);
    EXPECT_NE(queryCsv("Phonetic == zz").find(",SEGMENT,4000,5138,20000"), std::string::npos);
    const auto merge = runCli(
        {"edit", corpus, "merge", "--bundle", "msajc003", "--level", "Phonetic", "--item", "147"});
    ASSERT_EQ(merge.exitCode, 0) << merge.err;
    EXPECT_NE(
        queryCsv("Phonetic == Vzz").find(",147,147,Phonetic,Phonetic,1,1,SEGMENT,3749,5138,20000"),
        std::string::npos);
    EXPECT_EQ(queryCsv("Phonetic == zz").find("SEGMENT"), std::string::npos);
}

TEST_F(EditCliTest, AddedAndDeletedEventsAreUndoneInTurn) {
    const auto add = runCli({"edit", corpus, "add-event", "--bundle", "msajc003", "--level", "Tone",
                             "--to-sample", "9000", "!H"});
    ASSERT_EQ(add.exitCode, 0) << add.err;
    EXPECT_NE(queryCsv("Tone == !H").find(",EVENT,9000,9000,20000"), std::string::npos);
    ASSERT_EQ(runCli({"edit", corpus, "delete-event", "--bundle", "msajc003", "--level", "Tone",
                      "--item", "181"})
                  .exitCode,
              0);
    EXPECT_EQ(queryCsv("Tone == H*").find(",181,181,"), std::string::npos);
    ASSERT_EQ(runCli({"edit", corpus, "undo"}).exitCode, 0);
    EXPECT_NE(queryCsv("Tone == H*").find(",181,181,Tone,Tone,1,1,EVENT,8382,8382,20000"),
              std::string::npos);
    ASSERT_EQ(runCli({"edit", corpus, "undo"}).exitCode, 0);
    EXPECT_EQ(queryCsv("Tone == !H").find("EVENT"), std::string::npos);
}

TEST_F(EditCliTest, ASplitTooCloseToTheSegmentsStartIsRefused) {
    const auto r = runCli({"edit", corpus, "split", "--bundle", "msajc003", "--level", "Phonetic",
                           "--item", "147", "--to-sample", "3750", "@"});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("shorter than 2 samples"), std::string::npos) << r.err;
}

TEST_F(EditCliTest, AnIllegalTimeIsRefusedBeforeTouchingTheCorpus) {
    const auto r = runCli({"edit", corpus, "move-event", "--bundle", "msajc003", "--level", "Tone",
                           "--item", "181", "--to", "99"});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_EQ(runCli({"edit", corpus, "log", "--format", "json"}).out, "[]\n");
}

// buildF0GroupCorpus: b0..b3 (Phone a) have constant f0 of 100, 102, 104, 106 Hz, b4..b7 (b)
// 110..116 Hz, 100 Hz frames at k / 100 s; each segment holds the 20 frames 0.10..0.29 s. So
// f0:mean of a is 103 Hz; with frame 20 of b0 moved to 300 Hz, b0's mean is (19 · 100 + 300) / 20
// = 110 and a's (110 + 102 + 104 + 106) / 4 = 105.5; with b0's frames in the segment deleted, a
// has 3 tokens of mean 104.
class EditTrackCliTest : public ::testing::Test {
protected:
    void SetUp() override {
        corpus = (dir / "c.prosodb").string();
        testing::buildF0GroupCorpus(corpus);
    }

    // Group a's f0:mean (n and mean) and the corrected tracks compare states.
    std::tuple<int, double, nlohmann::json> compareA() {
        const auto r = runCli({"compare", corpus, "Phone == a", "Phone == b", "--measure",
                               "f0:mean", "--format", "json"});
        EXPECT_EQ(r.exitCode, 0) << r.err;
        const auto j = nlohmann::json::parse(r.out);
        for (const auto& m : j["measures"]) {
            if (m["name"] == "f0:mean")
                return {m["groups"][0]["n"].get<int>(), m["groups"][0]["mean"].get<double>(),
                        j["corrected_tracks"]};
        }
        ADD_FAILURE() << "no f0:mean in " << r.out;
        return {0, 0.0, nullptr};
    }

    testing::TempDir dir;
    std::string corpus;
};

TEST_F(EditTrackCliTest, AMovedValueChangesCompareByTheExpectedAmountAndSaysSo) {
    EXPECT_NEAR(std::get<1>(compareA()), 103.0, 1e-9);
    const auto r =
        runCli({"edit", corpus, "--user", "jh", "track", "s1/b0", "f0", "--set", "0.2=300"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.err.find("f0 of s1/b0: frame 20 at 0.200 s 100 -> 300"), std::string::npos)
        << r.err;
    const auto [n, mean, corrected] = compareA();
    EXPECT_EQ(n, 4);
    EXPECT_NEAR(mean, 105.5, 1e-9);
    EXPECT_EQ(corrected, nlohmann::json::array({"f0 of s1/b0 (version 1)"}));
    const auto table = runCli({"compare", corpus, "Phone == a", "Phone == b"});
    EXPECT_NE(table.out.find("hand-corrected tracks: f0 of s1/b0 (version 1)"), std::string::npos)
        << table.out;
}

TEST_F(EditTrackCliTest, DeletedFramesLeaveTheTokenOutAndUndoRestoresIt) {
    ASSERT_EQ(runCli({"edit", corpus, "track", "b0", "f0", "--delete", "0.05-0.35"}).exitCode, 0);
    auto [n, mean, corrected] = compareA();
    EXPECT_EQ(n, 3);
    EXPECT_NEAR(mean, 104.0, 1e-9);
    ASSERT_EQ(runCli({"edit", corpus, "undo"}).exitCode, 0);
    std::tie(n, mean, corrected) = compareA();
    EXPECT_EQ(n, 4);
    EXPECT_NEAR(mean, 103.0, 1e-9);
    EXPECT_TRUE(corrected.empty());
    ASSERT_EQ(runCli({"edit", corpus, "redo"}).exitCode, 0);
    EXPECT_EQ(std::get<0>(compareA()), 3);
}

TEST_F(EditTrackCliTest, TheLogListsTrackEditsReadably) {
    ASSERT_EQ(
        runCli({"edit", corpus, "--user", "jh", "track", "s1/b0", "f0", "--delete", "0.105-0.215"})
            .exitCode,
        0);
    const auto log = runCli({"edit", corpus, "log", "--format", "json"});
    ASSERT_EQ(log.exitCode, 0) << log.err;
    const auto entries = nlohmann::json::parse(log.out);
    ASSERT_EQ(entries.size(), 1u);
    EXPECT_EQ(entries[0]["operation"], "track-delete-frames");
    EXPECT_EQ(entries[0]["bundle"], "s1/b0");
    EXPECT_EQ(entries[0]["change"], "f0 of s1/b0: 11 frames 0.110–0.210 s deleted");
    const auto table = runCli({"edit", corpus, "log"});
    EXPECT_NE(table.out.find("f0 of s1/b0: 11 frames 0.110–0.210 s deleted"), std::string::npos)
        << table.out;
}

TEST_F(EditTrackCliTest, RefusedTrackEditsSayWhyAndLeaveTheCorpusUnchanged) {
    const auto none = runCli({"edit", corpus, "track", "s1/b0", "fm", "--delete", "0.1-0.2"});
    EXPECT_EQ(none.exitCode, 1);
    EXPECT_NE(none.err.find("s1/b0: track fm"), std::string::npos) << none.err;
    const auto outside = runCli({"edit", corpus, "track", "s1/b0", "f0", "--set", "7=120"});
    EXPECT_EQ(outside.exitCode, 1);
    EXPECT_NE(outside.err.find("outside the track"), std::string::npos) << outside.err;
    const auto column =
        runCli({"edit", corpus, "track", "s1/b0", "f0", "--delete", "0.1-0.2", "--column", "1"});
    EXPECT_EQ(column.exitCode, 1);
    EXPECT_NE(column.err.find("not column 1"), std::string::npos) << column.err;
    const auto bad = runCli({"edit", corpus, "track", "s1/b0", "f0", "--delete", "0.1"});
    EXPECT_EQ(bad.exitCode, 1);
    EXPECT_EQ(runCli({"edit", corpus, "log", "--format", "json"}).out, "[]\n");
    EXPECT_NEAR(std::get<1>(compareA()), 103.0, 1e-9);
}

TEST_F(EditTrackCliTest, TracksReadsTheCorrectedValuesAndNotesThem) {
    ASSERT_EQ(runCli({"edit", corpus, "track", "s1/b0", "f0", "--set", "0.2=300"}).exitCode, 0);
    const auto r = runCli(
        {"tracks", corpus, "Phone == a", "--track", "f0", "--bundle", "^b0$", "--format", "csv"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.err.find("prosodb: note: hand-corrected tracks: f0 of s1/b0 (version 1)"),
              std::string::npos)
        << r.err;
    EXPECT_NE(r.out.find(",200,"), std::string::npos) << r.out;  // times_orig of frame 20
    EXPECT_NE(r.out.find(",300\n"), std::string::npos) << r.out;
}

// Formants F1 500 Hz, F2 1500 Hz in every bundle; b0's F1 at 0.2 s moved to 700 Hz gives b0 a
// mean F1 over its 20 frames of (19 · 500 + 700) / 20 = 510 Hz and group a (510 + 3 · 500) / 4.
TEST_F(EditTrackCliTest, VowelsReadTheCorrectedFormantsAndSaySo) {
    {
        db::Corpus c = db::Corpus::open(corpus);
        for (const schema::Bundle& b : c.sessions().bundles()) {
            std::vector<double> fm;
            for (int k = 0; k < 50; ++k) fm.insert(fm.end(), {500.0, 1500.0});
            testing::putTrack(c, b.id, "fm", 0.0, 100, fm, 2, "Hz");
        }
    }
    ASSERT_EQ(runCli({"edit", corpus, "track", "b0", "fm", "--set", "0.2=700", "--formant", "1"})
                  .exitCode,
              0);
    const auto r = runCli({"vowels", corpus, "Phone == a", "--at", "mean", "--format", "json"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_NEAR(j["groups"][0]["F1_mean"].get<double>(), (510.0 + 1500.0) / 4, 1e-9) << r.out;
    EXPECT_NEAR(j["groups"][0]["F2_mean"].get<double>(), 1500.0, 1e-9);
    EXPECT_EQ(j["corrected_tracks"], nlohmann::json::array({"fm of s1/b0 (version 1)"}));
    const auto table = runCli({"vowels", corpus, "Phone == a", "--at", "mean"});
    EXPECT_NE(table.out.find("; hand-corrected tracks: fm of s1/b0 (version 1)"), std::string::npos)
        << table.out;
}

TEST_F(EditTrackCliTest, AnalyseWithOtherSettingsRefusesToDiscardCorrections) {
    ASSERT_EQ(runCli({"edit", corpus, "track", "s1/b0", "f0", "--set", "0.2=300"}).exitCode, 0);
    const auto r = runCli({"analyse", corpus, "--f0", "--bundle", "b0"});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("track f0 has hand corrections"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("--force"), std::string::npos) << r.err;
    EXPECT_NEAR(std::get<1>(compareA()), 105.5, 1e-9);
}

}  // namespace
}  // namespace prosodb
