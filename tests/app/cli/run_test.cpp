// tests/app/cli/run_test.cpp: the program's entry point: exit codes for success, bad usage and bad
// input, and where it writes.
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "app/cli/commands.h"
#include "schema/version.h"
#include "tests/support/temp_dir.h"

namespace prosodb::cli {
namespace {

struct Ran {
    int exitCode = -1;
    std::string out;
    std::string err;
};

// Runs the CLI in this process on `args` (after the program name), capturing stdout and stderr.
Ran runIn(std::vector<std::string> args) {
    args.insert(args.begin(), "prosodb");
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    ::testing::internal::CaptureStdout();
    ::testing::internal::CaptureStderr();
    Ran ran;
    ran.exitCode = run(static_cast<int>(args.size()), argv.data());
    ran.out = ::testing::internal::GetCapturedStdout();
    ran.err = ::testing::internal::GetCapturedStderr();
    return ran;
}

TEST(RunTest, VersionPrintsTheProjectVersionAndSucceeds) {
    const Ran ran = runIn({"--version"});
    EXPECT_EQ(ran.exitCode, 0);
    EXPECT_NE(ran.out.find(schema::projectVersion()), std::string::npos) << ran.out;
}

TEST(RunTest, AnUnknownSubcommandIsAUsageErrorOnStderr) {
    const Ran ran = runIn({"frobnicate"});
    EXPECT_EQ(ran.exitCode, 2);
    EXPECT_TRUE(ran.out.empty());
    EXPECT_EQ(ran.err.rfind("prosodb: usage error: ", 0), 0u) << ran.err;
}

TEST(RunTest, AMissingRequiredArgumentIsAUsageError) {
    const Ran ran = runIn({"query"});
    EXPECT_EQ(ran.exitCode, 2);
    EXPECT_NE(ran.err.find("required"), std::string::npos) << ran.err;
}

TEST(RunTest, AMissingCorpusIsBadInputNamingTheFile) {
    testing::TempDir dir;
    const std::string corpus = (dir / "absent.prosodb").string();
    const Ran ran = runIn({"info", corpus});
    EXPECT_EQ(ran.exitCode, 1);
    EXPECT_EQ(ran.err, "prosodb: error: corpus " + corpus + ": no such file\n");
}

TEST(RunTest, HelpListsTheSubcommandsOnStdout) {
    const Ran ran = runIn({"--help"});
    EXPECT_EQ(ran.exitCode, 0);
    for (const char* command : {"demo", "import", "query", "compare", "visemes"}) {
        EXPECT_NE(ran.out.find(std::string("  ") + command + " "), std::string::npos) << command;
    }
}

}  // namespace
}  // namespace prosodb::cli
