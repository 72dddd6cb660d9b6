// tests/importers/ssff_test.cpp: SSFF reading of emuR/wrassp files, writing, both byte orders,
// errors.
#include "importers/ssff.h"

#include <fstream>
#include <string>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "schema/error.h"
#include "tests/support/temp_dir.h"

namespace prosodb::importers {
namespace {

using schema::Error;

std::vector<std::uint8_t> bytesOf(const std::string& text) {
    return {text.begin(), text.end()};
}

const std::string kHeader =
    "SSFF -- (c) SHLRC\nMachine IBM-PC\nRecord_Freq 100.0\nStart_Time 0.0\nColumn x SHORT "
    "2\n-----------------\n";

std::string errorOf(const std::vector<std::uint8_t>& bytes) {
    try {
        parseSsff(bytes, "t.ssff");
    } catch (const Error& e) {
        return std::string(e.what());
    }
    return "no error";
}

SsffFile everyType(bool bigEndian) {
    SsffFile f;
    f.bigEndian = bigEndian;
    f.recordFreq = 200.0;
    f.startTime = 0.0025;
    f.records = 2;
    f.columns = {{"c", SsffType::kChar, 1, {-128, 127}},
                 {"b", SsffType::kByte, 2, {0, 255, 17, 3}},
                 {"s", SsffType::kShort, 1, {-32768, 1234}},
                 {"l", SsffType::kLong, 1, {-2147483648.0, 2147483647.0}},
                 {"f", SsffType::kFloat, 1, {0.5, -3.25}},
                 {"d", SsffType::kDouble, 1, {1e-300, 3.141592653589793}}};
    f.variables = {{"Original_Freq", SsffType::kDouble, "20000.0", 0},
                   {"Comment", SsffType::kChar, "two words", 6}};
    return f;
}

TEST(SsffTest, EmuRFmsFileHasItsFourColumnsAndKnownFirstRecord) {
    PROSODB_SHARED_FILE(path, "emu-ae/ae_emuDB/0000_ses/msajc003_bndl/msajc003.fms");
    const SsffFile f = readSsff(path);
    ASSERT_EQ(f.columns.size(), 4u);
    EXPECT_EQ(f.records, 581);
    EXPECT_DOUBLE_EQ(f.recordFreq, 200.0);
    EXPECT_DOUBLE_EQ(f.startTime, 0.0025);
    EXPECT_FALSE(f.bigEndian);
    const SsffColumn* fm = f.findColumn("fm");
    ASSERT_NE(fm, nullptr);
    EXPECT_EQ(fm->type, SsffType::kDouble);
    EXPECT_EQ(fm->fields, 4);
    EXPECT_DOUBLE_EQ(fm->values[1], 1042.0);
    EXPECT_DOUBLE_EQ(fm->values[100 * 4 + 2], 2386.0);
    EXPECT_NEAR(f.findColumn("rms")->values[0], 36.2652010590, 1e-9);
}

TEST(SsffTest, DftFileKeepsOriginalFreqBeforeItsColumn) {
    PROSODB_SHARED_FILE(path, "emu-ae/ae_emuDB/0000_ses/msajc003_bndl/msajc003.dft");
    const SsffFile f = readSsff(path);
    ASSERT_EQ(f.columns.size(), 1u);
    EXPECT_EQ(f.columns[0].fields, 257);
    EXPECT_EQ(f.records, 581);
    ASSERT_EQ(f.variables.size(), 1u);
    EXPECT_EQ(f.variables[0].columnsBefore, 0);
    EXPECT_EQ(f.variables[0].type, SsffType::kFloat);
    EXPECT_EQ(f.originalFreq(), 20000.0);
}

TEST(SsffTest, WrasspShortColumnsReadAsIntegers) {
    PROSODB_SHARED_FILE(path, "emu-ae/ssff-samples-webapp/msajc003.fms");
    const SsffFile f = readSsff(path);
    const SsffColumn* bw = f.findColumn("bw");
    ASSERT_NE(bw, nullptr);
    EXPECT_EQ(bw->type, SsffType::kShort);
    EXPECT_EQ(bw->fields, 5);
    EXPECT_DOUBLE_EQ(f.findColumn("fm")->values[100 * 5 + 1], 1420.0);
    EXPECT_DOUBLE_EQ(bw->values[100 * 5 + 4], 163.0);
    EXPECT_EQ(f.originalFreq(), 20000.0);
}

TEST(SsffTest, RewritingTheDftFileKeepsItsRecordBytes) {
    PROSODB_SHARED_FILE(path, "emu-ae/ae_emuDB/0000_ses/msajc003_bndl/msajc003.dft");
    std::ifstream in(path, std::ios::binary);
    const std::vector<std::uint8_t> original((std::istreambuf_iterator<char>(in)), {});
    const std::vector<std::uint8_t> rewritten = encodeSsff(readSsff(path));
    const std::size_t data = 581u * 257u * 4u;
    ASSERT_GE(rewritten.size(), data);
    EXPECT_TRUE(std::equal(rewritten.end() - data, rewritten.end(), original.end() - data));
    const std::string header(rewritten.begin(), rewritten.end() - data);
    EXPECT_EQ(header,
              "SSFF -- (c) SHLRC\nMachine IBM-PC\nRecord_Freq 200.0\nStart_Time 0.0025\n"
              "Original_Freq FLOAT 20000.0\nColumn dft FLOAT 257\n-----------------\n");
}

TEST(SsffTest, EveryTypeRoundTripsInBothByteOrders) {
    for (bool big : {false, true}) {
        const SsffFile f = everyType(big);
        const SsffFile back = parseSsff(encodeSsff(f), "mem");
        EXPECT_EQ(back.bigEndian, big);
        ASSERT_EQ(back.columns.size(), f.columns.size());
        for (std::size_t i = 0; i < f.columns.size(); ++i) {
            EXPECT_EQ(back.columns[i].name, f.columns[i].name);
            EXPECT_EQ(back.columns[i].type, f.columns[i].type);
            EXPECT_EQ(back.columns[i].values, f.columns[i].values)
                << f.columns[i].name << (big ? " big" : " little");
        }
        ASSERT_EQ(back.variables.size(), 2u);
        EXPECT_EQ(back.variables[1].value, "two words");
        EXPECT_EQ(back.variables[1].columnsBefore, 6);
        EXPECT_DOUBLE_EQ(back.startTime, 0.0025);
    }
}

TEST(SsffTest, SparcFilesStoreShortsMostSignificantByteFirst) {
    SsffFile f;
    f.bigEndian = true;
    f.recordFreq = 100;
    f.records = 1;
    f.columns = {{"x", SsffType::kShort, 1, {0x0102}}};
    const std::vector<std::uint8_t> bytes = encodeSsff(f);
    ASSERT_GE(bytes.size(), 2u);
    EXPECT_EQ(bytes[bytes.size() - 2], 0x01);
    EXPECT_EQ(bytes[bytes.size() - 1], 0x02);
    EXPECT_NE(std::string(bytes.begin(), bytes.end()).find("Machine SPARC\n"), std::string::npos);
}

TEST(SsffTest, IntegerColumnsAreRoundedAndClampedOnWrite) {
    SsffFile f;
    f.recordFreq = 100;
    f.records = 3;
    f.columns = {{"x", SsffType::kShort, 1, {1.6, 1e9, -1e9}}};
    const SsffFile back = parseSsff(encodeSsff(f), "mem");
    EXPECT_EQ(back.columns[0].values, (std::vector<double>{2, 32767, -32768}));
}

TEST(SsffTest, WrongMagicIsRefusedAtLineOne) {
    EXPECT_NE(errorOf(bytesOf("RIFF\nMachine IBM-PC\n")).find("t.ssff:1: not an SSFF file"),
              std::string::npos);
}

TEST(SsffTest, TruncatedDataIsRefusedWithItsByteOffset) {
    std::vector<std::uint8_t> bytes = bytesOf(kHeader);
    bytes.insert(bytes.end(), {1, 0, 2, 0, 3, 0});
    const std::string e = errorOf(bytes);
    EXPECT_NE(e.find(fmt::format("t.ssff: byte {}", kHeader.size() + 4)), std::string::npos) << e;
    EXPECT_NE(e.find("not a whole number of 4-byte records"), std::string::npos) << e;
}

TEST(SsffTest, HeaderWithoutEndMarkerIsRefused) {
    EXPECT_NE(errorOf(bytesOf("SSFF -- (c) SHLRC\nMachine IBM-PC\nRecord_Freq 1.0\n"))
                  .find("no header end line"),
              std::string::npos);
}

TEST(SsffTest, UnknownColumnTypeIsRefusedWithItsLine) {
    const std::string e = errorOf(bytesOf(
        "SSFF -- (c) SHLRC\nMachine IBM-PC\nRecord_Freq 100\nColumn x INT 1\n-----------------\n"));
    EXPECT_NE(e.find("t.ssff:4: unknown column type 'INT'"), std::string::npos) << e;
}

TEST(SsffTest, HugeFieldCountIsRefusedBeforeAllocating) {
    const std::string e =
        errorOf(bytesOf("SSFF -- (c) SHLRC\nMachine IBM-PC\nRecord_Freq 100\nColumn x DOUBLE "
                        "99999999999\n-----------------\n"));
    EXPECT_NE(e.find("t.ssff:4: field count"), std::string::npos) << e;
}

TEST(SsffTest, MissingColumnOrRateOrMachineIsRefused) {
    EXPECT_NE(
        errorOf(bytesOf("SSFF -- (c) SHLRC\nMachine IBM-PC\nRecord_Freq 100\n-----------------\n"))
            .find("no Column"),
        std::string::npos);
    EXPECT_NE(
        errorOf(bytesOf("SSFF -- (c) SHLRC\nMachine IBM-PC\nColumn x SHORT 1\n-----------------\n"))
            .find("no Record_Freq"),
        std::string::npos);
    EXPECT_NE(
        errorOf(
            bytesOf("SSFF -- (c) SHLRC\nRecord_Freq 100\nColumn x SHORT 1\n-----------------\n"))
            .find("no Machine"),
        std::string::npos);
}

TEST(SsffTest, NonPositiveRecordFreqIsRefused) {
    EXPECT_NE(errorOf(bytesOf("SSFF -- (c) SHLRC\nMachine IBM-PC\nRecord_Freq 0\n"))
                  .find("t.ssff:3: Record_Freq 0 Hz is not positive"),
              std::string::npos);
}

}  // namespace
}  // namespace prosodb::importers
