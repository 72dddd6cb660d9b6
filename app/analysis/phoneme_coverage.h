// app/analysis/phoneme_coverage.h: the CMU dictionary for corpus design: where it is, and the
// phoneme histogram of a word list.
#pragma once

#include <array>
#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "importers/arpabet.h"
#include "importers/cmu_dictionary.h"

namespace prosodb::analysis {

// Debian festlex-cmu's syllabified dictionary, /usr/share/festival/dicts/cmu/cmudict-0.4.out,
// unless $PROSODB_CMUDICT names another file.
std::filesystem::path defaultCmuDictionaryPath();

// Reads `path`, or the default when it is empty. kNotFound saying how to install festlex-cmu (or
// to give --dictionary) when the default is missing; otherwise as CmuDictionary::read.
importers::CmuDictionary loadCmuDictionary(const std::filesystem::path& path);

// The words of a text, lower-cased: runs of letters, digits and apostrophes (’ and ‘ count as
// '), apostrophes at either end dropped; hyphens, spaces and other punctuation separate words.
// Bytes of other UTF-8 characters count as letters.
std::vector<std::string> textWords(std::string_view text);

// A word's pronunciation for counting: its first entry; when the word is absent and holds an
// apostrophe (the thesis marks stress with one, "ma’rry"), the word without apostrophes.
// nullptr when neither is in the dictionary.
const importers::CmuPronunciation* primaryPronunciation(const importers::CmuDictionary& dictionary,
                                                        const std::string& word);

// The thesis's §4.1 histogram: how often each of the 39 phonemes, and each vowel with each
// stress, occurs in the words of a word or sentence list (every word token counted, with its
// first pronunciation).
struct PhonemeCoverage {
    std::size_t tokens = 0;  // Word tokens in the text.
    std::size_t found = 0;   // Of those, tokens the dictionary has.
    std::array<std::size_t, importers::kArpabetPhonemes> phonemes{};  // By arpabetPhonemes() index.
    std::array<std::array<std::size_t, 3>, importers::kArpabetVowels>
        vowelStress{};  // [vowel][stress 0-2].
    std::vector<std::string>
        outOfDictionary;  // Distinct missing words, in order of first appearance.

    // Phonemes with no token, in arpabetPhonemes() order.
    std::vector<std::string> missingPhonemes() const;
    // Vowel-stress pairs with no token ("AA2"), vowels in order, stress 0, 1, 2.
    std::vector<std::string> missingVowelStress() const;
};

PhonemeCoverage phonemeCoverage(const importers::CmuDictionary& dictionary, std::string_view text);

}  // namespace prosodb::analysis
