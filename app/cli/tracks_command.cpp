// app/cli/tracks_command.cpp: `prosodb tracks CORPUS 'EQL' --track NAME`, emuR's get_trackdata for
// a query's hits.
#include <cmath>
#include <iostream>
#include <memory>
#include <optional>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "app/analysis/speaker_normalisation.h"
#include "app/analysis/track_extraction.h"
#include "app/cli/commands.h"
#include "app/cli/delimited_output.h"
#include "app/cli/output.h"
#include "app/cli/result_output.h"
#include "app/cli/speaker_where_option.h"
#include "db/corpus.h"
#include "db/eql/query_engine.h"

namespace prosodb::cli {

namespace {

std::vector<std::string> header(const analysis::TrackData& data) {
    std::vector<std::string> h{"sl_rowIdx"};
    for (const std::string& c : db::eql::resultColumns()) h.push_back(c);
    for (const char* c : {"times_orig", "times_rel", "times_norm"}) h.emplace_back(c);
    for (int c = 0; c < data.columns; ++c) h.push_back(fmt::format("T{}", c + 1));
    return h;
}

std::vector<std::string> cells(const analysis::TrackData& data,
                               const db::eql::ResultList& rows,
                               std::size_t f) {
    std::vector<std::string> out{std::to_string(data.row[f] + 1)};
    for (std::string& c : resultCells(rows[data.row[f]])) out.push_back(std::move(c));
    // Times to the ns, as the result's start and end columns; values exactly.
    auto time = [](double v) { return std::isfinite(v) ? formatNumber(v, 6) : dataNumber(v); };
    out.push_back(time(data.timesOrig[f]));
    out.push_back(time(data.timesRel[f]));
    out.push_back(time(data.timesNorm[f]));
    for (int c = 0; c < data.columns; ++c) out.push_back(dataNumber(data.at(f, c)));
    return out;
}

nlohmann::ordered_json trackNumber(double v) {
    return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr);
}

nlohmann::ordered_json frameJson(const analysis::TrackData& data,
                                 const db::eql::ResultList& rows,
                                 std::size_t f) {
    using json = nlohmann::ordered_json;
    const db::eql::ResultRow& r = rows[data.row[f]];
    auto opt = [](const auto& v) { return v ? json(*v) : json(nullptr); };
    json o{{"sl_rowIdx", data.row[f] + 1},
           {"labels", r.labels},
           {"start", opt(r.startMs)},
           {"end", opt(r.endMs)},
           {"session", r.session},
           {"bundle", r.bundle},
           {"start_item_id", r.startItemId},
           {"end_item_id", r.endItemId},
           {"level", r.level},
           {"attribute", r.attribute},
           {"start_item_seq_idx", r.startItemSeqIdx},
           {"end_item_seq_idx", r.endItemSeqIdx},
           {"type", r.type},
           {"sample_start", opt(r.sampleStart)},
           {"sample_end", opt(r.sampleEnd)},
           {"sample_rate", r.sampleRate},
           {"times_orig", trackNumber(data.timesOrig[f])},
           {"times_rel", trackNumber(data.timesRel[f])},
           {"times_norm", trackNumber(data.timesNorm[f])}};
    for (int c = 0; c < data.columns; ++c)
        o[fmt::format("T{}", c + 1)] = trackNumber(data.at(f, c));
    return o;
}

// `normalisation` empty: emuR's columns alone; else the columns unit and speaker_normalisation
// follow them on every frame.
void print(std::ostream& out,
           const analysis::TrackData& data,
           const db::eql::ResultList& rows,
           ResultFormat format,
           const std::string& normalisation) {
    auto withNormalisation = [&](std::vector<std::string> cells, bool header) {
        if (!normalisation.empty()) {
            cells.push_back(header ? "unit" : data.unit);
            cells.push_back(header ? "speaker_normalisation" : normalisation);
        }
        return cells;
    };
    switch (format) {
        case ResultFormat::kJson: {
            nlohmann::ordered_json all = nlohmann::ordered_json::array();
            for (std::size_t f = 0; f < data.frames(); ++f) {
                all.push_back(frameJson(data, rows, f));
                if (!normalisation.empty()) {
                    all.back()["unit"] = data.unit;
                    all.back()["speaker_normalisation"] = normalisation;
                }
            }
            out << all.dump(2) << '\n';
            return;
        }
        case ResultFormat::kCsv:
        case ResultFormat::kTsv: {
            const Delimited kind = format == ResultFormat::kCsv ? Delimited::kCsv : Delimited::kTsv;
            writeDelimitedLine(out, withNormalisation(header(data), true), kind);
            for (std::size_t f = 0; f < data.frames(); ++f)
                writeDelimitedLine(out, withNormalisation(cells(data, rows, f), false), kind);
            return;
        }
        case ResultFormat::kTable: {
            const std::vector<std::string> h = withNormalisation(header(data), true);
            std::vector<bool> numeric(h.size(), true);
            for (std::size_t i : {1, 4, 5, 8, 9, 12})
                numeric[i] = false;  // labels, session, bundle, level, attribute, type
            if (!normalisation.empty()) numeric[h.size() - 1] = numeric[h.size() - 2] = false;
            Table table(h, numeric);
            for (std::size_t f = 0; f < data.frames(); ++f)
                table.add(withNormalisation(cells(data, rows, f), false));
            table.print(out);
            return;
        }
    }
}

void addTracksCommand(CLI::App& app) {
    struct Options {
        std::string corpus;
        std::string eql;
        std::string track;
        std::optional<double> cut;
        int npoints = 1;
        std::optional<int> normalise;
        double context = 0.0;
        std::string session;
        std::string bundle;
        std::vector<std::string> speakerWhere;
        std::string timeRef;
        ResultFormat format = ResultFormat::kTable;
        std::string speakerNormalise = "none";
    };
    auto options = std::make_shared<Options>();
    CLI::App* command = app.add_subcommand("tracks",
                                           "Run an EQL2 query and print a track's frames within "
                                           "each hit, as emuR's get_trackdata: one row "
                                           "per frame with sl_rowIdx, the hit's columns, "
                                           "times_orig, times_rel (ms), times_norm and T1..Tn");
    command->add_option("CORPUS", options->corpus, "Corpus file")->required();
    command->add_option("EQL", options->eql, "The query, e.g. 'Phonetic == i:'")->required();
    command
        ->add_option(
            "--track", options->track,
            "The track: a stored one (f0, intensity, fm, or fm:1 for its second column), a fitted "
            "parameter param:OPEN_JAW[@FIT], a marker coordinate marker:NAME:x|y|z[@TAKE], or a "
            "measure stored by prosodb measure (lip_aperture or aperture, jaw_opening or jaw, ...)")
        ->required();
    auto* cut = command->add_option(
        "--cut", options->cut,
        "Only the frame nearest this fraction of each segment, 0..1 (0.5: the midpoint)");
    command
        ->add_option("--npoints", options->npoints,
                     "With --cut (or for EVENT hits): this many frames around that frame (odd: "
                     "centred; even: "
                     "one more after)")
        ->check(CLI::PositiveNumber);
    auto* normalise =
        command
            ->add_option("--normalise,--normalize", options->normalise,
                         "This many time-normalised points per hit (>= 2), linearly interpolated")
            ->check(CLI::Range(2, 100000));
    cut->excludes(normalise);
    normalise->excludes(cut);
    command
        ->add_option("--context", options->context,
                     "Seconds of context before and after each hit (not with --cut)")
        ->check(CLI::NonNegativeNumber);
    command->add_option("--session", options->session,
                        "Only sessions whose name matches this regular expression");
    command->add_option("--bundle", options->bundle,
                        "Only bundles whose name matches this regular expression");
    addSpeakerWhereOption(*command, options->speakerWhere);
    command->add_option(
        "--time-ref", options->timeRef,
        "The SEGMENT level ITEM-level times come from, when an ITEM level dominates several");
    command
        ->add_option("--speaker-normalise,--speaker-normalize", options->speakerNormalise,
                     "Speaker normalisation of the values, per speaker over all its frames of the "
                     "track in the corpus: lobanov or z (z-scores), nearey (ln minus the "
                     "speaker's mean ln), bark, semitones (re the speaker's median), or none; "
                     "adds columns unit and speaker_normalisation (--normalise is time "
                     "normalisation)")
        ->check(
            CLI::IsMember({"none", "lobanov", "nearey", "bark", "semitones", "st", "z", "zscore"}))
        ->default_str("none");
    addResultFormatOption(*command, options->format);
    command->callback([options, cut] {
        if (options->npoints > 1 && cut->count() == 0 && options->normalise) {
            throw CLI::ValidationError("--npoints", "goes with --cut, not with --normalise");
        }
        if (options->context > 0 && cut->count() > 0) {
            throw CLI::ValidationError("--context", "has no meaning with --cut");
        }
        const auto speakers = speakerConditions(options->speakerWhere);
        db::eql::QueryEngine engine(options->corpus);
        db::eql::QueryOptions query;
        query.sessionPattern = options->session;
        query.bundlePattern = options->bundle;
        if (!options->timeRef.empty()) query.timeRefLevel = options->timeRef;
        db::eql::ResultList rows = engine.query(options->eql, query);
        db::Corpus corpus = db::Corpus::open(options->corpus, db::OpenMode::kReadOnly);
        analysis::keepSpeakersWhere(corpus, speakers, rows);
        analysis::TrackSource source(corpus);
        analysis::ExtractionOptions extraction;
        extraction.cut = options->cut;
        extraction.npoints = options->npoints;
        extraction.normalise = options->normalise;
        extraction.contextSeconds = options->context;
        analysis::TrackData data = analysis::extractTrack(source, rows, options->track, extraction);
        const analysis::Normalisation normalisation =
            *analysis::parseNormalisation(options->speakerNormalise);
        if (normalisation != analysis::Normalisation::kNone)
            analysis::SpeakerNormaliser(corpus, source, options->track, normalisation)
                .apply(data, rows);
        if (!data.emptyRows.empty()) {
            std::string list;
            for (std::size_t i = 0; i < data.emptyRows.size() && i < 10; ++i)
                list += (i ? ", " : "") + std::to_string(data.emptyRows[i] + 1);
            if (data.emptyRows.size() > 10) list += ", ...";
            warn(fmt::format(
                "{} of {} hits gave no frame of track {} (no times, or shorter than a frame step): "
                "sl_rowIdx {}",
                data.emptyRows.size(), rows.size(), options->track, list));
        }
        noteCorrectedTracks(source.correctedTracks());
        print(std::cout, data, rows, options->format,
              normalisation == analysis::Normalisation::kNone
                  ? ""
                  : analysis::normalisationName(normalisation));
    });
}

const CommandRegistration kTracks{"", 62, addTracksCommand};

}  // namespace

}  // namespace prosodb::cli
