// importers/arpabet.h: the CMU dictionary's 39 ARPAbet phonemes, stress digits, and Festival's
// radio phones.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace prosodb::importers {

// The CMU Pronouncing Dictionary's phoneme set: 15 vowels (AA AE AH AO AW AY EH ER EY IH IY OW
// OY UH UW) then 24 consonants, each group in alphabetical order.
constexpr std::size_t kArpabetPhonemes = 39;
constexpr std::size_t kArpabetVowels = 15;
const std::array<std::string_view, kArpabetPhonemes>& arpabetPhonemes();

// One phone of a pronunciation: an index into arpabetPhonemes() and, for vowels only, the
// lexical stress 0 (none), 1 (primary) or 2 (secondary); consonants have stress -1.
struct ArpabetPhone {
    int phoneme = 0;
    int stress = -1;

    bool isVowel() const { return phoneme < static_cast<int>(kArpabetVowels); }
    // "AH0", "B".
    std::string text() const;
    bool operator==(const ArpabetPhone&) const = default;
};

// The index of a phoneme name without stress digit ("AH", case-insensitive); nullopt when the
// name is not one of the 39.
std::optional<int> arpabetIndex(std::string_view name);

// Parses "AH0", "ah1", "B" (case-insensitive). nullopt when the name is unknown, a vowel lacks
// its digit 0-2, or a consonant has one.
std::optional<ArpabetPhone> parseArpabet(std::string_view text);

// Festival's radio phone set (lower case, as Festival's CMU lexicon and its utterances use it)
// in ARPAbet, given the stress (0-2) of the syllable the phone is in:
//   the 39 CMU phones map to themselves, vowels taking the syllable's stress (aa, stress 1: AA1);
//   ax (schwa) is AH0 whatever the syllable's stress, since a reduced vowel is unstressed;
//   axr is ER with the syllable's stress; el, em, en (syllabic consonants) are AH0 followed by
//   L, M, N; hv is HH; nx (flapped n) is N; dx (the flap, an allophone of T or D) is T.
// Pause phones (pau, h#, brth) give an empty list. nullopt for a phone Festival's radio set does
// not have.
std::optional<std::vector<ArpabetPhone>> festivalToArpabet(std::string_view phone,
                                                           int syllableStress);

// True for Festival's silence and breath phones (pau, h#, brth).
bool isFestivalPause(std::string_view phone);

}  // namespace prosodb::importers
