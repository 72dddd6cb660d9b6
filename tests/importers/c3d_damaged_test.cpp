// tests/importers/c3d_damaged_test.cpp: damaged C3D files give errors naming the byte offset, never
// crashes.
#include <algorithm>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "importers/c3d_reader.h"
#include "importers/c3d_writer.h"
#include "importers/file_hash.h"
#include "schema/error.h"
#include "tests/support/signals.h"
#include "tests/support/temp_dir.h"

namespace prosodb::importers {
namespace {

std::vector<std::uint8_t> smallFile(std::int64_t frames = 10) {
    C3dData d;
    d.frameRate = 100.0;
    d.frames = frames;
    d.labels = {"A", "B"};
    d.positions.assign(static_cast<std::size_t>(frames) * 6, 1.5f);
    d.valid.assign(static_cast<std::size_t>(frames) * 2, 1);
    return encodeC3d(d);
}

// The message of the error reading `bytes` throws, or "" when it reads.
std::string c3dErrorOf(const std::vector<std::uint8_t>& bytes, const C3dReadOptions& options = {}) {
    try {
        readC3dBytes(bytes, "damaged.c3d", options);
    } catch (const schema::Error& e) {
        return e.what();
    }
    return "";
}

// Overwrites the int16 value of an Intel parameter named `name` (the first one found).
void patchParameter(std::vector<std::uint8_t>& bytes,
                    const std::string& name,
                    std::uint16_t value) {
    const auto it = std::search(bytes.begin() + 512, bytes.end(), name.begin(), name.end());
    ASSERT_NE(it, bytes.end());
    const auto at =
        static_cast<std::size_t>(it - bytes.begin()) + name.size() + 4;  // offset, type, ndims
    bytes[at] = static_cast<std::uint8_t>(value & 0xff);
    bytes[at + 1] = static_cast<std::uint8_t>(value >> 8);
}

TEST(C3dDamagedTest, TruncatedDataSectionNamesTheByteWhereTheMissingFrameStarts) {
    std::vector<std::uint8_t> bytes = smallFile(100);
    bytes.resize(bytes.size() - 1024);
    const std::string message = c3dErrorOf(bytes);
    EXPECT_NE(message.find("damaged.c3d: byte "), std::string::npos) << message;
    EXPECT_NE(message.find("truncated"), std::string::npos) << message;
}

TEST(C3dDamagedTest, TruncatedDataSectionReadsTheWholeFramesWhenAccepted) {
    std::vector<std::uint8_t> bytes = smallFile(100);
    const std::size_t dataStart = 512 + 512 * static_cast<std::size_t>(bytes[512 + 2]);
    bytes.resize(dataStart + 32 * 40 + 7);  // 40 whole frames of 2 float points, and a piece.
    const C3dData d = readC3dBytes(bytes, "cut.c3d", {true});
    EXPECT_EQ(d.frames, 40);
}

TEST(C3dDamagedTest, ParameterBlockPastTheEndIsAnErrorAtItsOffset) {
    std::vector<std::uint8_t> bytes = smallFile();
    bytes[0] = 200;
    const std::string message = c3dErrorOf(bytes);
    EXPECT_NE(message.find("byte 101888"), std::string::npos) << message;
}

TEST(C3dDamagedTest, DataStartPastTheEndIsAnError) {
    std::vector<std::uint8_t> bytes = smallFile();
    patchParameter(bytes, "DATA_START", 30000);
    const std::string message = c3dErrorOf(bytes);
    EXPECT_NE(message.find("data section starts past the end"), std::string::npos) << message;
}

TEST(C3dDamagedTest, AbsurdPointCountIsAnErrorNotAHugeAllocation) {
    std::vector<std::uint8_t> bytes = smallFile();
    patchParameter(bytes, "USED", 65000);
    patchParameter(bytes, "FRAMES", 65000);
    const std::string message = c3dErrorOf(bytes);
    EXPECT_NE(message.find("truncated"), std::string::npos) << message;
}

TEST(C3dDamagedTest, AbsurdEventCountIsAnError) {
    C3dData d;
    d.frameRate = 100.0;
    d.events = {{"A", "", 1.0}};
    std::vector<std::uint8_t> bytes = encodeC3d(d);
    const std::string used = "USED";
    // The EVENT group's USED is the last USED in the section.
    const auto it = std::find_end(bytes.begin() + 512, bytes.end(), used.begin(), used.end());
    const auto at = static_cast<std::size_t>(it - bytes.begin()) + used.size() + 4;
    bytes[at] = 0x30;
    bytes[at + 1] = 0x75;
    const std::string message = c3dErrorOf(bytes);
    EXPECT_NE(message.find("EVENT:USED is 30000"), std::string::npos) << message;
}

TEST(C3dDamagedTest, UnknownProcessorTypeIsAnErrorAtItsByte) {
    std::vector<std::uint8_t> bytes = smallFile();
    bytes[512 + 3] = 99;
    const std::string message = c3dErrorOf(bytes);
    EXPECT_NE(message.find("byte 515"), std::string::npos) << message;
    EXPECT_NE(message.find("processor type 99"), std::string::npos) << message;
}

TEST(C3dDamagedTest, FileWithoutTheKeyIsNotC3d) {
    std::vector<std::uint8_t> bytes(2048, 'x');
    const std::string message = c3dErrorOf(bytes);
    EXPECT_NE(message.find("not a C3D file"), std::string::npos) << message;
}

TEST(C3dDamagedTest, TextStartingWithAKeyLikeByteIsNotTakenForC3d) {
    testing::TempDir dir;
    testing::writeText(dir / "notes.txt", "\x02PARIS " + std::string(2000, 'x'));
    EXPECT_FALSE(looksLikeC3d(dir / "notes.txt"));
    std::vector<std::uint8_t> bytes = smallFile();
    testing::writeText(dir / "real.c3d", std::string(bytes.begin(), bytes.end()));
    EXPECT_TRUE(looksLikeC3d(dir / "real.c3d"));
}

TEST(C3dDamagedTest, FileShorterThanAHeaderIsAnError) {
    const std::string message = c3dErrorOf({2, 0x50, 1});
    EXPECT_NE(message.find("header block"), std::string::npos) << message;
}

// Random byte damage anywhere in a real file: the reader reads or throws schema::Error, and
// (under ASan) never touches memory outside the file.
TEST(C3dDamagedTest, RandomlyDamagedRealFilesReadOrFailCleanly) {
    PROSODB_SHARED_FILE(file, "c3d/sample02_sgi_int.c3d");
    const std::vector<std::uint8_t> original = readFileBytes(file);
    std::mt19937 random(20261212);
    std::uniform_int_distribution<std::size_t> where(0, 6143);  // Header and parameter section.
    std::uniform_int_distribution<int> value(0, 255);
    int failures = 0;
    for (int trial = 0; trial < 300; ++trial) {
        std::vector<std::uint8_t> bytes = original;
        for (int k = 0; k < 4; ++k) bytes[where(random)] = static_cast<std::uint8_t>(value(random));
        if (trial % 3 == 0) bytes.resize(where(random) * 7);
        try {
            const C3dData d = readC3dBytes(bytes, "fuzz.c3d", {trial % 2 == 0});
            EXPECT_EQ(d.valid.size(), static_cast<std::size_t>(d.frames) * d.points());
        } catch (const schema::Error&) {
            ++failures;
        }
    }
    EXPECT_GT(failures, 0);
}

}  // namespace
}  // namespace prosodb::importers
