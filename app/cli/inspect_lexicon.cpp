// app/cli/inspect_lexicon.cpp: `prosodb inspect` for CMU dictionary files (Festival's
// cmudict-0.4.out, plain cmudict).
#include <fstream>

#include "app/cli/inspectors.h"
#include "importers/cmu_dictionary.h"

namespace prosodb::cli {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// A CMU dictionary by its name (cmudict*, *.dict) or its first line (Festival's "MNCL" header,
// or cmudict's ";;;" comments).
bool looksLikeCmuDictionary(const fs::path& p) {
    const std::string name = p.filename().string();
    if (name.rfind("cmudict", 0) == 0) return true;
    std::ifstream in(p, std::ios::binary);
    std::string first;
    std::getline(in, first);
    if (!first.empty() && first.back() == '\r') first.pop_back();
    return first == "MNCL" || first.rfind(";;; ", 0) == 0;
}

json inspectCmuDictionary(const fs::path& file) {
    const importers::CmuDictionary d = importers::CmuDictionary::read(file);
    std::size_t syllables = 0, phones = 0;
    for (const auto& e : d.entries()) {
        syllables += e.syllables.size();
        for (const auto& s : e.syllables) phones += s.phones.size();
    }
    json out = {{"file", file.string()},
                {"kind", "cmu-dictionary"},
                {"form", importers::cmuDictionaryFormName(d.form())},
                {"entries", d.entries().size()},
                {"words", d.wordCount()},
                {"syllables", syllables},
                {"phones", phones}};
    if (!d.entries().empty()) {
        const auto& first = d.entries().front();
        out["first"] = first.word + "  " + first.syllablesText();
    }
    return out;
}

const InspectorRegistration kCmuDictionary{"cmu-dictionary", 40, looksLikeCmuDictionary,
                                           inspectCmuDictionary};

}  // namespace

}  // namespace prosodb::cli
