// app/cli/export_textgrid_command.cpp: `prosodb export textgrid CORPUS DIR`.
#include <iostream>
#include <memory>

#include "app/cli/commands.h"
#include "app/pipeline/export_textgrid.h"
#include "db/corpus.h"

namespace prosodb::cli {

namespace {

void addExportTextGrid(CLI::App& parent) {
    struct Options {
        std::string corpus;
        std::string dir;
    };
    auto options = std::make_shared<Options>();
    CLI::App* command = parent.add_subcommand(
        "textgrid",
        "Write each bundle as DIR/<bundle>.TextGrid (long text form): SEGMENT and ITEM levels as "
        "interval tiers, EVENT levels as point tiers, further attributes as tiers of their own");
    command->add_option("CORPUS", options->corpus, "Corpus file")->required();
    command->add_option("DIR", options->dir, "Folder to write (created when new)")->required();
    command->callback([options] {
        db::Corpus corpus = db::Corpus::open(options->corpus, db::OpenMode::kReadOnly);
        const std::size_t files = pipeline::exportTextGrids(corpus, options->dir);
        std::cerr << "exported " << files << " TextGrids to " << options->dir << '\n';
    });
}

const CommandRegistration kExportTextGrid{"export", 20, addExportTextGrid};

}  // namespace

}  // namespace prosodb::cli
