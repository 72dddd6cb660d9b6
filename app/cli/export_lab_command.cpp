// app/cli/export_lab_command.cpp: `prosodb export lab CORPUS OUTDIR`.
#include <iostream>
#include <memory>

#include "app/cli/commands.h"
#include "app/pipeline/export_lab.h"
#include "db/corpus.h"

namespace prosodb::cli {

namespace {

void addExportLab(CLI::App& parent) {
    struct Options {
        std::string corpus;
        std::string dir;
        pipeline::LabExportOptions exportOptions;
    };
    auto options = std::make_shared<Options>();
    CLI::App* command = parent.add_subcommand(
        "lab",
        "Write SEGMENT levels as OUTDIR/<bundle>.lab and EVENT levels as OUTDIR/<bundle>.tone "
        "(ESPS/xlabel, "
        "EMU's conventions; <bundle>.<Level>.lab when two levels would share a name)");
    command->add_option("CORPUS", options->corpus, "Corpus file")->required();
    command->add_option("OUTDIR", options->dir, "Folder to write (created when new)")->required();
    command->add_option("--level", options->exportOptions.level,
                        "Only this SEGMENT or EVENT level");
    command->add_option("--bundle", options->exportOptions.bundleRegex,
                        "Only bundles whose name matches this regular expression");
    command->callback([options] {
        db::Corpus corpus = db::Corpus::open(options->corpus, db::OpenMode::kReadOnly);
        const std::size_t files =
            pipeline::exportLabFiles(corpus, options->dir, options->exportOptions);
        std::cerr << "exported " << files << " label files to " << options->dir << '\n';
    });
}

const CommandRegistration kExportLab{"export", 30, addExportLab};

}  // namespace

}  // namespace prosodb::cli
