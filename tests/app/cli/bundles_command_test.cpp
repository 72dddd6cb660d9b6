// tests/app/cli/bundles_command_test.cpp: `prosodb bundles` end to end on the ae corpus:
// assignment, status, comments and emuR's bundle lists.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/support/cli_runner.h"
#include "tests/support/temp_dir.h"

namespace prosodb {
namespace {

namespace fs = std::filesystem;
using testing::runCli;

class BundlesCliTest : public ::testing::Test {
protected:
    void SetUp() override {
        ae = testing::sharedData() / "emu-ae/ae_emuDB";
        if (testing::sharedData().empty() || !fs::exists(ae))
            GTEST_SKIP() << "needs ../shared/data/emu-ae/ae_emuDB, which is not there";
        corpus = newCorpus("ae.prosodb");
    }

    std::string newCorpus(const std::string& name) {
        const std::string path = (dir / name).string();
        EXPECT_EQ(runCli({"init", path}).exitCode, 0);
        EXPECT_EQ(runCli({"import", "emudb", path, ae.string(), "--no-tracks"}).exitCode, 0);
        return path;
    }

    nlohmann::json list(const std::string& path, std::vector<std::string> filters = {}) {
        std::vector<std::string> args{"bundles", path, "list", "--format", "json"};
        args.insert(args.end(), filters.begin(), filters.end());
        const auto r = runCli(args);
        EXPECT_EQ(r.exitCode, 0) << r.err;
        return nlohmann::json::parse(r.out);
    }

    void run(std::vector<std::string> args) {
        const auto r = runCli(args);
        ASSERT_EQ(r.exitCode, 0) << r.err;
    }

    fs::path ae;
    testing::TempDir dir;
    std::string corpus;
};

TEST_F(BundlesCliTest, AssignedBundlesAreListedByAnnotatorAndStatus) {
    run({"bundles", corpus, "assign", "anna", "--bundle", "msajc0(03|10)"});
    run({"bundles", corpus, "status", "in-progress", "--bundle", "msajc003"});
    EXPECT_EQ(list(corpus).size(), 7u);
    const auto anna = list(corpus, {"--annotator", "anna"});
    ASSERT_EQ(anna.size(), 2u);
    EXPECT_EQ(anna[0]["bundle"], "msajc003");
    EXPECT_EQ(anna[0]["status"], "in progress");
    EXPECT_EQ(anna[1]["status"], "todo");
    EXPECT_EQ(list(corpus, {"--unassigned"}).size(), 5u);
    EXPECT_EQ(list(corpus, {"--status", "in-progress"}).size(), 1u);
    run({"bundles", corpus, "assign", "--nobody", "--bundle", "msajc010"});
    EXPECT_EQ(list(corpus, {"--annotator", "anna"}).size(), 1u);
}

TEST_F(BundlesCliTest, CommentsKeepAuthorAndPlaceAndBelongToOneBundle) {
    run({"bundles", corpus, "comment", "creaky at the end", "--bundle", "msajc003", "--author",
         "anna", "--at", "2.5"});
    const auto r = runCli({"bundles", corpus, "comments", "--format", "json"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto comments = nlohmann::json::parse(r.out);
    ASSERT_EQ(comments.size(), 1u);
    EXPECT_EQ(comments[0]["bundle"], "msajc003");
    EXPECT_EQ(comments[0]["author"], "anna");
    EXPECT_EQ(comments[0]["at"], 2.5);
    EXPECT_EQ(list(corpus, {"--bundle", "msajc003"})[0]["latest_comment"], "creaky at the end");

    const auto several = runCli({"bundles", corpus, "comment", "x", "--bundle", "msajc0"});
    EXPECT_EQ(several.exitCode, 1);
    EXPECT_NE(several.err.find("matches 7 bundles; a comment belongs to one"), std::string::npos)
        << several.err;
}

TEST_F(BundlesCliTest, BadStatusOrSelectionIsAnErrorThatChangesNothing) {
    const auto bad = runCli({"bundles", corpus, "status", "done", "--bundle", "msajc003"});
    EXPECT_EQ(bad.exitCode, 1);
    EXPECT_NE(bad.err.find("status done: is not todo, in-progress or finished"), std::string::npos)
        << bad.err;
    const auto none = runCli({"bundles", corpus, "assign", "anna", "--bundle", "nosuch"});
    EXPECT_EQ(none.exitCode, 1);
    EXPECT_NE(none.err.find("--bundle nosuch: matches no bundle"), std::string::npos) << none.err;
    EXPECT_EQ(list(corpus, {"--unassigned"}).size(), 7u);
}

TEST_F(BundlesCliTest, BundleListsRoundTripInEmursShape) {
    run({"bundles", corpus, "assign", "anna", "--bundle", "msajc0(03|10|12)"});
    run({"bundles", corpus, "assign", "ben", "--bundle", "msajc015"});
    run({"bundles", corpus, "status", "finished", "--bundle", "msajc010"});
    run({"bundles", corpus, "comment", "check the last word", "--bundle", "msajc003"});
    const fs::path lists = dir / "bundleLists";
    run({"bundles", corpus, "export", lists.string() + "/"});

    std::ifstream in(lists / "anna_bundleList.json");
    const auto anna = nlohmann::json::parse(in);
    ASSERT_EQ(anna.size(), 3u);
    EXPECT_EQ(anna[0], nlohmann::json({{"session", "0000"},
                                       {"name", "msajc003"},
                                       {"comment", "check the last word"},
                                       {"finishedEditing", false}}));
    EXPECT_EQ(anna[1]["finishedEditing"], true);
    EXPECT_TRUE(fs::exists(lists / "ben_bundleList.json"));

    const std::string other = newCorpus("other.prosodb");
    run({"bundles", other, "import", (lists / "anna_bundleList.json").string(),
         (lists / "ben_bundleList.json").string()});
    EXPECT_EQ(list(other), list(corpus));
    // Importing again adds no second copy of the comment.
    run({"bundles", other, "import", (lists / "anna_bundleList.json").string()});
    EXPECT_EQ(list(other, {"--bundle", "msajc003"})[0]["comments"], 1);
}

TEST_F(BundlesCliTest, AnExportedEmuDbCarriesItsBundleListsToTheNextCorpus) {
    run({"bundles", corpus, "assign", "anna", "--bundle", "msajc0(03|10)"});
    run({"bundles", corpus, "status", "finished", "--bundle", "msajc003"});
    run({"bundles", corpus, "comment", "breathy", "--bundle", "msajc010", "--author", "anna"});
    const fs::path out = dir / "copy_emuDB";
    run({"export", "emudb", corpus, out.string(), "--no-tracks"});
    ASSERT_TRUE(fs::exists(out / "bundleLists/anna_bundleList.json"));
    const std::string other = (dir / "copy.prosodb").string();
    run({"init", other});
    run({"import", "emudb", other, out.string(), "--no-tracks"});
    EXPECT_EQ(list(other), list(corpus));
}

TEST_F(BundlesCliTest, ListNamingAnUnknownBundleChangesNothing) {
    const fs::path file = dir / "anna_bundleList.json";
    std::ofstream(file) << R"([{"session":"0000","name":"msajc003","finishedEditing":true},
                               {"session":"0000","name":"nosuch"}])";
    const auto r = runCli({"bundles", corpus, "import", file.string()});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("[1]: the corpus has no bundle 0000/nosuch"), std::string::npos) << r.err;
    EXPECT_EQ(list(corpus, {"--unassigned"}).size(), 7u);
    EXPECT_EQ(list(corpus, {"--status", "finished"}).size(), 0u);
}

}  // namespace
}  // namespace prosodb
