// tests/importers/cmu_dictionary_test.cpp: both dictionary forms, lookups, syllables, and malformed
// input.
#include "importers/cmu_dictionary.h"

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "schema/error.h"
#include "tests/support/temp_dir.h"

namespace prosodb {
namespace {

namespace fs = std::filesystem;
using importers::CmuDictionary;
using importers::CmuDictionaryForm;

const fs::path kFixtures = PROSODB_FIXTURES;

// The error's place and problem, so a test can check both.
std::string parseError(const std::string& text) {
    try {
        CmuDictionary::parse(text, "d.dict");
    } catch (const schema::Error& e) {
        EXPECT_EQ(e.kind(), schema::ErrorKind::kParse);
        return e.where() + ": " + e.message();
    }
    return "no error";
}

TEST(CmuDictionaryTest, FestivalFormKeepsSyllablesStressAndPartOfSpeech) {
    const CmuDictionary d = CmuDictionary::read(kFixtures / "festival_small.cmu_dictionary");
    EXPECT_EQ(d.form(), CmuDictionaryForm::kFestival);
    EXPECT_EQ(d.entries().size(), 9u);
    EXPECT_EQ(d.wordCount(), 8u);
    const auto about = d.lookup("about");
    ASSERT_EQ(about.size(), 1u);
    EXPECT_EQ(about[0]->syllablesText(), "AH0 - B AW1 T");
    EXPECT_EQ(about[0]->phonesText(), "AH0 B AW1 T");
    EXPECT_EQ(about[0]->partOfSpeech, "");
    EXPECT_EQ(about[0]->line, 5u);
}

TEST(CmuDictionaryTest, FestivalFormKeepsEveryVariantOfAWordInFileOrder) {
    const CmuDictionary d = CmuDictionary::read(kFixtures / "festival_small.cmu_dictionary");
    const auto a = d.lookup("a");
    ASSERT_EQ(a.size(), 2u);
    EXPECT_EQ(a[0]->partOfSpeech, "dt");
    EXPECT_EQ(a[0]->phonesText(), "AH0");
    EXPECT_EQ(a[0]->variant, 1);
    EXPECT_EQ(a[1]->partOfSpeech, "n");
    EXPECT_EQ(a[1]->phonesText(), "EY1");
    EXPECT_EQ(a[1]->variant, 2);
}

TEST(CmuDictionaryTest, FestivalFormReadsAnEntrySpanningTwoLinesWithATrailingComment) {
    const CmuDictionary d = CmuDictionary::read(kFixtures / "festival_small.cmu_dictionary");
    const auto g = d.lookup("greenhouse");
    ASSERT_EQ(g.size(), 1u);
    EXPECT_EQ(g[0]->syllablesText(), "G R IY1 N - HH AW1 S");
    EXPECT_EQ(g[0]->line, 8u);
}

TEST(CmuDictionaryTest, LookupIgnoresCaseAndKeepsTheFilesSpelling) {
    const CmuDictionary d = CmuDictionary::read(kFixtures / "festival_small.cmu_dictionary");
    const auto s = d.lookup("SUSAN");
    ASSERT_EQ(s.size(), 1u);
    EXPECT_EQ(s[0]->word, "Susan");
    EXPECT_EQ(s[0]->syllablesText(), "S UW1 - Z AH0 N");
    EXPECT_TRUE(d.lookup("xyzzy").empty());
}

TEST(CmuDictionaryTest, PlainFormKeepsVariantsAndDropsTheirNumbers) {
    const CmuDictionary d = CmuDictionary::read(kFixtures / "plain_small.cmu_dictionary");
    EXPECT_EQ(d.form(), CmuDictionaryForm::kPlain);
    const auto either = d.lookup("either");
    ASSERT_EQ(either.size(), 2u);
    EXPECT_EQ(either[0]->word, "EITHER");
    EXPECT_EQ(either[1]->word, "EITHER");
    EXPECT_EQ(either[1]->variant, 2);
    EXPECT_EQ(either[1]->phonesText(), "AY1 DH ER0");
    EXPECT_EQ(either[1]->line, 5u);
}

TEST(CmuDictionaryTest, PlainFormKeepsSecondaryStress) {
    const CmuDictionary d = CmuDictionary::read(kFixtures / "plain_small.cmu_dictionary");
    EXPECT_EQ(d.lookup("greenhouse")[0]->phonesText(), "G R IY1 N HH AW2 S");
}

TEST(CmuDictionaryTest, PlainFormIsSyllabifiedWithMaximalOnsets) {
    const CmuDictionary d = CmuDictionary::read(kFixtures / "plain_small.cmu_dictionary");
    EXPECT_EQ(d.lookup("about")[0]->syllablesText(), "AH0 - B AW1 T");
    EXPECT_EQ(d.lookup("extra")[0]->syllablesText(), "EH1 K - S T R AH0");
    EXPECT_EQ(d.lookup("greenhouse")[0]->syllablesText(), "G R IY1 N - HH AW2 S");
    EXPECT_EQ(d.lookup("strengths")[0]->syllablesText(), "S T R EH1 NG K TH S");
}

TEST(CmuDictionaryTest, PlainFormIgnoresATrailingHashComment) {
    const CmuDictionary d = CmuDictionary::read(kFixtures / "plain_small.cmu_dictionary");
    const auto a = d.lookup("Abkhazian");
    ASSERT_EQ(a.size(), 1u);
    EXPECT_EQ(a[0]->syllablesText(), "AE0 B - K AA1 - Z IY0 - AH0 N");
}

TEST(CmuDictionaryTest, NgNeverStartsASyllable) {
    const auto s =
        importers::syllabify({*importers::parseArpabet("S"), *importers::parseArpabet("IH1"),
                              *importers::parseArpabet("NG"), *importers::parseArpabet("ER0")});
    ASSERT_EQ(s.size(), 2u);
    EXPECT_EQ(s[0].phones.size(), 3u);
}

TEST(CmuDictionaryTest, FestivalUnknownPhoneNamesItsLine) {
    EXPECT_EQ(parseError("MNCL\n(\"a\" dt (((ax) 0)))\n(\"b\" nil (((q iy) 1)))\n"),
              "d.dict:3: unknown phone 'q'");
}

TEST(CmuDictionaryTest, FestivalBadStressNamesItsLine) {
    EXPECT_EQ(parseError("(\"a\" dt (((ax) 0)))\n\n(\"b\" nil (((b iy) 3)))\n"),
              "d.dict:3: expected the syllable's stress 0, 1 or 2, found '3'");
}

TEST(CmuDictionaryTest, FestivalUnterminatedStringNamesItsLine) {
    EXPECT_EQ(parseError("(\"a\" dt (((ax) 0)))\n(\"b nil (((b iy) 1)))\n"),
              "d.dict:2: unterminated string");
}

TEST(CmuDictionaryTest, FestivalMissingClosingParenthesisIsReportedAtTheEnd) {
    EXPECT_EQ(parseError("(\"a\" dt (((ax) 0))\n"),
              "d.dict:2: expected ')' closing the entry, found the end of the file");
}

TEST(CmuDictionaryTest, FestivalEntryWithoutSyllablesIsRefused) {
    EXPECT_EQ(parseError("(\"a\" dt ())\n"), "d.dict:1: word \"a\" has no syllables");
}

TEST(CmuDictionaryTest, FestivalPauseIsNotAPhoneOfAWord) {
    EXPECT_EQ(parseError("(\"a\" dt (((pau) 0)))\n"), "d.dict:1: unknown phone 'pau'");
}

TEST(CmuDictionaryTest, PlainVowelWithoutStressDigitNamesItsLine) {
    EXPECT_EQ(parseError(";;; x\nABOUT  AH0 B AW1 T\nBEE  B IY\n"),
              "d.dict:3: vowel 'IY' lacks its stress digit 0, 1 or 2");
}

TEST(CmuDictionaryTest, PlainConsonantWithStressDigitIsAnUnknownPhone) {
    EXPECT_EQ(parseError("BEE  B1 IY1\n"), "d.dict:1: unknown phone 'B1'");
}

TEST(CmuDictionaryTest, PlainWordWithoutPhonesNamesItsLine) {
    EXPECT_EQ(parseError("ABOUT  AH0 B AW1 T\nLONELY\n"),
              "d.dict:2: word \"LONELY\" has no phones");
}

TEST(CmuDictionaryTest, OverlongLineIsRefusedWithItsLine) {
    const std::string text = "A  AH0\nB  " + std::string(CmuDictionary::kMaxLineBytes, 'B') + "\n";
    EXPECT_EQ(parseError(text), "d.dict:2: line longer than 4096 bytes");
}

TEST(CmuDictionaryTest, EntryWithTooManySyllablesIsRefused) {
    std::string syllables;
    for (std::size_t i = 0; i <= CmuDictionary::kMaxSyllables; ++i) syllables += "((b ax) 0) ";
    EXPECT_EQ(parseError("(\"long\" nil (" + syllables + "))\n"),
              "d.dict:1: entry has more than 32 syllables");
}

TEST(CmuDictionaryTest, MissingFileIsNotFound) {
    testing::TempDir dir;
    try {
        CmuDictionary::read(dir / "none.dict");
        FAIL() << "no error";
    } catch (const schema::Error& e) {
        EXPECT_EQ(e.kind(), schema::ErrorKind::kNotFound);
        EXPECT_EQ(e.where(), (dir / "none.dict").string());
    }
}

TEST(CmuDictionaryTest, DebianFestivalDictionaryHasItsHundredThousandEntries) {
    const fs::path file = "/usr/share/festival/dicts/cmu/cmudict-0.4.out";
    if (!fs::exists(file))
        GTEST_SKIP() << "needs Debian's festlex-cmu (" << file << "), which is not installed";
    const CmuDictionary d = CmuDictionary::read(file);
    EXPECT_EQ(d.form(), CmuDictionaryForm::kFestival);
    EXPECT_EQ(d.entries().size(), 105901u);  // Lines of the file, minus its MNCL header.
    EXPECT_EQ(d.lookup("about")[0]->syllablesText(), "AH0 - B AW1 T");
    EXPECT_EQ(d.lookup("abuse").size(), 2u);
}

}  // namespace
}  // namespace prosodb
