// tests/app/platform/subprocess_test.cpp: running programs: their log, their exit status and
// failures to start, as errors naming the program.
#include "app/platform/subprocess.h"

#include <chrono>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <thread>

#include <gtest/gtest.h>

#include "schema/error.h"
#include "tests/support/temp_dir.h"

namespace prosodb::platform {
namespace {

std::string readAll(const std::filesystem::path& file) {
    std::ifstream in(file);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

// The error runProgram throws, or nullopt when it returns.
std::optional<schema::Error> runError(const std::filesystem::path& program,
                                      const std::vector<std::string>& arguments,
                                      const std::filesystem::path& log) {
    try {
        runProgram(program, arguments, log);
    } catch (const schema::Error& e) {
        return e;
    }
    return std::nullopt;
}

TEST(SubprocessTest, AProgramWritesItsOutputAndErrorsToTheLog) {
    testing::TempDir dir;
    runProgram("/bin/sh", {"-c", "echo out; echo err >&2"}, dir / "log.txt");
    EXPECT_EQ(readAll(dir / "log.txt"), "out\nerr\n");
}

TEST(SubprocessTest, AProgramReadsAnEmptyStandardInput) {
    testing::TempDir dir;
    runProgram("/bin/sh", {"-c", "cat; echo done"}, dir / "log.txt");
    EXPECT_EQ(readAll(dir / "log.txt"), "done\n");
}

TEST(SubprocessTest, AFailingProgramIsAnErrorWithItsStatusAndTheEndOfItsLog) {
    testing::TempDir dir;
    const std::optional<schema::Error> e =
        runError("/bin/sh", {"-c", "echo something went wrong; exit 3"}, dir / "log.txt");
    ASSERT_TRUE(e);
    EXPECT_EQ(e->kind(), schema::ErrorKind::kIo);
    EXPECT_EQ(e->where(), "/bin/sh");
    EXPECT_EQ(e->message(), "failed (exit 3): something went wrong");
}

TEST(SubprocessTest, AProgramKilledByASignalIsAnError) {
    testing::TempDir dir;
    const std::optional<schema::Error> e =
        runError("/bin/sh", {"-c", "kill -9 $$"}, dir / "log.txt");
    ASSERT_TRUE(e);
    EXPECT_EQ(e->kind(), schema::ErrorKind::kIo);
    EXPECT_EQ(e->message(), "failed (killed by a signal): (no output)");
}

TEST(SubprocessTest, AMissingProgramCannotBeStartedAndSaysWhy) {
    testing::TempDir dir;
    const std::optional<schema::Error> e = runError(dir / "no-such-program", {}, dir / "log.txt");
    ASSERT_TRUE(e);
    EXPECT_EQ(e->kind(), schema::ErrorKind::kIo);
    EXPECT_EQ(e->where(), (dir / "no-such-program").string());
    EXPECT_EQ(e->message(), "cannot be started: No such file or directory");
}

TEST(SubprocessTest, ADetachedProgramRunsWithoutBeingWaitedFor) {
    testing::TempDir dir;
    const auto mark = dir / "ran.txt";
    startDetached("/bin/sh", {"-c", "echo ran > '" + mark.string() + "'"});
    for (int i = 0; i < 500 && readAll(mark) != "ran\n"; ++i)
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    EXPECT_EQ(readAll(mark), "ran\n");
}

TEST(SubprocessTest, AMissingDetachedProgramCannotBeStarted) {
    testing::TempDir dir;
    EXPECT_THROW(startDetached(dir / "no-such-program", {}), schema::Error);
}

TEST(SubprocessTest, ALongLogIsCutToItsEnd) {
    testing::TempDir dir;
    std::ofstream(dir / "log.txt") << std::string(700, 'a') << "end\n\n";
    const std::string tail = logTail(dir / "log.txt", 10);
    EXPECT_EQ(tail, "...aaaaaend");
}

}  // namespace
}  // namespace prosodb::platform
