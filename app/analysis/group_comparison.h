// app/analysis/group_comparison.h: two or more EQL queries side by side: n, duration, mean ± sd
// curves, scalar measures with Welch's t and Cohen's d.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "app/analysis/speaker_filter.h"
#include "app/analysis/speaker_normalisation.h"
#include "db/eql/query_engine.h"
#include "fitting/statistics.h"

namespace prosodb::analysis {

struct ComparisonGroup {
    std::string label;  // Shown in tables, legends; empty: the query text.
    std::string eql;
};

struct ComparisonOptions {
    // Curves, any name TrackSource accepts; a multi-column track gives one curve per column
    // ("fm:0", "fm:1"...). Empty: f0 and intensity, those the corpus has.
    std::vector<std::string> tracks;
    // Scalar measures: "duration" or TRACK:STAT with STAT one of mean, peak (maximum), min,
    // mid (the value at the temporal midpoint, interpolated) or extreme (the frame value
    // farthest from 0, sign kept). Empty: duration, f0:mean, f0:peak, intensity:mean,
    // intensity:peak, param:NAME:mid and param:NAME:extreme for the 19 parameters,
    // jaw_opening:peak and lip_aperture:peak, those the corpus has.
    std::vector<std::string> measures;
    int points = 21;              // Normalised points per curve, >= 2 (emuR's normalize_length N).
    double contextSeconds = 0.0;  // Curves only: widens each hit by this much on both sides.
    db::eql::QueryOptions query;  // Session and bundle filters, time reference, for every group.
    // Only hits of speakers meeting all of these (keepSpeakersWhere); empty: every speaker.
    std::vector<SpeakerCondition> speakerWhere;
    // Speaker normalisation of curves and measures (not duration): each value by its speaker's
    // statistics of that track over the whole corpus (SpeakerNormaliser); a measure is
    // normalised after it is taken (the normalised mean of the raw frames).
    Normalisation speakerNormalisation = Normalisation::kNone;
};

// A group's hits.
struct GroupSummary {
    std::string label;
    std::string eql;
    std::size_t n = 0;  // Hits with times.
    fitting::SampleSummary durationMs;
};

// One curve: at each of the N points, per group, the mean and sd over the hits that have a
// value there (n may differ from point to point where values are missing).
struct CurveBand {
    std::string track;  // "f0", "fm:1"...
    std::string unit;
    std::vector<double> x;  // times_norm of the points, 0..1 over [start − context, end + context].
    std::vector<std::vector<fitting::SampleSummary>> groups;  // [group][point].
};

// Welch's t and Cohen's d of group a − group b.
struct PairComparison {
    std::size_t a = 0;
    std::size_t b = 0;
    fitting::WelchTest welch;
    double cohensD = 0.0;
};

// One scalar measure: per group, its summary over the hits where it exists (a hit with no
// voiced frame has no F0 mean), and a test for each pair of groups (a < b).
struct MeasureComparison {
    std::string name;  // "duration", "f0:mean", "param:OPEN_JAW:mid"...
    std::string unit;
    std::vector<fitting::SampleSummary> groups;
    std::vector<PairComparison> pairs;
};

// All of it, plain data for tables and charts (curves with bands, measures as bars with
// error bars).
struct Comparison {
    std::vector<GroupSummary> groups;
    std::vector<CurveBand> curves;
    std::vector<MeasureComparison> measures;
    int points = 0;
    double contextSeconds = 0.0;
    Normalisation speakerNormalisation = Normalisation::kNone;
    // The hand-corrected tracks read (TrackSource::correctedTracks), which outputs state.
    std::vector<std::string> correctedTracks;
};

// Runs each group's query and compares them. kInvalidArgument for fewer than 2 groups,
// points < 2, a negative context, an unknown measure statistic; query errors (kParse, pointing
// at the character) name the group; a bundle without an asked-for track is kNotFound.
Comparison compareGroups(const std::filesystem::path& corpusFile,
                         const std::vector<ComparisonGroup>& groups,
                         const ComparisonOptions& options = {});

}  // namespace prosodb::analysis
