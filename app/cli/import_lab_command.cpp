// app/cli/import_lab_command.cpp: `prosodb import lab CORPUS FILE.lab...`.
#include <iostream>
#include <memory>

#include "app/cli/commands.h"
#include "app/cli/output.h"
#include "app/pipeline/import_lab.h"
#include "db/corpus.h"

namespace prosodb::cli {

namespace {

void addImportLab(CLI::App& import) {
    struct Options {
        std::string corpus;
        std::vector<std::string> files;
        pipeline::LabImportOptions import;
    };
    auto options = std::make_shared<Options>();
    CLI::App* command = import.add_subcommand(
        "lab",
        "Import ESPS/xlabel label files (.lab, .tone) as one SEGMENT or EVENT level of the bundles "
        "named after "
        "each file (EMU's convention: a line marks the end of a segment); all in one transaction");
    command->add_option("CORPUS", options->corpus, "Corpus file")->required();
    command->add_option("FILE", options->files, "Label files")->required();
    command->add_option(
        "--level", options->import.level,
        "Level to fill (default: the first SEGMENT level; the first EVENT level for .tone files)");
    command->add_option("--bundle", options->import.bundle,
                        "Bundle name (default: the file's stem; one file only)");
    command
        ->add_option("--session", options->import.session,
                     "Session of the bundles (created when new)")
        ->default_str("0000");
    command
        ->add_option("--time-factor", options->import.timeFactor,
                     "Milliseconds per time unit of the file, as an EMU template's :time-factor "
                     "(1000: seconds)")
        ->default_str("1000")
        ->check(CLI::PositiveNumber);
    command->callback([options] {
        db::Corpus corpus = db::Corpus::open(options->corpus);
        std::vector<std::filesystem::path> files(options->files.begin(), options->files.end());
        const auto summary = pipeline::importLabFiles(corpus, files, options->import);
        if (summary.droppedLinks > 0) {
            warn(std::to_string(summary.droppedLinks) +
                 " links to replaced items were removed (the files' marks did not match the "
                 "level's items)");
        }
        std::cerr << "imported " << summary.files
                  << (summary.files == 1 ? " label file (" : " label files (") << summary.newBundles
                  << " new bundles): " << summary.items << " items, " << summary.keptIds
                  << " files kept the level's item ids\n";
    });
}

const CommandRegistration kImportLab{"import", 40, addImportLab};

}  // namespace

}  // namespace prosodb::cli
