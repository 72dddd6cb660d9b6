// app/cli/compare_command.cpp: `prosodb compare CORPUS 'EQL A' 'EQL B' ...`, groups of hits side by
// side with their statistics.
#include <cmath>
#include <iostream>
#include <map>
#include <memory>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "app/analysis/group_comparison.h"
#include "app/analysis/synthetic_mark.h"
#include "app/cli/commands.h"
#include "app/cli/comparison_output.h"
#include "app/cli/delimited_output.h"
#include "app/cli/output.h"
#include "app/cli/result_output.h"
#include "app/cli/speaker_where_option.h"
#include "schema/error.h"

namespace prosodb::cli {

namespace {

using analysis::Comparison;

void addCompareCommand(CLI::App& app) {
    struct Options {
        std::string corpus;
        std::vector<std::string> queries;
        std::vector<std::string> labels;
        std::vector<std::string> tracks;
        std::vector<std::string> measures;
        int points = 21;
        double context = 0.0;
        std::string session;
        std::string bundle;
        std::vector<std::string> speakerWhere;
        std::string timeRef;
        ResultFormat format = ResultFormat::kTable;
        std::string plot;
        std::string speakerNormalise = "none";
    };
    auto options = std::make_shared<Options>();
    CLI::App* command =
        app.add_subcommand("compare",
                           "Compare the hits of two or more EQL2 queries: per group n and "
                           "duration; per track the mean ± sd "
                           "curve at N time-normalised points; per scalar measure the mean and sd, "
                           "and for each pair of "
                           "groups Welch's t, its df and two-sided p, and Cohen's d (pooled sd)");
    command->add_option("CORPUS", options->corpus, "Corpus file")->required();
    command
        ->add_option("QUERIES", options->queries,
                     "Two or more queries, e.g. 'Phoneme == AH0' 'Phoneme == AH1'")
        ->required()
        ->expected(2, 64);
    command->add_option("--label", options->labels,
                        "A name for each group, in the order of the queries (default: the query)");
    command->add_option(
        "--track", options->tracks,
        "A track to draw as curves (repeatable), any name prosodb tracks accepts; default f0 and "
        "intensity where the corpus has them");
    command->add_option(
        "--measure", options->measures,
        "A scalar measure (repeatable): duration, or TRACK:STAT with STAT mean, peak, min, mid or "
        "extreme (f0:mean, intensity:peak, param:OPEN_JAW:mid, jaw_opening:peak); default: every "
        "standard measure the corpus has");
    command->add_option("--points", options->points, "Time-normalised points per curve")
        ->check(CLI::Range(2, 100000));
    command
        ->add_option("--context", options->context,
                     "Seconds of context before and after each hit, for the curves")
        ->check(CLI::NonNegativeNumber);
    command->add_option("--session", options->session,
                        "Only sessions whose name matches this regular expression");
    command->add_option("--bundle", options->bundle,
                        "Only bundles whose name matches this regular expression");
    addSpeakerWhereOption(*command, options->speakerWhere);
    command->add_option("--time-ref", options->timeRef,
                        "The SEGMENT level ITEM-level times come from");
    addResultFormatOption(*command, options->format);
    command
        ->add_option("--speaker-normalise,--speaker-normalize", options->speakerNormalise,
                     "Speaker normalisation of curves and measures (not durations), per speaker "
                     "over the whole corpus: lobanov or z (z-scores), nearey (ln minus the "
                     "speaker's mean ln), bark, semitones (re the speaker's median), or none; "
                     "not --points, which time-normalises")
        ->check(
            CLI::IsMember({"none", "lobanov", "nearey", "bark", "semitones", "st", "z", "zscore"}))
        ->default_str("none");
    command->add_option("--plot", options->plot,
                        "Also draw the curves with their bands and the measures as bars with "
                        "error bars into FILE.png or FILE.svg");
    command->callback([options] {
        if (!options->labels.empty() && options->labels.size() != options->queries.size()) {
            throw CLI::ValidationError(
                "--label", fmt::format("{} labels for {} queries", options->labels.size(),
                                       options->queries.size()));
        }
#ifndef PROSODB_COMPARE_PLOT
        if (!options->plot.empty()) {
            throw schema::Error(schema::ErrorKind::kUnsupported, "--plot",
                                "this prosodb was built without the charts library (Qt Charts), so "
                                "it cannot draw plots");
        }
#endif
        std::vector<analysis::ComparisonGroup> groups;
        for (std::size_t i = 0; i < options->queries.size(); ++i) {
            groups.push_back(
                {options->labels.empty() ? "" : options->labels[i], options->queries[i]});
        }
        analysis::ComparisonOptions comparison;
        comparison.tracks = options->tracks;
        comparison.measures = options->measures;
        comparison.points = options->points;
        comparison.contextSeconds = options->context;
        comparison.speakerNormalisation = *analysis::parseNormalisation(options->speakerNormalise);
        comparison.query.sessionPattern = options->session;
        comparison.query.bundlePattern = options->bundle;
        comparison.speakerWhere = speakerConditions(options->speakerWhere);
        if (!options->timeRef.empty()) comparison.query.timeRefLevel = options->timeRef;
        const Comparison result = analysis::compareGroups(options->corpus, groups, comparison);
        for (const auto& g : result.groups) {
            if (g.n == 0) warn(fmt::format("group '{}' has no hits with times", g.label));
        }
        const auto synthetic =
            analysis::syntheticPartOf(options->corpus, groups, comparison, result);
#ifdef PROSODB_COMPARE_PLOT
        if (!options->plot.empty())
            charts::writeFigure(comparisonFigure(result, synthetic), options->plot);
#endif
        switch (options->format) {
            case ResultFormat::kJson:
                std::cout << comparisonJson(result, synthetic).dump(2) << '\n';
                break;
            case ResultFormat::kCsv:
            case ResultFormat::kTsv:
                noteCorrectedTracks(result.correctedTracks);
                for (const auto& row : comparisonRows(result, synthetic)) {
                    writeDelimitedLine(
                        std::cout, row,
                        options->format == ResultFormat::kCsv ? Delimited::kCsv : Delimited::kTsv);
                }
                break;
            case ResultFormat::kTable:
                printComparisonTables(std::cout, result, synthetic);
                break;
        }
    });
}

const CommandRegistration kCompare{"", 63, addCompareCommand};

}  // namespace

}  // namespace prosodb::cli
