// app/cli/import_emudb_command.cpp: `prosodb import emudb CORPUS DIR`.
#include <iostream>
#include <memory>

#include "app/cli/commands.h"
#include "app/cli/output.h"
#include "app/pipeline/import_emudb.h"
#include "db/corpus.h"

namespace prosodb::cli {

namespace {

void addImportEmuDb(CLI::App& import) {
    struct Options {
        std::string corpus;
        std::string folder;
        bool embed = false;
        bool noTracks = false;
    };
    auto options = std::make_shared<Options>();
    CLI::App* command = import.add_subcommand(
        "emudb",
        "Import an emuDB folder (<name>_emuDB: _DBconfig.json, sessions, bundles, _annot.json, "
        "media, "
        "SSFF tracks) in one transaction; an empty corpus takes the emuDB's hierarchy");
    command->add_option("CORPUS", options->corpus, "Corpus file")->required();
    command->add_option("DIR", options->folder, "The emuDB folder")->required();
    command->add_flag("--embed", options->embed,
                      "Store the audio inside the corpus instead of referring to the files");
    command->add_flag("--no-tracks", options->noTracks, "Skip the SSFF track files");
    command->callback([options] {
        db::Corpus corpus = db::Corpus::open(options->corpus);
        const bool progress = showProgress();
        pipeline::EmuDbImportOptions settings;
        settings.embed = options->embed;
        settings.tracks = !options->noTracks;
        const auto summary = pipeline::importEmuDb(
            corpus, options->folder, settings,
            [progress](std::size_t done, std::size_t all, const std::string& name) {
                if (progress)
                    std::cerr << "\rimporting " << done << "/" << all << ": " << name << "\x1b[K";
            });
        if (progress) std::cerr << '\n';
        std::cerr << "imported " << summary.bundles << " bundles in " << summary.sessions
                  << " sessions: " << summary.items << " items, " << summary.links << " links, "
                  << summary.tracks << " tracks"
                  << (summary.bundleLists > 0
                          ? ", " + std::to_string(summary.bundleLists) + " bundle lists"
                          : std::string())
                  << (summary.hierarchyReplaced ? "; the corpus now has the emuDB's hierarchy" : "")
                  << '\n';
    });
}

const CommandRegistration kImportEmuDb{"import", 20, addImportEmuDb};

}  // namespace

}  // namespace prosodb::cli
