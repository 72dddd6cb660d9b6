// tests/importers/params_csv_test.cpp: parameter CSV files: what the writer writes, reading it
// back, and refusals naming file and line.
#include "importers/params_csv.h"

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "schema/error.h"
#include "tests/support/temp_dir.h"

namespace prosodb {
namespace {

std::string csvFileText(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

schema::Error csvReadError(const testing::TempDir& dir, const std::string& csv) {
    std::ofstream(dir / "p.csv") << csv;
    try {
        importers::readParamsCsv(dir / "p.csv");
    } catch (const schema::Error& e) {
        return e;
    }
    ADD_FAILURE() << "no error";
    return schema::Error(schema::ErrorKind::kInvalidArgument, "", "");
}

TEST(ParamsCsvTest, TheWriterWritesTimeTheNineteenParametersAndExtraColumnsWithNanEmpty) {
    const testing::TempDir dir;
    schema::ParamTrajectory t;
    t.times = {0.0, 1.0 / 120.0};
    t.values = {schema::RigParameters{}, schema::RigParameters{}};
    t.values[1][0] = 0.25;
    t.values[1][18] = -1.0 / 3.0;
    importers::writeParamsCsv(dir / "p.csv", t,
                              {{"outcome", {0, std::numeric_limits<double>::quiet_NaN()}}});
    std::string header = "time";
    for (const std::string& name : schema::rigParameterNames()) header += "," + name;
    std::string zeros;
    for (int i = 0; i < 17; ++i) zeros += ",0";
    EXPECT_EQ(csvFileText(dir / "p.csv"), header + ",outcome\n" + "0.000000," + "0" + zeros +
                                              ",0,0\n" + "0.008333,0.25" + zeros + ",-0.333333,\n");
}

TEST(ParamsCsvTest, WhatTheWriterWritesReadsBackToSixSignificantDigits) {
    const testing::TempDir dir;
    schema::ParamTrajectory t;
    for (int f = 0; f < 5; ++f) {
        t.times.push_back(0.5 + 0.125 * f);
        schema::RigParameters k{};
        for (std::size_t p = 0; p < k.size(); ++p) k[p] = 0.125 * static_cast<double>(p) - 0.5 * f;
        t.values.push_back(k);
    }
    importers::writeParamsCsv(dir / "p.csv", t);
    EXPECT_EQ(importers::readParamsCsv(dir / "p.csv"), t);  // Values exact in six digits.
}

TEST(ParamsCsvTest, OtherColumnsAreIgnoredAndAbsentParametersAreZero) {
    const testing::TempDir dir;
    std::ofstream(dir / "p.csv") << "note, time ,MENTALIS\r\nx,0.5,0.3\r\n\r\ny,0.75,\"0.4\"\n";
    const schema::ParamTrajectory t = importers::readParamsCsv(dir / "p.csv");
    ASSERT_EQ(t.times.size(), 2u);
    EXPECT_EQ(t.times[1], 0.75);
    EXPECT_EQ(t.values[0][14], 0.3);
    EXPECT_EQ(t.values[1][14], 0.4);
    EXPECT_EQ(t.values[1][0], 0.0);
}

TEST(ParamsCsvTest, RefusalsNameTheFileTheLineAndTheProblem) {
    const testing::TempDir dir;
    const std::string file = (dir / "p.csv").string();
    schema::Error e = csvReadError(dir, "OPEN_JAW\n0.1\n");
    EXPECT_EQ(e.kind(), schema::ErrorKind::kParse);
    EXPECT_EQ(e.where(), file + ":1");
    EXPECT_EQ(e.message(), "no `time` column in the header");
    e = csvReadError(dir, "time,OPEN_JAW\n0,0.1\n1,0.2,3\n");
    EXPECT_EQ(e.where(), file + ":3");
    EXPECT_EQ(e.message(), "3 cells where the header has 2");
    EXPECT_EQ(csvReadError(dir, "time,OPEN_JAW\n0,0.1\n0,0.2\n").message(), "times must increase");
    EXPECT_EQ(csvReadError(dir, "time,OPEN_JAW\n0,nan\n").message(),
              "OPEN_JAW \"nan\" is not a number");
    EXPECT_EQ(csvReadError(dir, "time,OPEN_JAW\nt,1\n").message(), "time \"t\" is not a number");
    EXPECT_EQ(csvReadError(dir, "").message(), "empty file: expected a header row");
}

TEST(ParamsCsvTest, AnUnreadableFileAndAColumnOfTheWrongLengthAreRefused) {
    const testing::TempDir dir;
    try {
        importers::readParamsCsv(dir / "absent.csv");
        FAIL() << "no error";
    } catch (const schema::Error& e) {
        EXPECT_EQ(e.kind(), schema::ErrorKind::kIo);
        EXPECT_EQ(e.message(), "cannot read the parameter CSV");
    }
    schema::ParamTrajectory t;
    t.times = {0.0};
    t.values = {schema::RigParameters{}};
    try {
        importers::writeParamsCsv(dir / "p.csv", t, {{"outcome", {}}});
        FAIL() << "no error";
    } catch (const schema::Error& e) {
        EXPECT_EQ(e.kind(), schema::ErrorKind::kInvalidArgument);
        EXPECT_EQ(e.message(), "column outcome has the wrong length");
    }
}

}  // namespace
}  // namespace prosodb
