// importers/cmu_dictionary.h: the CMU Pronouncing Dictionary, in Festival's syllabified form or as
// plain cmudict text.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "importers/arpabet.h"

namespace prosodb::importers {

enum class CmuDictionaryForm {
    kFestival,  // Festival's compiled lexicon (cmudict-0.4.out): `("word" pos (((ph ph) stress)
                // ...))`.
    kPlain,     // The CMU text form: `WORD  AH0 B AW1 T`, variants `WORD(2)`, `;;;` comments.
};

// "festival" or "plain".
const char* cmuDictionaryFormName(CmuDictionaryForm form);

struct CmuSyllable {
    std::vector<ArpabetPhone> phones;  // At least one; vowels carry the stress digit.
};

// One pronunciation of a word. Festival's file gives the syllables (and its stress is only 0 or
// 1: the Festival conversion of cmudict folds secondary into primary stress). The plain form
// gives phones only; its syllables are made by the maximal-onset rule over English onsets.
struct CmuPronunciation {
    std::string word;          // As spelled in the file, without a plain-form "(2)" suffix.
    int variant = 1;           // 1-based rank among the word's entries, in file order.
    std::string partOfSpeech;  // Festival's pos ("n", "v", "dt"); empty for nil and the plain form.
    std::vector<CmuSyllable> syllables;
    std::size_t line = 0;  // 1-based line of the entry in its file.

    std::vector<ArpabetPhone> phones() const;
    // "AH0 B AW1 T".
    std::string phonesText() const;
    // "AH0 - B AW1 T": syllables joined by " - ".
    std::string syllablesText() const;
};

// A whole dictionary held in memory with a case-insensitive index. Limits that keep a damaged
// file from exhausting memory: the text at most kMaxBytes, a line at most kMaxLineBytes, an
// entry at most kMaxSyllables syllables of at most kMaxSyllablePhones phones.
class CmuDictionary {
public:
    static constexpr std::size_t kMaxBytes = 256u << 20;
    static constexpr std::size_t kMaxLineBytes = 4096;
    static constexpr std::size_t kMaxSyllables = 32;
    static constexpr std::size_t kMaxSyllablePhones = 16;

    // Parses either form, told apart by the first line that is not blank or a comment: Festival's
    // starts with "(" or is its "MNCL" header line. Fails with kParse "where:line: problem" for an
    // unknown phone, a vowel without (or a consonant with) a stress digit, an unbalanced
    // parenthesis, an unterminated string, a stress that is not 0, 1 or 2, an entry without
    // phones, a line or entry over the limits; kInvalidArgument when the text is over kMaxBytes.
    static CmuDictionary parse(std::string_view text, const std::string& where);
    // Reads a file; kNotFound when it does not exist, kIo when unreadable, then as parse.
    static CmuDictionary read(const std::filesystem::path& path);

    CmuDictionaryForm form() const { return m_form; }
    const std::vector<CmuPronunciation>& entries() const { return m_entries; }
    // Distinct words (case-insensitively).
    std::size_t wordCount() const { return m_index.size(); }

    // Every pronunciation of the word, ignoring ASCII case, in file order; empty when absent.
    std::vector<const CmuPronunciation*> lookup(std::string_view word) const;

private:
    CmuDictionaryForm m_form = CmuDictionaryForm::kPlain;
    std::vector<CmuPronunciation> m_entries;
    std::unordered_map<std::string, std::vector<std::size_t>>
        m_index;  // Lower-case word -> entries.
};

// Splits phones into syllables by the maximal-onset rule: each vowel is a nucleus, and of the
// consonants between two vowels the next syllable takes the longest sequence that is an English
// onset (S T R, P L, ...). Consonants before the first vowel join the first syllable, those after
// the last vowel the last one. Phones without a vowel make one syllable.
std::vector<CmuSyllable> syllabify(const std::vector<ArpabetPhone>& phones);

}  // namespace prosodb::importers
