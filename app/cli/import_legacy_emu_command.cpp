// app/cli/import_legacy_emu_command.cpp: `prosodb import legacy-emu CORPUS TEMPLATE.tpl`.
#include <iostream>
#include <memory>

#include "app/cli/commands.h"
#include "app/cli/output.h"
#include "app/pipeline/import_legacy_emu.h"
#include "db/corpus.h"

namespace prosodb::cli {

namespace {

void addImportLegacyEmu(CLI::App& import) {
    struct Options {
        std::string corpus;
        std::string tpl;
        std::vector<std::string> mediaDirs;
        pipeline::LegacyEmuImportOptions import;
    };
    auto options = std::make_shared<Options>();
    CLI::App* command = import.add_subcommand(
        "legacy-emu",
        "Import a legacy EMU database: its template (.tpl) with the .hlb hierarchies, .lab/.tone "
        "label "
        "files and media of every bundle, many-to-many links included; all in one transaction");
    command->add_option("CORPUS", options->corpus, "Corpus file")->required();
    command->add_option("TEMPLATE", options->tpl, "The database's template file (.tpl)")
        ->required();
    command->add_option("--media-dir", options->mediaDirs,
                        "Folder searched (4 levels deep) for <bundle>.wav before the template's "
                        "own path (repeatable)");
    command
        ->add_option("--session", options->import.session,
                     "Session of the bundles (when the template's paths have no wildcards)")
        ->default_str("0000");
    command->add_flag("--embed", options->import.embed,
                      "Store the media inside the corpus instead of referring to the files");
    command->callback([options] {
        db::Corpus corpus = db::Corpus::open(options->corpus);
        pipeline::LegacyEmuImportOptions settings = options->import;
        settings.mediaDirs.assign(options->mediaDirs.begin(), options->mediaDirs.end());
        const bool progress = showProgress();
        const auto summary = pipeline::importLegacyEmu(
            corpus, options->tpl, settings,
            [progress](std::size_t done, std::size_t all, const std::string& name) {
                if (progress)
                    std::cerr << "\rimporting " << done << "/" << all << ": " << name << "\x1b[K";
            });
        if (progress) std::cerr << '\n';
        for (const std::string& b : summary.bundlesWithoutHlb)
            warn("bundle " + b + " has no .hlb file: imported from its label files only");
        std::cerr << "imported " << summary.bundles << " bundles in " << summary.sessions
                  << (summary.sessions == 1 ? " session: " : " sessions: ") << summary.items
                  << " items, " << summary.links << " links (" << summary.droppedLinks
                  << " redundant legacy links between levels without a link definition dropped)"
                  << (summary.hierarchyReplaced ? "; the corpus took the template's hierarchy" : "")
                  << '\n';
    });
}

const CommandRegistration kImportLegacyEmu{"import", 45, addImportLegacyEmu};

}  // namespace

}  // namespace prosodb::cli
