// tests/app/cli/vowels_command_test.cpp: `prosodb vowels` and `prosodb speakers` through the
// program: the shape of each format, the normalisation stated, the chart file, and errors.
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/app/analysis/track_corpus.h"
#include "tests/support/cli_runner.h"
#include "tests/support/temp_dir.h"

namespace prosodb {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using testing::runCli;

// Speakers a and b (b's formants 1.2 × a's), a bundle each with i1, a1 and u0 whose fm frames
// hold the vowel's F1 and F2.
class VowelsCliTest : public ::testing::Test {
protected:
    void SetUp() override {
        path = dir / "v.prosodb";
        db::CreateOptions create;
        create.hierarchy = testing::phoneToneHierarchy();
        db::Corpus corpus = db::Corpus::create(path, create);
        const double f1[3] = {300, 750, 320}, f2[3] = {2300, 1300, 800};
        for (const auto& [speaker, factor] : {std::pair{"a", 1.0}, std::pair{"b", 1.2}}) {
            schema::Session session;
            session.name = std::string("s") + speaker;
            session.speakerName = speaker;
            const schema::RowId bundle = testing::addPhoneBundle(
                corpus, corpus.sessions().addSession(session), "b", 20000,
                {{"i1", 2000, 2000}, {"a1", 8000, 2000}, {"u0", 14000, 2000}});
            std::vector<double> fm;
            for (int k = 0; k < 100; ++k) {
                const int vowel = k < 33 ? 0 : k < 66 ? 1 : 2;
                fm.push_back(factor * f1[vowel]);
                fm.push_back(factor * f2[vowel]);
            }
            testing::putTrack(corpus, bundle, "fm", 0.0, 100, fm, 2, "Hz");
        }
    }
    static std::vector<std::string> lines(const std::string& text) {
        std::vector<std::string> out;
        std::istringstream in(text);
        for (std::string line; std::getline(in, line);) out.push_back(line);
        return out;
    }
    testing::TempDir dir;
    fs::path path;
};

TEST_F(VowelsCliTest, CsvHasAGroupPerVowelWithUnitAndNormalisation) {
    const auto r = runCli({"vowels", path.string(), "Phone =~ .*", "--format", "csv"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto rows = lines(r.out);
    ASSERT_EQ(rows.size(), 4u) << r.out;
    EXPECT_EQ(rows[0], "group,n,F1_mean,F1_sd,F2_mean,F2_sd,unit,normalisation,at");
    EXPECT_EQ(rows[1].rfind("a,2,825,", 0), 0u) << rows[1];
    EXPECT_NE(rows[1].find(",Hz,none,mid"), std::string::npos) << rows[1];
}

TEST_F(VowelsCliTest, LobanovMakesTheTwoSpeakersAgreeAndSaysSo) {
    const auto r = runCli({"vowels", path.string(), "Phone == i1", "--by", "speaker", "--normalise",
                           "lobanov", "--format", "json"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const json j = json::parse(r.out);
    EXPECT_EQ(j["normalisation"], "lobanov");
    EXPECT_EQ(j["unit"], "z");
    ASSERT_EQ(j["groups"].size(), 2u);
    EXPECT_NEAR(j["groups"][0]["F1_mean"].get<double>(), j["groups"][1]["F1_mean"].get<double>(),
                1e-9);
}

TEST_F(VowelsCliTest, TheTableStatesTrackPointUnitAndNormalisation) {
    const auto r = runCli(
        {"vowels", path.string(), "Phone == u0", "--by", "phoneme+stress", "--scale", "bark"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(lines(r.out)[0],
              "F1 and F2 of track fm at the temporal midpoint, in Bark; normalisation: bark");
    EXPECT_NE(r.out.find("u0 "), std::string::npos) << r.out;
}

TEST_F(VowelsCliTest, PlotWritesAPng) {
    const fs::path png = dir / "v.png";
    const auto r =
        runCli({"vowels", path.string(), "Phone =~ .*", "--plot", png.string(), "--confidence"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    std::ifstream in(png, std::ios::binary);
    std::string magic(8, '\0');
    in.read(magic.data(), 8);
    EXPECT_EQ(magic.substr(1, 3), "PNG");
}

TEST_F(VowelsCliTest, ErrorsAreBadUsageOrBadInput) {
    EXPECT_EQ(runCli({"vowels", path.string(), "Phone == i1", "--by", "vowel"}).exitCode, 2);
    EXPECT_EQ(runCli({"vowels", path.string(), "Phone == i1", "--scale", "bark", "--normalise",
                      "lobanov"})
                  .exitCode,
              2);
    const auto none = runCli({"vowels", path.string(), "Phone == zz"});
    EXPECT_EQ(none.exitCode, 1);
    EXPECT_NE(none.err.find("none of the 0 hits"), std::string::npos) << none.err;
    EXPECT_EQ(runCli({"vowels", path.string(), "Phone == i1", "--track", "nothing"}).exitCode, 1);
}

TEST_F(VowelsCliTest, TracksAndCompareSpeakerNormaliseAndSaySo) {
    const auto tracks = runCli({"tracks", path.string(), "Phone == i1", "--track", "F1", "--cut",
                                "0.5", "--speaker-normalise", "lobanov", "--format", "csv"});
    ASSERT_EQ(tracks.exitCode, 0) << tracks.err;
    const auto rows = lines(tracks.out);
    ASSERT_EQ(rows.size(), 3u) << tracks.out;
    EXPECT_NE(rows[0].find(",T1,unit,speaker_normalisation"), std::string::npos) << rows[0];
    // Both speakers' i has the same z-score.
    const auto value = [](const std::string& row) {
        const std::string rest = row.substr(0, row.rfind(",z,lobanov"));
        return std::stod(rest.substr(rest.rfind(',') + 1));
    };
    EXPECT_NEAR(value(rows[1]), value(rows[2]), 1e-9);
    EXPECT_LT(value(rows[1]), 0.0);
    const auto compare =
        runCli({"compare", path.string(), "Phone == i1", "Phone == a1", "--track", "F1",
                "--measure", "F1:mid", "--speaker-normalise", "nearey", "--format", "json"});
    ASSERT_EQ(compare.exitCode, 0) << compare.err;
    const json j = json::parse(compare.out);
    EXPECT_EQ(j["speaker_normalisation"], "nearey");
    EXPECT_EQ(j["measures"][0]["unit"], "ln");
    EXPECT_NEAR(j["measures"][0]["groups"][0]["sd"].get<double>(), 0.0, 1e-9);
}

TEST_F(VowelsCliTest, SpeakersImportSetsMetadataAndListShowsIt) {
    const fs::path csv = dir / "speakers.csv";
    std::ofstream(csv) << "speaker,sex,age,dialect\na,Male,40,\"Scots, Glasgow\"\nb,f,35,\n";
    const auto r = runCli({"speakers", path.string(), "import", csv.string()});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto list = runCli({"speakers", path.string(), "list", "--format", "json"});
    ASSERT_EQ(list.exitCode, 0) << list.err;
    const json j = json::parse(list.out);
    ASSERT_EQ(j.size(), 2u);
    EXPECT_EQ(j[0]["metadata"]["sex"], "m");
    EXPECT_EQ(j[0]["metadata"]["age"], 40);
    EXPECT_EQ(j[0]["metadata"]["dialect"], "Scots, Glasgow");
    EXPECT_FALSE(j[1]["metadata"].contains("dialect"));
    EXPECT_EQ(j[1]["sessions"], 1);
    const auto table = runCli({"speakers", path.string(), "list"});
    EXPECT_EQ(lines(table.out)[0].rfind("name  sessions  sex  age", 0), 0u) << table.out;
    const auto info = runCli({"info", path.string()});
    EXPECT_NE(info.out.find("speakers (2)"), std::string::npos) << info.out;
}

TEST_F(VowelsCliTest, UnknownSpeakersAreRefusedUnlessAdded) {
    const fs::path csv = dir / "speakers.csv";
    std::ofstream(csv) << "speaker,sex\na,m\nzed,f\n";
    const auto r = runCli({"speakers", path.string(), "import", csv.string()});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("speaker zed is not in"), std::string::npos) << r.err;
    const auto unchanged = runCli({"speakers", path.string(), "list", "--format", "json"});
    EXPECT_EQ(json::parse(unchanged.out)[0]["metadata"], json::object());
    EXPECT_EQ(runCli({"speakers", path.string(), "import", csv.string(), "--add"}).exitCode, 0);
    std::ofstream(csv) << "name,sex\na,m\n";
    EXPECT_EQ(runCli({"speakers", path.string(), "import", csv.string()}).exitCode, 1);
}

}  // namespace
}  // namespace prosodb
