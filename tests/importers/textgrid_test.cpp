// tests/importers/textgrid_test.cpp: TextGrids in both text forms and encodings, round trips,
// refusals.
#include "importers/textgrid.h"

#include <gtest/gtest.h>

#include "schema/error.h"
#include "tests/support/temp_dir.h"

namespace prosodb::importers {
namespace {

using schema::Error;

const std::string kShort = R"(File type = "ooTextFile"
Object class = "TextGrid"

0
1.5
<exists>
2
"IntervalTier"
"phones"
0
1.5
2
0
0.5
"a ""quoted"" ʃ"
0.5
1.5
""
"TextTier"
"tones" ! a comment Praat tolerates
0
1.5
1
0.7
"H*"
)";

std::string textGridErrorOf(const std::string& text) {
    try {
        parseTextGrid(text, "t.TextGrid");
    } catch (const Error& e) {
        return e.what();
    }
    return "no error";
}

std::string utf16(const std::string& utf8, bool big) {
    std::string out = big ? std::string("\xFE\xFF") : std::string("\xFF\xFE");
    for (std::size_t i = 0; i < utf8.size();) {
        auto c = static_cast<unsigned char>(utf8[i]);
        std::uint32_t cp = c;
        int extra = c < 0x80 ? 0 : c < 0xE0 ? 1 : c < 0xF0 ? 2 : 3;
        if (extra) cp = c & (0x3F >> extra);
        for (int k = 1; k <= extra; ++k)
            cp = cp << 6 | (static_cast<unsigned char>(utf8[i + k]) & 0x3F);
        i += 1 + extra;
        const char hi = static_cast<char>(cp >> 8), lo = static_cast<char>(cp & 0xFF);
        out += big ? std::string{hi, lo} : std::string{lo, hi};
    }
    return out;
}

TEST(TextGridTest, AeLongFormHasElevenTiersWithKnownPhonetics) {
    PROSODB_SHARED_FILE(path, "emu-ae-legacy/msajc003.TextGrid");
    const TextGrid g = readTextGrid(path);
    ASSERT_EQ(g.tiers.size(), 11u);
    EXPECT_DOUBLE_EQ(g.xmax, 2.90445);
    const TextGridTier& phonetic = g.tiers[8];
    EXPECT_EQ(phonetic.name, "Phonetic");
    ASSERT_EQ(phonetic.intervals.size(), 36u);
    EXPECT_EQ(phonetic.intervals[1].text, "V");
    EXPECT_DOUBLE_EQ(phonetic.intervals[1].xmin, 0.187498);
    EXPECT_DOUBLE_EQ(phonetic.intervals[1].xmax, 0.256994);
    const TextGridTier& tone = g.tiers[9];
    EXPECT_FALSE(tone.interval);
    ASSERT_EQ(tone.points.size(), 7u);
    EXPECT_DOUBLE_EQ(tone.points[0].time, 0.419082);
    EXPECT_EQ(tone.points[0].mark, "H*");
}

TEST(TextGridTest, ShortFormWithEscapedQuotesAndCommentsParses) {
    const TextGrid g = parseTextGrid(kShort, "s.TextGrid");
    ASSERT_EQ(g.tiers.size(), 2u);
    EXPECT_EQ(g.tiers[0].intervals[0].text, "a \"quoted\" ʃ");
    EXPECT_EQ(g.tiers[1].name, "tones");
    EXPECT_DOUBLE_EQ(g.tiers[1].points[0].time, 0.7);
}

// Found by fuzzing (tests/fuzz/regressions/textgrid): a vertical tab once stalled the tokenizer.
TEST(TextGridTest, VerticalTabAndFormFeedAreWhitespaceNotAHang) {
    std::string text = kShort;
    for (std::size_t at = text.find('\n'); at != std::string::npos; at = text.find('\n', at + 3)) {
        text.insert(at + 1, "\v\f");
    }
    const TextGrid g = parseTextGrid(text, "vt.TextGrid");
    EXPECT_EQ(g.tiers.size(), 2u);
}

TEST(TextGridTest, Utf16WithEitherByteOrderMarkReadsLikeUtf8) {
    for (bool big : {false, true}) {
        const TextGrid g = parseTextGrid(utf16(kShort, big), "u.TextGrid");
        ASSERT_EQ(g.tiers.size(), 2u);
        EXPECT_EQ(g.tiers[0].intervals[0].text, "a \"quoted\" ʃ") << (big ? "big" : "little");
    }
}

TEST(TextGridTest, LongFormWrittenReadsBackExactly) {
    const TextGrid a = parseTextGrid(kShort, "s.TextGrid");
    const std::string text = textGridText(a);
    EXPECT_NE(text.find("            text = \"a \"\"quoted\"\" ʃ\" \n"), std::string::npos) << text;
    const TextGrid b = parseTextGrid(text, "mem");
    ASSERT_EQ(b.tiers.size(), a.tiers.size());
    EXPECT_EQ(b.tiers[0].intervals[0].text, a.tiers[0].intervals[0].text);
    EXPECT_EQ(b.tiers[0].intervals[1].xmax, 1.5);
    EXPECT_EQ(b.tiers[1].points[0].time, 0.7);
    EXPECT_EQ(b.tiers[1].points[0].mark, "H*");
}

TEST(TextGridTest, AeFileRewrittenIsTheSameGrid) {
    PROSODB_SHARED_FILE(path, "emu-ae-legacy/msajc010.TextGrid");
    const TextGrid a = readTextGrid(path);
    const TextGrid b = parseTextGrid(textGridText(a), "mem");
    ASSERT_EQ(a.tiers.size(), b.tiers.size());
    for (std::size_t i = 0; i < a.tiers.size(); ++i) {
        ASSERT_EQ(a.tiers[i].intervals.size(), b.tiers[i].intervals.size());
        for (std::size_t k = 0; k < a.tiers[i].intervals.size(); ++k) {
            EXPECT_EQ(a.tiers[i].intervals[k].xmin, b.tiers[i].intervals[k].xmin);
            EXPECT_EQ(a.tiers[i].intervals[k].text, b.tiers[i].intervals[k].text);
        }
        EXPECT_EQ(a.tiers[i].points.size(), b.tiers[i].points.size());
    }
}

TEST(TextGridTest, OverlappingIntervalsAreRefusedWithTheirLine) {
    std::string text = kShort;
    text.replace(text.find("0.5\n1.5"), 3, "0.4");
    const std::string e = textGridErrorOf(text);
    EXPECT_NE(e.find("t.TextGrid:16: tier \"phones\" interval 2 starts at 0.4 s, before interval 1 "
                     "ends at 0.5 s (overlap)"),
              std::string::npos)
        << e;
}

TEST(TextGridTest, TruncatedFileIsRefused) {
    const std::string e = textGridErrorOf(kShort.substr(0, kShort.find("\"TextTier\"")));
    EXPECT_NE(e.find("found the end of the file (truncated?)"), std::string::npos) << e;
}

TEST(TextGridTest, WrongHeaderIsRefused) {
    EXPECT_NE(textGridErrorOf("File type = \"ooTextFile\"\nObject class = \"Sound\"\n")
                  .find("t.TextGrid:2: Object class is \"Sound\""),
              std::string::npos);
}

TEST(TextGridTest, InvalidUtf8IsRefusedAsBadEncodingWithItsLine) {
    std::string text = kShort;
    text.replace(text.find("\"phones\""), 8, "\"ph\xE9nes\"");
    const std::string e = textGridErrorOf(text);
    EXPECT_NE(e.find("t.TextGrid:9: bad encoding"), std::string::npos) << e;
}

TEST(TextGridTest, TierCountBeyondTheFileIsRefusedBeforeAllocating) {
    std::string text = kShort;
    text.replace(text.find("<exists>\n2"), 10, "<exists>\n99999999999");
    EXPECT_NE(textGridErrorOf(text).find("is not a whole number the file can hold"),
              std::string::npos);
}

}  // namespace
}  // namespace prosodb::importers
