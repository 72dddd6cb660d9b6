// app/cli/init_command.cpp: `prosodb init CORPUS`.
#include <iostream>
#include <memory>

#include "app/cli/commands.h"
#include "db/corpus.h"

namespace prosodb::cli {

namespace {

void addInitCommand(CLI::App& app) {
    struct Options {
        std::string corpus;
        std::string name;
        bool empty = false;
    };
    auto options = std::make_shared<Options>();
    CLI::App* command = app.add_subcommand(
        "init",
        "Create an empty corpus with the default hierarchy (Utterance > Phrase > Word > "
        "Syllable > Phoneme > Phonetic)");
    command->add_option("CORPUS", options->corpus, "Corpus file to create (e.g. study.prosodb)")
        ->required();
    command->add_option("--name", options->name, "Corpus name (default: the file's stem)");
    command->add_flag("--empty", options->empty,
                      "No levels at all: add them with `prosodb schema` or `import textgrid "
                      "--create-levels`");
    command->callback([options] {
        db::CreateOptions create;
        create.name = options->name;
        if (options->empty) create.hierarchy = {};
        db::Corpus corpus = db::Corpus::create(options->corpus, create);
        const db::CorpusMeta meta = corpus.meta();
        std::cerr << "created corpus " << meta.name << " (" << options->corpus
                  << ", schema version " << meta.schemaVersion << ")\n";
    });
}

const CommandRegistration kInit{"", 10, addInitCommand};

}  // namespace

}  // namespace prosodb::cli
