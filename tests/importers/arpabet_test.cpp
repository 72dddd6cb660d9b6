// tests/importers/arpabet_test.cpp: phoneme names with stress digits, and Festival's radio phones
// in ARPAbet.
#include "importers/arpabet.h"

#include <gtest/gtest.h>

namespace prosodb {
namespace {

using importers::festivalToArpabet;
using importers::parseArpabet;

std::string mapped(const char* phone, int stress) {
    const auto phones = festivalToArpabet(phone, stress);
    if (!phones) return "unknown";
    std::string out;
    for (const auto& p : *phones) out += (out.empty() ? "" : " ") + p.text();
    return out;
}

TEST(ArpabetTest, VowelsNeedAStressDigitAndConsonantsRefuseOne) {
    EXPECT_EQ(parseArpabet("ah0")->text(), "AH0");
    EXPECT_EQ(parseArpabet("AW2")->stress, 2);
    EXPECT_FALSE(parseArpabet("AH"));
    EXPECT_FALSE(parseArpabet("AH3"));
    EXPECT_EQ(parseArpabet("B")->text(), "B");
    EXPECT_FALSE(parseArpabet("B0"));
    EXPECT_FALSE(parseArpabet("AX0"));
}

TEST(ArpabetTest, TheInventoryHasFifteenVowelsAndTwentyFourConsonants) {
    int vowels = 0;
    for (std::size_t i = 0; i < importers::kArpabetPhonemes; ++i)
        vowels += importers::ArpabetPhone{static_cast<int>(i), 0}.isVowel();
    EXPECT_EQ(vowels, 15);
    EXPECT_EQ(importers::arpabetPhonemes()[15], "B");
    EXPECT_EQ(importers::arpabetPhonemes()[38], "ZH");
}

TEST(ArpabetTest, FestivalVowelsTakeTheSyllablesStress) {
    EXPECT_EQ(mapped("aa", 1), "AA1");
    EXPECT_EQ(mapped("aa", 0), "AA0");
    EXPECT_EQ(mapped("iy", 2), "IY2");
    EXPECT_EQ(mapped("k", 1), "K");
}

TEST(ArpabetTest, FestivalSchwaIsAlwaysUnstressedAh) {
    EXPECT_EQ(mapped("ax", 0), "AH0");
    EXPECT_EQ(mapped("ax", 1), "AH0");
    EXPECT_EQ(mapped("ah", 1), "AH1");
}

TEST(ArpabetTest, FestivalSyllabicConsonantsBecomeSchwaAndTheConsonant) {
    EXPECT_EQ(mapped("el", 0), "AH0 L");
    EXPECT_EQ(mapped("em", 1), "AH0 M");
    EXPECT_EQ(mapped("en", 0), "AH0 N");
    EXPECT_EQ(mapped("axr", 1), "ER1");
    EXPECT_EQ(mapped("dx", 0), "T");
    EXPECT_EQ(mapped("hv", 0), "HH");
    EXPECT_EQ(mapped("nx", 0), "N");
}

TEST(ArpabetTest, FestivalPausesHaveNoPhonemeAndOtherNamesAreUnknown) {
    EXPECT_EQ(mapped("pau", 0), "");
    EXPECT_EQ(mapped("h#", 0), "");
    EXPECT_EQ(mapped("brth", 0), "");
    EXPECT_EQ(mapped("AA", 1), "unknown");
    EXPECT_EQ(mapped("q", 1), "unknown");
}

}  // namespace
}  // namespace prosodb
