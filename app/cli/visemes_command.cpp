// app/cli/visemes_command.cpp: `prosodb visemes CORPUS`, a viseme library from the corpus's fitted
// parameters, and its leave-one-word-out evaluation.
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include <fmt/format.h>

#include "app/analysis/synthetic_mark.h"
#include "app/analysis/viseme_evaluation.h"
#include "app/analysis/viseme_library.h"
#include "app/analysis/viseme_library_json.h"
#include "app/cli/commands.h"
#include "app/cli/delimited_output.h"
#include "app/cli/output.h"
#include "app/pipeline/rig_lookup.h"
#include "schema/error.h"

namespace prosodb::cli {

namespace {

void writeOut(const std::string& file, const std::string& text) {
    if (file.empty() || file == "-") {
        std::cout << text;
        return;
    }
    std::ofstream out(file, std::ios::binary);
    if (out) out << text;
    if (!out) throw schema::Error(schema::ErrorKind::kIo, file, "cannot be written");
}

std::string csvText(const std::vector<std::vector<std::string>>& rows) {
    std::ostringstream s;
    for (const auto& row : rows) writeDelimitedLine(s, row, Delimited::kCsv);
    return s.str();
}

void addVisemesCommand(CLI::App& app) {
    struct Options {
        std::string corpus;
        std::string by = "phoneme";
        std::string query = "Phoneme =~ .*";
        int points = 11;
        std::string format = "json";
        std::string output;
        bool evaluate = false;
        bool opposite = false;
        std::string fit;
        std::string targets = "default";
        std::string wordLevel = "Word";
        std::string session;
        std::string bundle;
    };
    auto o = std::make_shared<Options>();
    CLI::App* command = app.add_subcommand("visemes",
                                           "A viseme library from the corpus's fitted parameters: "
                                           "per phoneme (optionally × stress × condition) n, "
                                           "per parameter the mean and sd at the temporal "
                                           "midpoint, the mean time-normalised trajectory and the "
                                           "covariance, with the rigs, fits and corpus it came "
                                           "from (docs/viseme-library.md). --evaluate measures "
                                           "it by leaving one word out and predicting it through "
                                           "the coarticulation model and the rig");
    command->add_option("CORPUS", o->corpus, "Corpus file")->required();
    command
        ->add_option(
            "--by", o->by,
            "Groups: phoneme, phoneme+stress, phoneme+condition or phoneme+stress+condition")
        ->check(CLI::IsMember(
            {"phoneme", "phoneme+stress", "phoneme+condition", "phoneme+stress+condition"}))
        ->default_str("phoneme");
    command->add_option("--query", o->query, "EQL query whose hits are the samples")
        ->default_str("Phoneme =~ .*");
    command->add_option("--points", o->points, "Time-normalised trajectory points")
        ->check(CLI::Range(2, 1000))
        ->default_str("11");
    command
        ->add_option("--format", o->format,
                     "json (the library, with the evaluation when asked) or csv (the library's "
                     "rows; with --evaluate the evaluation's rows)")
        ->check(CLI::IsMember({"json", "csv"}))
        ->default_str("json");
    command->add_option("-o,--output", o->output, "Write to FILE instead of stdout");
    command->add_flag("--evaluate", o->evaluate,
                      "Leave one word out: predict each word from a library of the others");
    command->add_flag("--opposite-stress", o->opposite,
                      "With --evaluate: predict vowels from the group of the other stress (0 <-> "
                      "1), to measure what stress is worth");
    command->add_option(
        "--fit", o->fit,
        "Which fit of each bundle: its latest (default), a method (lm, grid) or a fit id");
    command->add_option(
        "--targets", o->targets,
        "Viseme targets giving dominance and rest for --evaluate (default: the shipped table)");
    command->add_option("--word-level", o->wordLevel, "The level of the words left out")
        ->default_str("Word");
    command->add_option("--session", o->session,
                        "Only sessions whose name matches this regular expression");
    command->add_option("--bundle", o->bundle,
                        "Only bundles whose name matches this regular expression");
    command->callback([o] {
        if (o->opposite && !o->evaluate)
            throw CLI::ValidationError("--opposite-stress", "needs --evaluate");
        analysis::VisemeLibraryOptions lib;
        lib.query = o->query;
        lib.grouping = *analysis::visemeGroupingFromName(o->by);
        lib.points = o->points;
        lib.fit = o->fit;
        lib.wordLevel = o->wordLevel;
        lib.queryOptions.sessionPattern = o->session;
        lib.queryOptions.bundlePattern = o->bundle;
        const analysis::VisemeLibrary library = analysis::buildVisemeLibrary(o->corpus, lib);
        const std::optional<std::string> synthetic = [&] {
            db::Corpus corpus = db::Corpus::open(o->corpus, db::OpenMode::kReadOnly);
            return analysis::visemeLibrarySyntheticNote(corpus, library);
        }();
        if (library.hitsWithoutFit > 0)
            warn(
                fmt::format("{} of {} hits are in bundles without a fit and are not in the library",
                            library.hitsWithoutFit, library.hits));
        std::optional<analysis::VisemeEvaluation> evaluation;
        if (o->evaluate) {
            analysis::VisemeEvaluationOptions e;
            e.stress =
                o->opposite ? analysis::StressChoice::kOpposite : analysis::StressChoice::kMatching;
            e.targets = pipeline::loadVisemeTargets(o->targets);
            e.targetsName = o->targets;
            evaluation = analysis::evaluateVisemeLibrary(o->corpus, lib, e);
        }
        if (o->format == "json") {
            nlohmann::json j = analysis::visemeLibraryJson(library);
            j["synthetic_note"] = analysis::visemeSyntheticNoteJson(synthetic);
            if (evaluation) j["evaluation"] = analysis::visemeEvaluationJson(*evaluation);
            writeOut(o->output, j.dump(1) + "\n");
        } else {
            // The mark is the library's: its groups pool its fits.
            writeOut(o->output, csvText(analysis::withSyntheticColumn(
                                    evaluation ? analysis::visemeEvaluationCsvRows(*evaluation)
                                               : analysis::visemeLibraryCsvRows(library),
                                    synthetic.has_value())));
        }
    });
}

const CommandRegistration kVisemes{"", 65, addVisemesCommand};

}  // namespace

}  // namespace prosodb::cli
