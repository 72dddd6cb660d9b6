// tests/importers/trc_file_test.cpp: TRC reading (gaps, units, bad cells) and write-read round
// trips.
#include "importers/trc_file.h"

#include <cmath>

#include <gtest/gtest.h>

#include "importers/c3d_reader.h"
#include "schema/error.h"
#include "tests/support/signals.h"
#include "tests/support/temp_dir.h"

namespace prosodb::importers {
namespace {

const char* kSmall =
    "PathFileType\t4\t(X/Y/Z)\tsmall.trc\r\n"
    "DataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\tOrigDataRate\tOrigDataStartFrame\tOrigNumF"
    "rames\r\n"
    "120.00\t120.00\t99\t2\tm\t120.00\t7\t3\r\n"
    "Frame#\tTime\tLIP\t\t\tJAW\t\t\r\n"
    "\t\tX1\tY1\tZ1\tX2\tY2\tZ2\r\n"
    "\r\n"
    "7\t0.0\t0.1\t0.2\t0.3\t1\t2\t3\r\n"
    "8\t0.008333\t0.11\t0.21\t0.31\t\t\t\r\n"
    "9\t0.016667\tNaN\tNaN\tNaN\t1.5\t2.5\r\n";

TEST(TrcFileTest, SmallFileGivesItsRateUnitsNamesAndFirstFrame) {
    testing::TempDir dir;
    testing::writeText(dir / "small.trc", kSmall);
    const TrcData d = readTrc(dir / "small.trc");
    EXPECT_DOUBLE_EQ(d.dataRate, 120.0);
    EXPECT_EQ(d.units, "m");
    EXPECT_EQ(d.firstFrame, 7);
    EXPECT_EQ(d.markers, (std::vector<std::string>{"LIP", "JAW"}));
    EXPECT_EQ(d.frames, 3);  // NumFrames says 99; the rows count.
    EXPECT_FLOAT_EQ(d.positions[4], 2.0f);
}

TEST(TrcFileTest, EmptyNanAndMissingTrailingCellsAreUnseenMarkers) {
    testing::TempDir dir;
    testing::writeText(dir / "small.trc", kSmall);
    const TrcData d = readTrc(dir / "small.trc");
    EXPECT_EQ(d.valid, (std::vector<std::uint8_t>{1, 1, 1, 0, 0, 0}));
}

TEST(TrcFileTest, CellThatIsNotANumberNamesItsLineAndColumn) {
    testing::TempDir dir;
    std::string text = kSmall;
    text.replace(text.find("0.21"), 4, "zz");
    testing::writeText(dir / "bad.trc", text);
    try {
        readTrc(dir / "bad.trc");
        FAIL() << "no error";
    } catch (const schema::Error& e) {
        EXPECT_NE(std::string(e.what()).find("bad.trc:8"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("column 4"), std::string::npos) << e.what();
    }
}

TEST(TrcFileTest, FileWithoutPathFileTypeIsNotTrc) {
    testing::TempDir dir;
    testing::writeText(dir / "x.trc", "hello\n");
    EXPECT_THROW(readTrc(dir / "x.trc"), schema::Error);
    EXPECT_FALSE(looksLikeTrc(dir / "x.trc"));
}

TEST(TrcFileTest, WrittenFileReadsBackIdentically) {
    testing::TempDir dir;
    TrcData d;
    d.dataRate = 120.0;
    d.cameraRate = 120.0;
    d.firstFrame = 1;
    d.markers = {"jig1:LOH", "sk:ULIP", "sk:LLIP"};
    d.frames = 200;
    for (std::size_t i = 0; i < 600; ++i) {
        d.valid.push_back(i % 17 == 3 ? 0 : 1);
        for (int k = 0; k < 3; ++k)
            d.positions.push_back(
                d.valid.back() ? static_cast<float>(std::sin(0.37 * i + k) * 123.456) : 0.0f);
    }
    writeTrc(dir / "t.trc", d);
    EXPECT_TRUE(looksLikeTrc(dir / "t.trc"));
    const TrcData back = readTrc(dir / "t.trc");
    EXPECT_EQ(back.markers, d.markers);
    EXPECT_EQ(back.frames, d.frames);
    EXPECT_EQ(back.valid, d.valid);
    EXPECT_EQ(back.positions, d.positions);
    EXPECT_NEAR(back.times[120], 1.0, 1e-12);
}

TEST(TrcFileTest, RealC3dWrittenAsTrcKeepsEveryCoordinate) {
    PROSODB_SHARED_FILE(file, "face-mocap/naturalpoint_facial_sing.c3d");
    const C3dData c = readC3d(file);
    TrcData d;
    d.dataRate = c.frameRate;
    d.markers = c.labels;
    d.frames = c.frames;
    d.positions = c.positions;
    d.valid = c.valid;
    testing::TempDir dir;
    writeTrc(dir / "sing.trc", d);
    const TrcData back = readTrc(dir / "sing.trc");
    EXPECT_EQ(back.valid, c.valid);
    EXPECT_EQ(back.positions, c.positions);
}

}  // namespace
}  // namespace prosodb::importers
