// tests/importers/lab_file_test.cpp: xlabel files parsed, converted with EMU's conventions, written
// back, refused.
#include "importers/lab_file.h"

#include <cmath>
#include <fstream>

#include <gtest/gtest.h>

#include "schema/error.h"
#include "tests/support/signals.h"
#include "tests/support/temp_dir.h"

namespace prosodb::importers {
namespace {

using schema::Error;

const schema::LevelDef kPhonetic{"Phonetic", schema::LevelType::kSegment, {{"Phonetic", {}, {}}}};
const schema::LevelDef kTone{"Tone", schema::LevelType::kEvent, {{"Tone", {}, {}}}};
const schema::LevelDef kWord{"Word", schema::LevelType::kItem, {{"Word", {}, {}}}};

// The first four lines of ae's msajc003.lab, with its CRLF line ends.
const std::string kAeStart =
    "signal msajc003\r\nnfields "
    "1\r\n#\r\n\t0.187498\t125\tH#\r\n\t0.256994\t125\tV\r\n\t0.340238\t125\tm\r\n";

// Where the error of a parse points ("file:line"), or "" when it does not fail.
std::string failure(const std::string& text) {
    try {
        parseLabFile(text, "x.lab");
    } catch (const Error& e) {
        return e.where();
    }
    return "";
}

TEST(LabFileTest, HeaderAndMarksAreReadWithCrlfLineEnds) {
    const LabFile lab = parseLabFile(kAeStart, "msajc003.lab");
    EXPECT_EQ(lab.headerValue("signal"), "msajc003");
    EXPECT_EQ(lab.headerValue("nfields"), "1");
    ASSERT_EQ(lab.lines.size(), 3u);
    EXPECT_DOUBLE_EQ(lab.lines[0].time, 0.187498);
    EXPECT_EQ(lab.lines[0].color, "125");
    EXPECT_EQ(lab.lines[0].label, "H#");
    EXPECT_EQ(lab.lines[2].label, "m");
    EXPECT_EQ(lab.lines[2].lineNumber, 6);
}

TEST(LabFileTest, LabelsKeepInnerSpacesAndMayBeEmpty) {
    const LabFile lab =
        parseLabFile("#\n 0.5 121 two words ; more\n0.75 121\n\n1e0 121 x\n", "x.lab");
    ASSERT_EQ(lab.lines.size(), 3u);
    EXPECT_EQ(lab.lines[0].label, "two words ; more");
    EXPECT_EQ(lab.lines[1].label, "");
    EXPECT_DOUBLE_EQ(lab.lines[2].time, 1.0);
    EXPECT_TRUE(lab.header.empty());
}

TEST(LabFileTest, SegmentLinesMarkEndsAndConvertAsEmuRFloorsThem) {
    const LabFile lab = parseLabFile(kAeStart, "msajc003.lab");
    const auto items = labItems(lab, kPhonetic, {20000, 1000}, 147, "msajc003.lab");
    ASSERT_EQ(items.size(), 2u);  // H# only marks where the first segment starts.
    // The ae emuDB's items 147 and 148: 0.187498 s × 20 kHz = 3749.96 → 3749, 0.256994 s → 5139.
    EXPECT_EQ(items[0].localId, 147);
    EXPECT_EQ(items[0].sampleStart, 3749);
    EXPECT_EQ(items[0].sampleDur, 1389);
    EXPECT_EQ(*items[0].label("Phonetic"), "V");
    EXPECT_EQ(items[1].localId, 148);
    EXPECT_EQ(items[1].seqIdx, 1);
    EXPECT_EQ(items[1].sampleStart, 5139);
    EXPECT_EQ(items[1].sampleDur, 1664);
    EXPECT_FALSE(items[0].samplePoint);
}

TEST(LabFileTest, EventLinesAreEventsRoundedToTheNearestSample) {
    const LabFile lab = parseLabFile(
        "signal msajc003\nnfields 1\n#\n\t0.419082\t125\tH*\n\t0.931588\t125\tL-\n", "t.tone");
    const auto items = labItems(lab, kTone, {20000, 1000}, 181, "t.tone");
    ASSERT_EQ(items.size(), 2u);
    EXPECT_EQ(items[0].samplePoint, 8382);  // 8381.64 rounds up: the ae emuDB's Tone 181.
    EXPECT_EQ(items[1].samplePoint, 18632);
    EXPECT_EQ(*items[1].label("Tone"), "L-");
}

TEST(LabFileTest, EventHalfwayBetweenSamplesRoundsToEvenAsRDoes) {
    // 0.5 s × 5 Hz = 2.5 and 0.7 s × 5 Hz = 3.5 exactly: R's round gives 2 and 4.
    const auto items =
        labItems(parseLabFile("#\n0.5 1 a\n0.7 1 b\n", "t.tone"), kTone, {5, 1000}, 0, "t.tone");
    EXPECT_EQ(items[0].samplePoint, 2);
    EXPECT_EQ(items[1].samplePoint, 4);
}

TEST(LabFileTest, TimeFactorOneMeansTheFileIsInMilliseconds) {
    const auto items = labItems(parseLabFile("#\n100 1 H#\n250 1 a\n", "ms.lab"), kPhonetic,
                                {1000, 1}, 1, "ms.lab");
    ASSERT_EQ(items.size(), 1u);
    EXPECT_EQ(items[0].sampleStart, 100);
    EXPECT_EQ(items[0].sampleDur, 149);
}

TEST(LabFileTest, LaterHashLineEndsAGapNotASegment) {
    const auto items = labItems(parseLabFile("#\n0.1 1 H#\n0.2 1 a\n0.3 1 H#\n0.4 1 b\n", "g.lab"),
                                kPhonetic, {1000, 1000}, 1, "g.lab");
    ASSERT_EQ(items.size(), 2u);
    EXPECT_EQ(items[0].sampleStart, 100);
    EXPECT_EQ(items[0].sampleDur, 99);
    EXPECT_EQ(items[1].sampleStart, 300);
    EXPECT_EQ(items[1].sampleDur, 99);
}

TEST(LabFileTest, SegmentsWriteAndReadBackToTheSameSamples) {
    std::vector<schema::Item> items;
    auto segment = [&](std::int64_t start, std::int64_t dur, const std::string& label) {
        schema::Item item;
        item.level = "Phonetic";
        item.sampleStart = start;
        item.sampleDur = dur;
        item.labels = {{"Phonetic", label}};
        items.push_back(item);
    };
    segment(3749, 1389, "V");
    segment(5139, 1664, "m");
    segment(9000, 0, "x y");  // A gap before it, and the shortest segment there is.
    segment(9001, 44099, "");
    for (double rate : {20000.0, 44100.0, 16000.0, 8000.0, 96000.0}) {
        const LabFile written = labFromItems(items, kPhonetic, "Phonetic", rate, "b");
        const LabFile read = parseLabFile(labFileText(written), "b.lab");
        const auto back = labItems(read, kPhonetic, {rate, 1000}, 1, "b.lab");
        ASSERT_EQ(back.size(), items.size()) << rate;
        for (std::size_t i = 0; i < items.size(); ++i) {
            EXPECT_EQ(back[i].sampleStart, items[i].sampleStart) << rate << " " << i;
            EXPECT_EQ(back[i].sampleDur, items[i].sampleDur) << rate << " " << i;
            EXPECT_EQ(*back[i].label("Phonetic"), *items[i].label("Phonetic"));
        }
    }
}

TEST(LabFileTest, EventsWriteAndReadBackToTheSameSamples) {
    std::vector<schema::Item> items;
    for (std::int64_t p : {0, 1, 8382, 18632, 1234567}) {
        schema::Item item;
        item.level = "Tone";
        item.samplePoint = p;
        item.labels = {{"Tone", "H*"}};
        items.push_back(item);
    }
    for (double rate : {20000.0, 44100.0, 22050.0}) {
        const auto back = labItems(
            parseLabFile(labFileText(labFromItems(items, kTone, "Tone", rate, "b")), "b.tone"),
            kTone, {rate, 1000}, 1, "b.tone");
        ASSERT_EQ(back.size(), items.size());
        for (std::size_t i = 0; i < items.size(); ++i)
            EXPECT_EQ(back[i].samplePoint, items[i].samplePoint) << rate;
    }
}

TEST(LabFileTest, FileRoundTripKeepsEveryTimeAndLabelExactly) {
    testing::TempDir dir;
    const LabFile lab = parseLabFile(kAeStart + "\t1.0000001\t7\tx y\n", "a.lab");
    writeLabFile(dir / "a.lab", lab);
    const LabFile back = readLabFile(dir / "a.lab");
    ASSERT_EQ(back.lines.size(), lab.lines.size());
    for (std::size_t i = 0; i < lab.lines.size(); ++i) {
        EXPECT_EQ(back.lines[i].time, lab.lines[i].time);
        EXPECT_EQ(back.lines[i].color, lab.lines[i].color);
        EXPECT_EQ(back.lines[i].label, lab.lines[i].label);
    }
    EXPECT_EQ(back.header, lab.header);
}

TEST(LabFileTest, WrittenTimesUseSixDecimalsLikeEmu) {
    const LabFile lab = parseLabFile("#\n0.187498 125 H#\n", "a.lab");
    EXPECT_EQ(labFileText(lab), "signal unknown\nnfields 1\n#\n\t0.187498\t125\tH#\n");
}

TEST(LabFileTest, MissingHashLineIsRefusedAtTheLastLine) {
    EXPECT_EQ(failure("signal a\nnfields 1\n0.1 125 a\n"), "x.lab:3");
}

TEST(LabFileTest, LineWithoutColourIsRefusedWithItsLineNumber) {
    EXPECT_EQ(failure("#\n0.1 125 a\n0.2\n"), "x.lab:3");
}

TEST(LabFileTest, TimeThatIsNotANumberIsRefused) {
    EXPECT_EQ(failure("signal a\n#\n0.1x 125 a\n"), "x.lab:3");
    EXPECT_EQ(failure("#\nnan 125 a\n"), "x.lab:2");
    EXPECT_EQ(failure("#\n-0.5 125 a\n"), "x.lab:2");
}

TEST(LabFileTest, TimesGoingBackwardsAreRefused) {
    EXPECT_EQ(failure("#\n0.3 1 H#\n0.2 1 a\n"), "x.lab:3");
}

TEST(LabFileTest, SegmentShorterThanOneSampleIsRefusedWithItsLine) {
    const LabFile lab = parseLabFile("#\n0.1 1 H#\n0.10001 1 a\n", "s.lab");
    try {
        labItems(lab, kPhonetic, {1000, 1000}, 1, "s.lab");
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_EQ(e.where(), "s.lab:3");
        EXPECT_EQ(e.kind(), schema::ErrorKind::kParse);
    }
}

TEST(LabFileTest, ItemLevelsAndBadRatesAreRefused) {
    const LabFile lab = parseLabFile("#\n0.1 1 a\n", "s.lab");
    EXPECT_THROW(labItems(lab, kWord, {1000, 1000}, 1, "s.lab"), Error);
    EXPECT_THROW(labItems(lab, kTone, {0, 1000}, 1, "s.lab"), Error);
    EXPECT_THROW(labItems(lab, kTone, {1000, -1}, 1, "s.lab"), Error);
}

TEST(LabFileTest, HugeTimeIsRefusedInsteadOfOverflowing) {
    const LabFile lab = parseLabFile("#\n1e300 1 a\n", "h.lab");
    EXPECT_THROW(labItems(lab, kTone, {20000, 1000}, 1, "h.lab"), Error);
}

TEST(LabFileTest, OverlappingSegmentsCannotBeWritten) {
    std::vector<schema::Item> items(2);
    items[0].sampleStart = 0;
    items[0].sampleDur = 100;
    items[1].sampleStart = 50;
    items[1].sampleDur = 100;
    EXPECT_THROW(labFromItems(items, kPhonetic, "Phonetic", 1000, "b"), Error);
}

TEST(LabFileTest, OversizedFileIsRefusedBeforeReading) {
    testing::TempDir dir;
    {
        std::ofstream out(dir / "big.lab", std::ios::binary);
        out.seekp(static_cast<std::streamoff>(kMaxLabelFileBytes) + 10);
        out.put('\n');
    }
    try {
        readLabFile(dir / "big.lab");
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_EQ(e.kind(), schema::ErrorKind::kParse);
    }
    EXPECT_THROW(readLabFile(dir / "missing.lab"), Error);
}

TEST(LabFileTest, ThesisA01FixtureHasFortySevenPhonesEndingAtEighteenSeconds) {
    const LabFile lab = readLabFile(std::filesystem::path(PROSODB_FIXTURES) / "a01.lab");
    EXPECT_EQ(lab.headerValue("signal"), "a01");
    const auto items = labItems(lab, kPhonetic, {16000, 1000}, 94, "a01.lab");
    ASSERT_EQ(items.size(), 47u);
    EXPECT_EQ(*items[0].label("Phonetic"), "m");
    EXPECT_EQ(items[0].sampleStart, 34197);  // floor(2.137369 s × 16 kHz = 34197.9)
    EXPECT_EQ(*items[46].label("Phonetic"), "pau");
    EXPECT_EQ(*items[46].sampleStart + *items[46].sampleDur + 1, 294320);  // 18.395 s × 16 kHz
}

}  // namespace
}  // namespace prosodb::importers
