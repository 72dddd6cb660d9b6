// app/cli/import_textgrid_command.cpp: `prosodb import textgrid CORPUS FILE...`.
#include <iostream>
#include <memory>
#include <set>

#include "app/cli/commands.h"
#include "app/cli/output.h"
#include "app/pipeline/import_textgrid.h"
#include "db/corpus.h"

namespace prosodb::cli {

namespace {

void addImportTextGrid(CLI::App& import) {
    struct Options {
        std::string corpus;
        std::vector<std::string> files;
        std::vector<std::string> audio;
        std::string dictionary;
        pipeline::TextGridImportOptions import;
    };
    auto options = std::make_shared<Options>();
    CLI::App* command = import.add_subcommand(
        "textgrid",
        "Import Praat TextGrids as the annotation of bundles named after each file (created from "
        "audio when new), linking levels by time; all in one transaction. Aligner output (MFA's "
        "words/phones tiers, WebMAUS's ORT-MAU/MAU, BAS Partitur .par files) becomes the whole "
        "thesis hierarchy, syllables and stress from the CMU dictionary");
    command->add_option("CORPUS", options->corpus, "Corpus file")->required();
    command->add_option("FILE", options->files, "TextGrid or BAS Partitur (.par) files")
        ->required();
    command->add_option("--dictionary", options->dictionary,
                        "CMU dictionary for aligner output's syllables and stress (default: "
                        "Festival's cmudict-0.4.out)");
    command
        ->add_option("--session", options->import.session,
                     "Session of the bundles (created when new)")
        ->default_str("0000");
    command->add_option(
        "--tier", options->import.tierMap,
        "TIER=LEVEL or TIER=LEVEL:ATTRIBUTE (repeatable); by default a tier goes to the level, "
        "else the attribute, of its own name");
    command->add_flag("--create-levels", options->import.createLevels,
                      "Make a level for every tier that matches none (SEGMENT for interval tiers, "
                      "EVENT for point tiers; a second tier of one name becomes NAME_2), as "
                      "emuR's convert_TextGridCollection does");
    command->add_option("--audio", options->audio,
                        "Audio files for new bundles, matched by file stem "
                        "(default: <stem>.wav beside each TextGrid)");
    command->callback([options] {
        db::Corpus corpus = db::Corpus::open(options->corpus);
        pipeline::TextGridImportOptions settings = options->import;
        settings.audio.assign(options->audio.begin(), options->audio.end());
        settings.dictionary = options->dictionary;
        std::vector<std::filesystem::path> files(options->files.begin(), options->files.end());
        const auto summary = pipeline::importTextGrids(corpus, files, settings);
        const std::set<std::string> skipped(summary.skippedTiers.begin(),
                                            summary.skippedTiers.end());
        for (const std::string& tier : skipped)
            warn("tier \"" + tier +
                 "\" matches no level or attribute; skipped (map it with --tier)");
        for (const schema::LevelDef& level : summary.createdLevels) {
            std::cerr << "created " << schema::levelTypeName(level.type) << " level " << level.name
                      << '\n';
        }
        std::cerr << "imported " << summary.bundles << " TextGrids (" << summary.newBundles
                  << " new bundles): " << summary.items << " items, " << summary.links << " links";
        if (summary.alignerFiles > 0)
            std::cerr << "; " << summary.alignerFiles
                      << " read as aligner output (words and phones) into the thesis hierarchy";
        std::cerr << '\n';
    });
}

const CommandRegistration kImportTextGrid{"import", 30, addImportTextGrid};

}  // namespace

}  // namespace prosodb::cli
