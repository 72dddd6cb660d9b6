// app/cli/vowels_command.cpp: `prosodb vowels CORPUS QUERY...`, F1 and F2 of the hits per group
// (n, mean, sd) and a vowel chart.
#include <cmath>
#include <iostream>
#include <map>
#include <memory>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "app/analysis/vowel_space.h"
#include "app/cli/commands.h"
#include "app/cli/comparison_output.h"
#include "app/cli/delimited_output.h"
#include "app/cli/output.h"
#include "app/cli/result_output.h"
#include "app/cli/speaker_where_option.h"
#include "db/corpus.h"
#include "db/eql/query_engine.h"
#include "schema/error.h"

#ifdef PROSODB_COMPARE_PLOT
#include "app/charts/vowel_figure.h"
#endif

namespace prosodb::cli {

namespace {

const char* vowelMeasureText(analysis::VowelMeasure at) {
    return at == analysis::VowelMeasure::kMid ? "mid" : "mean";
}

// What every output says about how its numbers were made.
std::string vowelStatement(const analysis::VowelSpace& s) {
    return fmt::format("F1 and F2 of track {} {}, in {}; normalisation: {}", s.options.track,
                       s.options.at == analysis::VowelMeasure::kMid ? "at the temporal midpoint"
                                                                    : "averaged over the segment",
                       s.unit, analysis::normalisationName(s.normalisation)) +
           (s.correctedTracks.empty() ? "" : "; " + correctedTracksText(s.correctedTracks));
}

void printVowels(std::ostream& out, const analysis::VowelSpace& s, ResultFormat format) {
    using json = nlohmann::ordered_json;
    auto number = [](double v) { return std::isfinite(v) ? json(v) : json(nullptr); };
    switch (format) {
        case ResultFormat::kJson: {
            json groups = json::array();
            for (const auto& g : s.groups)
                groups.push_back({{"group", g.label},
                                  {"n", g.n},
                                  {"F1_mean", number(g.meanF1)},
                                  {"F1_sd", number(g.sdF1)},
                                  {"F2_mean", number(g.meanF2)},
                                  {"F2_sd", number(g.sdF2)},
                                  {"F1_F2_covariance", number(g.covariance)}});
            json o{{"track", s.options.track},
                   {"at", vowelMeasureText(s.options.at)},
                   {"unit", s.unit},
                   {"normalisation", analysis::normalisationName(s.normalisation)},
                   {"corrected_tracks", s.correctedTracks},
                   {"tokens", s.tokens.size()},
                   {"missed", s.missed.size()},
                   {"groups", groups}};
            out << o.dump(2) << '\n';
            return;
        }
        case ResultFormat::kCsv:
        case ResultFormat::kTsv: {
            const Delimited kind = format == ResultFormat::kCsv ? Delimited::kCsv : Delimited::kTsv;
            noteCorrectedTracks(s.correctedTracks);
            writeDelimitedLine(out,
                               {"group", "n", "F1_mean", "F1_sd", "F2_mean", "F2_sd", "unit",
                                "normalisation", "at"},
                               kind);
            for (const auto& g : s.groups)
                writeDelimitedLine(
                    out,
                    {g.label, std::to_string(g.n), dataNumber(g.meanF1), dataNumber(g.sdF1),
                     dataNumber(g.meanF2), dataNumber(g.sdF2), s.unit,
                     analysis::normalisationName(s.normalisation), vowelMeasureText(s.options.at)},
                    kind);
            return;
        }
        case ResultFormat::kTable: {
            out << vowelStatement(s) << '\n';
            Table table({"group", "n", "F1 mean", "F1 sd", "F2 mean", "F2 sd"},
                        {false, true, true, true, true, true});
            auto cell = [](double v) { return std::isfinite(v) ? formatNumber(v, 4) : "-"; };
            for (const auto& g : s.groups)
                table.add({g.label, std::to_string(g.n), cell(g.meanF1), cell(g.sdF1),
                           cell(g.meanF2), cell(g.sdF2)});
            table.print(out);
            return;
        }
    }
}

void addVowelsCommand(CLI::App& app) {
    struct Options {
        std::string corpus;
        std::vector<std::string> queries;
        analysis::VowelGrouping by = analysis::VowelGrouping::kPhoneme;
        analysis::VowelMeasure at = analysis::VowelMeasure::kMid;
        std::string scale = "hz";
        std::string normalise = "none";
        std::string track = "fm";
        std::string plot;
        bool confidence = false, noSd = false, noPoints = false;
        std::string session, bundle, timeRef;
        std::vector<std::string> speakerWhere;
        ResultFormat format = ResultFormat::kTable;
    };
    auto o = std::make_shared<Options>();
    CLI::App* command = app.add_subcommand(
        "vowels",
        "F1 and F2 of the hits of EQL queries (from track fm, prosodb analyse --formants) per "
        "group: n, mean and sd, and with --plot a vowel chart (F2 and F1 reversed, 2-sd ellipses)");
    command->add_option("CORPUS", o->corpus, "Corpus file")->required();
    command->add_option("QUERY", o->queries, "EQL queries whose hits are the vowel tokens")
        ->required();
    const std::map<std::string, analysis::VowelGrouping> groupings{
        {"phoneme", analysis::VowelGrouping::kPhoneme},
        {"phoneme+stress", analysis::VowelGrouping::kPhonemeStress},
        {"condition", analysis::VowelGrouping::kCondition},
        {"speaker", analysis::VowelGrouping::kSpeaker}};
    command
        ->add_option("--by", o->by,
                     "Group by phoneme (the label without its stress digit, AH1 -> AH), "
                     "phoneme+stress (the label as it is), condition or speaker")
        ->transform(CLI::CheckedTransformer(groupings))
        ->default_str("phoneme");
    const std::map<std::string, analysis::VowelMeasure> measures{
        {"mid", analysis::VowelMeasure::kMid}, {"mean", analysis::VowelMeasure::kMean}};
    command
        ->add_option("--at", o->at,
                     "F1 and F2 at the segment's temporal midpoint (interpolated) or its mean")
        ->transform(CLI::CheckedTransformer(measures))
        ->default_str("mid");
    command->add_option("--scale", o->scale, "hz or bark (Traunmüller)")
        ->check(CLI::IsMember({"hz", "bark"}))
        ->default_str("hz");
    command
        ->add_option("--normalise,--normalize", o->normalise,
                     "Speaker normalisation: lobanov (z-scores per speaker), nearey (ln F minus "
                     "the speaker's mean ln F), bark or none; statistics over all the speaker's "
                     "frames in the corpus")
        ->check(CLI::IsMember({"none", "lobanov", "nearey", "bark"}))
        ->default_str("none");
    command->add_option("--track", o->track, "The formant track (F1, F2 its first two columns)")
        ->default_str("fm");
    command->add_option("--plot", o->plot, "Also draw the vowel chart into FILE.png or FILE.svg");
    command->add_flag("--confidence", o->confidence,
                      "Also draw each group's 95 % confidence ellipse of the mean (dashed)");
    command->add_flag("--no-sd-ellipses", o->noSd, "Leave out the 2-sd ellipses");
    command->add_flag("--no-points", o->noPoints, "Leave out the tokens");
    command->add_option("--session", o->session,
                        "Only sessions whose name matches this regular expression");
    command->add_option("--bundle", o->bundle,
                        "Only bundles whose name matches this regular expression");
    addSpeakerWhereOption(*command, o->speakerWhere);
    command->add_option("--time-ref", o->timeRef, "The SEGMENT level ITEM-level times come from");
    addResultFormatOption(*command, o->format);
    command->callback([o] {
        analysis::VowelOptions options;
        options.grouping = o->by;
        options.at = o->at;
        options.track = o->track;
        options.normalisation = *analysis::parseNormalisation(o->normalise);
        if (o->scale == "bark") {
            if (options.normalisation != analysis::Normalisation::kNone &&
                options.normalisation != analysis::Normalisation::kBark)
                throw CLI::ValidationError(
                    "--scale", "bark goes with --normalise none or bark, not " + o->normalise);
            options.normalisation = analysis::Normalisation::kBark;
        }
#ifndef PROSODB_COMPARE_PLOT
        if (!o->plot.empty())
            throw schema::Error(schema::ErrorKind::kUnsupported, "--plot",
                                "this prosodb was built without the charts library (Qt Charts), so "
                                "it cannot draw plots");
#endif
        const auto speakers = speakerConditions(o->speakerWhere);
        db::eql::QueryEngine engine(o->corpus);
        db::eql::QueryOptions query;
        query.sessionPattern = o->session;
        query.bundlePattern = o->bundle;
        if (!o->timeRef.empty()) query.timeRefLevel = o->timeRef;
        db::eql::ResultList rows;
        for (const std::string& q : o->queries) {
            db::eql::ResultList hits = engine.query(q, query);
            rows.insert(rows.end(), std::make_move_iterator(hits.begin()),
                        std::make_move_iterator(hits.end()));
        }
        db::Corpus corpus = db::Corpus::open(o->corpus, db::OpenMode::kReadOnly);
        analysis::keepSpeakersWhere(corpus, speakers, rows);
        analysis::TrackSource source(corpus);
        const analysis::VowelSpace space = analysis::measureVowels(corpus, source, rows, options);
        if (!space.missed.empty())
            warn(
                fmt::format("{} of {} hits have no F1 or F2 (no times, or no formant there) and "
                            "are left out",
                            space.missed.size(), rows.size()));
        if (space.tokens.empty())
            throw schema::Error(schema::ErrorKind::kNotFound, "vowels",
                                fmt::format("none of the {} hits has F1 and F2", rows.size()));
#ifdef PROSODB_COMPARE_PLOT
        if (!o->plot.empty()) {
            charts::VowelFigureOptions figure;
            figure.sdEllipses = !o->noSd;
            figure.confidenceEllipses = o->confidence;
            figure.points = !o->noPoints;
            figure.title = fmt::format("Vowel space of {}", corpus.meta().name);
            charts::writeFigure(charts::vowelFigure(space, figure), o->plot, {1800, 1500, 300});
        }
#endif
        printVowels(std::cout, space, o->format);
    });
}

const CommandRegistration kVowels{"", 64, addVowelsCommand};

}  // namespace

}  // namespace prosodb::cli
