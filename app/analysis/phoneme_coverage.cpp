// app/analysis/phoneme_coverage.cpp: words of a text looked up and their phonemes counted.
#include "app/analysis/phoneme_coverage.h"

#include <cctype>
#include <cstdlib>
#include <set>
#include <system_error>

#include "schema/error.h"

namespace prosodb::analysis {

namespace fs = std::filesystem;
using schema::Error;
using schema::ErrorKind;

fs::path defaultCmuDictionaryPath() {
    if (const char* env = std::getenv("PROSODB_CMUDICT"); env && *env) return env;
    return "/usr/share/festival/dicts/cmu/cmudict-0.4.out";
}

importers::CmuDictionary loadCmuDictionary(const fs::path& path) {
    if (!path.empty()) return importers::CmuDictionary::read(path);
    const fs::path file = defaultCmuDictionaryPath();
    std::error_code ec;
    if (!fs::exists(file, ec)) {
        throw Error(ErrorKind::kNotFound, file.string(),
                    "the CMU Pronouncing Dictionary is not installed (apt install festlex-cmu), or "
                    "give one with --dictionary FILE");
    }
    return importers::CmuDictionary::read(file);
}

std::vector<std::string> textWords(std::string_view text) {
    std::vector<std::string> out;
    std::string word;
    auto flush = [&] {
        const std::size_t first = word.find_first_not_of('\'');
        const std::size_t last = word.find_last_not_of('\'');
        if (first != std::string::npos) out.push_back(word.substr(first, last - first + 1));
        word.clear();
    };
    for (std::size_t i = 0; i < text.size(); ++i) {
        const auto c = static_cast<unsigned char>(text[i]);
        // U+2018 and U+2019 (‘ ’) are E2 80 98 / E2 80 99 in UTF-8.
        if (c == 0xE2 && i + 2 < text.size() && static_cast<unsigned char>(text[i + 1]) == 0x80 &&
            (static_cast<unsigned char>(text[i + 2]) == 0x98 ||
             static_cast<unsigned char>(text[i + 2]) == 0x99)) {
            word += '\'';
            i += 2;
        } else if (std::isalnum(c) || c == '\'' || c >= 0x80) {
            word += static_cast<char>(std::tolower(c));
        } else {
            flush();
        }
    }
    flush();
    return out;
}

const importers::CmuPronunciation* primaryPronunciation(const importers::CmuDictionary& dictionary,
                                                        const std::string& word) {
    auto entries = dictionary.lookup(word);
    if (entries.empty() && word.find('\'') != std::string::npos) {
        std::string bare;
        for (char c : word) {
            if (c != '\'') bare += c;
        }
        entries = dictionary.lookup(bare);
    }
    return entries.empty() ? nullptr : entries.front();
}

std::vector<std::string> PhonemeCoverage::missingPhonemes() const {
    std::vector<std::string> out;
    for (std::size_t i = 0; i < phonemes.size(); ++i) {
        if (phonemes[i] == 0) out.emplace_back(importers::arpabetPhonemes()[i]);
    }
    return out;
}

std::vector<std::string> PhonemeCoverage::missingVowelStress() const {
    std::vector<std::string> out;
    for (std::size_t v = 0; v < vowelStress.size(); ++v) {
        for (int s = 0; s < 3; ++s) {
            if (vowelStress[v][static_cast<std::size_t>(s)] == 0)
                out.push_back(importers::ArpabetPhone{static_cast<int>(v), s}.text());
        }
    }
    return out;
}

PhonemeCoverage phonemeCoverage(const importers::CmuDictionary& dictionary, std::string_view text) {
    PhonemeCoverage c;
    std::set<std::string> missing;
    for (const std::string& word : textWords(text)) {
        ++c.tokens;
        const importers::CmuPronunciation* p = primaryPronunciation(dictionary, word);
        if (!p) {
            if (missing.insert(word).second) c.outOfDictionary.push_back(word);
            continue;
        }
        ++c.found;
        for (const importers::ArpabetPhone& phone : p->phones()) {
            ++c.phonemes[static_cast<std::size_t>(phone.phoneme)];
            if (phone.isVowel())
                ++c.vowelStress[static_cast<std::size_t>(phone.phoneme)]
                               [static_cast<std::size_t>(phone.stress)];
        }
    }
    return c;
}

}  // namespace prosodb::analysis
