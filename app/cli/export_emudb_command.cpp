// app/cli/export_emudb_command.cpp: `prosodb export`, and its `emudb` subcommand.
#include <iostream>
#include <memory>

#include "app/cli/commands.h"
#include "app/pipeline/export_emudb.h"
#include "db/corpus.h"

namespace prosodb::cli {

namespace {

void addExport(CLI::App& app) {
    app.add_subcommand(
           "export", "Write a corpus's annotations (and media, tracks) in formats other tools read")
        ->require_subcommand(1);
}

void addExportEmuDb(CLI::App& parent) {
    struct Options {
        std::string corpus;
        std::string target;
        bool noTracks = false;
    };
    auto options = std::make_shared<Options>();
    CLI::App* command = parent.add_subcommand(
        "emudb",
        "Write the corpus as an emuDB (for emuR and the EMU-webApp): DIR if it ends in _emuDB, "
        "else DIR/<corpus name>_emuDB; the folder must be new or empty");
    command->add_option("CORPUS", options->corpus, "Corpus file")->required();
    command->add_option("DIR", options->target, "Folder to write")->required();
    command->add_flag("--no-tracks", options->noTracks,
                      "Do not write the corpus tracks as SSFF files");
    command->callback([options] {
        db::Corpus corpus = db::Corpus::open(options->corpus, db::OpenMode::kReadOnly);
        pipeline::EmuDbExportOptions settings;
        settings.tracks = !options->noTracks;
        const auto summary = pipeline::exportEmuDb(corpus, options->target, settings);
        std::cerr << "exported " << summary.bundles << " bundles (" << summary.items << " items, "
                  << summary.links << " links, " << summary.trackFiles << " SSFF files, "
                  << summary.bundleLists << " bundle lists) to " << summary.folder.string() << '\n';
    });
}

const CommandRegistration kExport{"", 30, addExport};
const CommandRegistration kExportEmuDb{"export", 10, addExportEmuDb};

}  // namespace

}  // namespace prosodb::cli
