// app/cli/coverage_command.cpp: `prosodb coverage FILE`, the phoneme histogram of a word or
// sentence list.
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include "app/analysis/phoneme_coverage.h"
#include "app/cli/commands.h"
#include "app/cli/output.h"
#include "schema/error.h"

namespace prosodb::cli {

namespace {

using nlohmann::json;

std::string joined(const std::vector<std::string>& items) {
    std::string out;
    for (const std::string& s : items) out += (out.empty() ? "" : " ") + s;
    return out;
}

void printTables(const analysis::PhonemeCoverage& c) {
    const auto& names = importers::arpabetPhonemes();
    std::cout << "words: " << c.tokens << " tokens, " << c.found << " in the dictionary\n\n";
    Table phonemes({"phoneme", "tokens", "note"}, {false, true, false});
    for (std::size_t i = 0; i < names.size(); ++i) {
        phonemes.add({std::string(names[i]), std::to_string(c.phonemes[i]),
                      c.phonemes[i] == 0 ? "NO TOKENS" : ""});
    }
    phonemes.print(std::cout);
    std::cout << '\n';
    Table vowels({"vowel", "stress 0", "stress 1", "stress 2"}, {false, true, true, true});
    for (std::size_t v = 0; v < importers::kArpabetVowels; ++v) {
        vowels.add({std::string(names[v]), std::to_string(c.vowelStress[v][0]),
                    std::to_string(c.vowelStress[v][1]), std::to_string(c.vowelStress[v][2])});
    }
    vowels.print(std::cout);
    std::cout << '\n';
    const auto missing = c.missingPhonemes();
    std::cout << "phonemes with no token (" << missing.size()
              << "): " << (missing.empty() ? "none" : joined(missing)) << '\n';
    const auto missingStress = c.missingVowelStress();
    std::cout << "vowel-stress pairs with no token (" << missingStress.size()
              << "): " << (missingStress.empty() ? "none" : joined(missingStress)) << '\n';
    std::cout << "not in the dictionary (" << c.outOfDictionary.size()
              << "): " << (c.outOfDictionary.empty() ? "none" : joined(c.outOfDictionary)) << '\n';
}

json coverageJson(const analysis::PhonemeCoverage& c,
                  const std::string& file,
                  const std::string& dictionary) {
    const auto& names = importers::arpabetPhonemes();
    json phonemes = json::object();
    for (std::size_t i = 0; i < names.size(); ++i) phonemes[std::string(names[i])] = c.phonemes[i];
    json vowels = json::object();
    for (std::size_t v = 0; v < importers::kArpabetVowels; ++v) {
        vowels[std::string(names[v])] = {c.vowelStress[v][0], c.vowelStress[v][1],
                                         c.vowelStress[v][2]};
    }
    return {{"file", file},
            {"dictionary", dictionary},
            {"tokens", c.tokens},
            {"found", c.found},
            {"phonemes", phonemes},
            {"vowel_stress", vowels},
            {"missing_phonemes", c.missingPhonemes()},
            {"missing_vowel_stress", c.missingVowelStress()},
            {"out_of_dictionary", c.outOfDictionary}};
}

void addCoverageCommand(CLI::App& app) {
    struct Options {
        std::string file;
        std::string dictionary;
        Format format = Format::kTable;
    };
    auto options = std::make_shared<Options>();
    CLI::App* command =
        app.add_subcommand("coverage",
                           "Phoneme histogram of a word or sentence list (the thesis's corpus "
                           "check): tokens of each of the 39 "
                           "CMU phonemes and of each vowel with stress 0, 1 and 2 (first "
                           "pronunciation of each word), the "
                           "phonemes with no token, and the words the dictionary lacks");
    command->add_option("FILE", options->file, "Text file of words or sentences")->required();
    command->add_option("--dictionary", options->dictionary,
                        "Festival's cmudict-0.4.out or a plain cmudict file (default: " +
                            analysis::defaultCmuDictionaryPath().string() +
                            "; Festival's file has no secondary stress)");
    addFormatOption(*command, options->format);
    command->callback([options] {
        std::ifstream in(options->file, std::ios::binary);
        if (!in)
            throw schema::Error(schema::ErrorKind::kIo, options->file,
                                "cannot be opened for reading");
        std::ostringstream text;
        text << in.rdbuf();
        const importers::CmuDictionary dictionary =
            analysis::loadCmuDictionary(options->dictionary);
        const analysis::PhonemeCoverage coverage =
            analysis::phonemeCoverage(dictionary, text.str());
        const std::string dictionaryPath = options->dictionary.empty()
                                               ? analysis::defaultCmuDictionaryPath().string()
                                               : options->dictionary;
        if (options->format == Format::kJson) {
            printJson(std::cout, coverageJson(coverage, options->file, dictionaryPath));
        } else {
            printTables(coverage);
        }
        for (const std::string& word : coverage.outOfDictionary)
            warn("\"" + word + "\" is not in the dictionary; not counted");
    });
}

const CommandRegistration kCoverage{"", 46, addCoverageCommand};

}  // namespace

}  // namespace prosodb::cli
