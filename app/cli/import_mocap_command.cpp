// app/cli/import_mocap_command.cpp: `prosodb import mocap CORPUS FILE --bundle B`.
#include <iostream>
#include <memory>

#include <fmt/format.h>

#include "app/cli/commands.h"
#include "app/pipeline/import_mocap.h"
#include "db/corpus.h"

namespace prosodb::cli {

namespace {

void addMocap(CLI::App& import) {
    struct Options {
        std::string corpus;
        std::string file;
        pipeline::MocapImportOptions import;
    };
    auto options = std::make_shared<Options>();
    CLI::App* command = import.add_subcommand(
        "mocap",
        "Import a motion-capture take (C3D or TRC) as a take of a bundle; frame f is at "
        "OFFSET + f / rate seconds on the bundle's audio");
    command->add_option("CORPUS", options->corpus, "Corpus file")->required();
    command->add_option("FILE", options->file, "C3D or TRC file")->required();
    command->add_option("--bundle", options->import.bundle, "Bundle the take belongs to")
        ->required();
    command->add_option(
        "--session", options->import.session,
        "Session of the bundle (needed when several sessions have a bundle of that name)");
    command
        ->add_option("--offset", options->import.offset,
                     "Time of the first frame on the audio, seconds")
        ->default_val(0.0);
    command->add_option("--name", options->import.name,
                        "Name of the take (default: the file's stem)");
    command->callback([options] {
        db::Corpus corpus = db::Corpus::open(options->corpus);
        const schema::MocapTake take =
            pipeline::importMocap(corpus, options->file, options->import);
        std::cerr << fmt::format("imported take {} (id {}): {} markers, {} frames at {} Hz{}\n",
                                 take.name, take.id, take.markerCount(), take.frames,
                                 take.frameRate,
                                 take.settings.find("\"synthetic\"") != std::string::npos
                                     ? "; SYNTHETIC motion capture (made by prosodb synth-mocap)"
                                     : "");
        std::cout << take.id << '\n';
    });
}

const CommandRegistration kImportMocap{"import", 30, addMocap};

}  // namespace

}  // namespace prosodb::cli
