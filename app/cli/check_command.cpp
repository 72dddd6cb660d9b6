// app/cli/check_command.cpp: `prosodb check CORPUS [--repair]`, a corpus's health.
#include <iostream>
#include <memory>

#include "app/cli/commands.h"
#include "app/cli/output.h"
#include "app/pipeline/media_check.h"
#include "db/corpus.h"
#include "db/corpus_checker.h"
#include "db/session_store.h"
#include "schema/error.h"

namespace prosodb::cli {

namespace {

using nlohmann::json;

void addCheckCommand(CLI::App& app) {
    struct Options {
        std::string corpus;
        bool repair = false;
        bool noHash = false;
        Format format = Format::kTable;
    };
    auto options = std::make_shared<Options>();
    CLI::App* command = app.add_subcommand(
        "check",
        "Verify a corpus: integrity, schema version, links against their definitions, segment "
        "overlaps and gaps, derived times, dominance closure, media sizes and hashes, track, take "
        "and fit shapes. Exits 1 when it finds an error");
    command->add_option("CORPUS", options->corpus, "Corpus file")->required();
    command->add_flag("--repair", options->repair,
                      "Rebuild what can be derived (dominance closure, derived times)");
    command->add_flag("--no-hash", options->noHash,
                      "Check media sizes only, not their SHA-256 (faster)");
    addFormatOption(*command, options->format);
    command->callback([options] {
        db::Corpus corpus = db::Corpus::open(options->corpus);
        if (options->repair) {
            const std::size_t bundles = corpus.checker().repair();
            std::cerr << "rebuilt the dominance closure and derived times of " << bundles
                      << " bundles\n";
        }
        std::vector<db::CheckProblem> problems = corpus.checker().run();
        for (const schema::Bundle& b : corpus.sessions().bundles()) {
            const pipeline::MediaStatus media = pipeline::checkMedia(corpus, b, !options->noHash);
            if (!media.message.empty()) {
                problems.push_back({db::Severity::kError, "bundle " + b.sessionName + "/" + b.name,
                                    media.message});
            }
        }
        std::size_t errors = 0;
        json rows = json::array();
        Table table({"severity", "place", "problem"});
        for (const db::CheckProblem& p : problems) {
            const char* severity = p.severity == db::Severity::kError ? "error" : "warning";
            if (p.severity == db::Severity::kError) ++errors;
            std::string message = p.message + (p.repairable ? " (--repair rebuilds it)" : "");
            rows.push_back({{"severity", severity},
                            {"place", p.place},
                            {"problem", p.message},
                            {"repairable", p.repairable}});
            table.add({severity, p.place, message});
        }
        if (options->format == Format::kJson) {
            printJson(
                std::cout,
                {{"errors", errors}, {"warnings", problems.size() - errors}, {"problems", rows}});
        } else if (!table.empty()) {
            table.print(std::cout);
        }
        std::cerr << "checked " << options->corpus << ": " << errors << " errors, "
                  << problems.size() - errors << " warnings\n";
        if (errors > 0) {
            throw schema::Error(schema::ErrorKind::kCorrupt, "corpus " + options->corpus,
                                std::to_string(errors) + " errors found");
        }
    });
}

const CommandRegistration kCheck{"", 35, addCheckCommand};

}  // namespace

}  // namespace prosodb::cli
