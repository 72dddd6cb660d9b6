// app/cli/import_command.cpp: `prosodb import`, and its `audio` subcommand; other formats
// register their own subcommands of `import` from their own files.
#include <iostream>
#include <memory>

#include "app/cli/commands.h"
#include "app/cli/output.h"
#include "app/pipeline/import_audio.h"
#include "db/corpus.h"

namespace prosodb::cli {

namespace {

void addAudio(CLI::App& import) {
    struct Options {
        std::string corpus;
        std::vector<std::string> files;
        pipeline::AudioImportOptions import;
    };
    auto options = std::make_shared<Options>();
    CLI::App* command = import.add_subcommand(
        "audio",
        "Import audio files (WAV, FLAC, AIFF; any rate; mono or multichannel) as bundles "
        "named after each file, all in one transaction");
    command->add_option("CORPUS", options->corpus, "Corpus file")->required();
    command->add_option("FILE", options->files, "Audio files")->required();
    command
        ->add_option("--session", options->import.session,
                     "Session to add the bundles to (created when new)")
        ->default_str("0000");
    command->add_option("--speaker", options->import.speaker, "Speaker of a new session");
    command->add_option("--condition", options->import.condition,
                        "Speaking condition of a new session: normal, loud, soft, fast, slow, ...");
    command->add_flag("--embed", options->import.embed,
                      "Store the audio inside the corpus instead of referring to the file");
    command->callback([options] {
        db::Corpus corpus = db::Corpus::open(options->corpus);
        std::vector<std::filesystem::path> files(options->files.begin(), options->files.end());
        const bool progress = showProgress();
        const auto bundles = pipeline::importAudio(
            corpus, files, options->import,
            [progress](std::size_t done, std::size_t all, const std::filesystem::path& file) {
                if (progress)
                    std::cerr << "\rimporting " << done << "/" << all << ": "
                              << file.filename().string() << "\x1b[K";
            });
        if (progress) std::cerr << '\n';
        std::cerr << "imported " << bundles.size() << (bundles.size() == 1 ? " bundle" : " bundles")
                  << " into session " << options->import.session << '\n';
    });
}

void addImport(CLI::App& app) {
    app.add_subcommand("import", "Import files into a corpus (audio, annotations, motion capture)")
        ->require_subcommand(1);
}

const CommandRegistration kImport{"", 20, addImport};
const CommandRegistration kImportAudio{"import", 10, addAudio};

}  // namespace

}  // namespace prosodb::cli
