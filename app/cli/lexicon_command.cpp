// app/cli/lexicon_command.cpp: `prosodb lexicon WORD...`, pronunciations from the CMU dictionary.
#include <iostream>
#include <memory>

#include <fmt/format.h>

#include "app/analysis/phoneme_coverage.h"
#include "app/cli/commands.h"
#include "app/cli/output.h"
#include "schema/error.h"

namespace prosodb::cli {

namespace {

using nlohmann::json;

json pronunciationJson(const std::string& asked, const importers::CmuPronunciation& p) {
    json syllables = json::array();
    json stress = json::array();
    for (const importers::CmuSyllable& s : p.syllables) {
        json phones = json::array();
        int strongest = -1;
        for (const importers::ArpabetPhone& phone : s.phones) {
            phones.push_back(phone.text());
            if (phone.isVowel())
                strongest = std::max(strongest, phone.stress == 2 ? 2 : phone.stress);
        }
        syllables.push_back(phones);
        stress.push_back(strongest < 0 ? json(nullptr) : json(strongest));
    }
    json phones = json::array();
    for (const importers::ArpabetPhone& phone : p.phones()) phones.push_back(phone.text());
    return {{"word", asked},         {"entry", p.word},    {"variant", p.variant},
            {"pos", p.partOfSpeech}, {"phonemes", phones}, {"syllables", syllables},
            {"stress", stress},      {"line", p.line}};
}

void addLexiconCommand(CLI::App& app) {
    struct Options {
        std::vector<std::string> words;
        std::string dictionary;
        Format format = Format::kTable;
    };
    auto options = std::make_shared<Options>();
    CLI::App* command = app.add_subcommand(
        "lexicon",
        "Look words up in the CMU Pronouncing Dictionary: every pronunciation in ARPAbet with "
        "stress digits "
        "(0 none, 1 primary, 2 secondary) and its syllables (\" - \" between them)");
    command->add_option("WORD", options->words, "Words to look up (case does not matter)")
        ->required();
    command->add_option("--dictionary", options->dictionary,
                        "Festival's cmudict-0.4.out or a plain cmudict file (default: " +
                            analysis::defaultCmuDictionaryPath().string() + ")");
    addFormatOption(*command, options->format);
    command->callback([options] {
        const importers::CmuDictionary dictionary =
            analysis::loadCmuDictionary(options->dictionary);
        std::vector<std::string> missing;
        json rows = json::array();
        Table table({"word", "variant", "pos", "phonemes", "syllables"},
                    {false, true, false, false, false});
        for (const std::string& word : options->words) {
            const auto entries = dictionary.lookup(word);
            if (entries.empty()) missing.push_back(word);
            for (const importers::CmuPronunciation* p : entries) {
                rows.push_back(pronunciationJson(word, *p));
                table.add({word, std::to_string(p->variant),
                           p->partOfSpeech.empty() ? "-" : p->partOfSpeech, p->phonesText(),
                           p->syllablesText()});
            }
        }
        if (options->format == Format::kJson) {
            printJson(std::cout, rows);
        } else if (!table.empty()) {
            table.print(std::cout);
        }
        if (!missing.empty()) {
            std::string list;
            for (const std::string& w : missing) list += (list.empty() ? "" : ", ") + w;
            throw schema::Error(schema::ErrorKind::kNotFound, "lexicon",
                                fmt::format("{} not in the dictionary: {}",
                                            missing.size() == 1 ? "word" : "words", list));
        }
    });
}

const CommandRegistration kLexicon{"", 45, addLexiconCommand};

}  // namespace

}  // namespace prosodb::cli
