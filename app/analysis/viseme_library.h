// app/analysis/viseme_library.h: viseme libraries from a corpus's fitted parameters: per phoneme (×
// stress × condition) midpoint statistics, mean trajectories, covariances.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "db/corpus.h"
#include "db/eql/query_engine.h"
#include "db/fit_store.h"
#include "db/take_store.h"
#include "fitting/coarticulation.h"
#include "fitting/rig_definition.h"
#include "fitting/statistics.h"

namespace prosodb::analysis {

// What a library's groups are: the phoneme (label without its stress digit), optionally with
// the stress digit and/or the session's speaking condition.
enum class VisemeGrouping { kPhoneme, kPhonemeStress, kPhonemeCondition, kPhonemeStressCondition };

// "phoneme", "phoneme+stress", "phoneme+condition", "phoneme+stress+condition" and back
// (nullopt for anything else).
const char* visemeGroupingName(VisemeGrouping grouping);
std::optional<VisemeGrouping> visemeGroupingFromName(std::string_view name);
bool groupsByStress(VisemeGrouping grouping);
bool groupsByCondition(VisemeGrouping grouping);

struct VisemeLibraryOptions {
    std::string query = "Phoneme =~ .*";  // EQL; its hits are the library's samples.
    VisemeGrouping grouping = VisemeGrouping::kPhoneme;
    int points = 11;  // Time-normalised trajectory points, 2..1000.
    // Which fit of each bundle: "" its latest, a method ("lm", "grid": the latest with that
    // method) or a fit id, as TrackSource's param:NAME@FIT.
    std::string fit;
    db::eql::QueryOptions queryOptions;
    std::string wordLevel = "Word";  // The level whose items are the words of hits.
};

// One hit with its fitted parameters.
struct VisemeHit {
    schema::RowId bundleId = 0;
    std::string session;
    std::string bundle;
    std::string condition;    // The session's speaking condition.
    std::string level;        // The hit's level.
    std::int64_t itemId = 0;  // Bundle-local id of the hit's (first) item.
    std::string label;        // As the query gave it, e.g. "AH1".
    std::string phoneme;      // Without the stress digit: "AH".
    int stress = -1;          // 0, 1, 2; −1 unmarked.
    double start = 0.0;       // Seconds.
    double end = 0.0;
    std::optional<std::string> word;  // The dominating word's Text (else its label).
    std::int64_t wordItemId = -1;     // Bundle-local id of that word item, −1 without one.
    schema::RowId fitId = 0;
    // At (start + end) / 2, linearly interpolated between the two frames around it; NaN when
    // either frame is missing.
    fitting::RigParameters midpoint{};
    // At points i (end − start) / (N − 1) after start, interpolated the same way.
    std::vector<fitting::RigParameters> trajectory;
};

// The key of a hit's group: "AH", "AH1", "AH/loud", "AH1/loud" (unmarked stress has no digit).
std::string visemeGroupKey(const std::string& phoneme,
                           int stress,
                           const std::string& condition,
                           VisemeGrouping grouping);

// One group of a library. Summaries skip missing values, so per-parameter n may be below n.
struct VisemeGroup {
    std::string key;
    std::string phoneme;
    std::optional<int> stress;  // Set when grouped by stress and the phoneme has a digit.
    std::optional<std::string> condition;  // Set when grouped by condition.
    std::size_t n = 0;                     // Hits.
    fitting::SampleSummary durationMs;
    std::array<fitting::SampleSummary, fitting::kRigParameters> midpoint{};
    std::vector<std::array<fitting::SampleSummary, fitting::kRigParameters>>
        trajectory;  // [point][parameter].
    // Sample covariance (divisor n − 1) of the midpoint vectors over the hits with all 19
    // midpoint values; NaN everywhere when fewer than 2 such hits.
    std::size_t covarianceN = 0;
    std::array<std::array<double, fitting::kRigParameters>, fitting::kRigParameters> covariance{};
};

// A fit the library's values came from, with its rig.
struct VisemeFitSource {
    schema::RowId fitId = 0;
    schema::RowId takeId = 0;
    std::string takeName;
    std::string bundle;  // "session/bundle".
    std::string method;
    std::string settings;  // The fit's settings JSON.
    std::string created;
    schema::RowId rigId = 0;
    std::string rigName;
    std::string rigSha256;
};

struct VisemeLibrary {
    std::string corpusPath;
    std::string corpusName;
    std::string corpusUuid;
    std::string created;  // ISO 8601 UTC, when the library was built.
    std::string query;
    VisemeGrouping grouping = VisemeGrouping::kPhoneme;
    int points = 11;
    std::string fitSelector;
    std::size_t hits = 0;               // Hits of the query with times.
    std::size_t hitsWithoutFit = 0;     // Of those, hits in bundles without a fit (not used).
    std::vector<VisemeFitSource> fits;  // By fit id.
    std::vector<VisemeGroup> groups;    // By key.
};

// The fit TrackSource reads param:NAME[@selector] of a bundle from: the newest (highest id)
// fit of any of the bundle's takes with that method or id. nullopt when there is none.
struct BundleFit {
    db::FitSummary fit;
    db::TakeSummary take;
};
std::optional<BundleFit> bundleFit(db::Corpus& corpus,
                                   schema::RowId bundleId,
                                   const std::string& selector);

// The query's hits with their parameters (TrackSource's param:NAME[@fit]) at the midpoint and
// at `options.points` normalised points, and their words (options.wordLevel ancestors; none
// when the corpus has no such level). Hits without times are dropped; hits in bundles
// without a fit are dropped and counted in `withoutFit`, and their fits are appended to
// `fits` when given. kInvalidArgument for points out of range; query errors propagate.
std::vector<VisemeHit> collectVisemeHits(db::Corpus& corpus,
                                         db::eql::QueryEngine& engine,
                                         const VisemeLibraryOptions& options,
                                         std::size_t& hitsWithTimes,
                                         std::size_t& withoutFit,
                                         std::vector<VisemeFitSource>* fits = nullptr);

// Groups of `hits` (those with include[i] set, or all when include is null), sorted by key.
// The trajectory has as many points as the hits have.
std::vector<VisemeGroup> summariseVisemeHits(const std::vector<VisemeHit>& hits,
                                             VisemeGrouping grouping,
                                             const std::vector<bool>* include = nullptr);

// The whole library of a corpus file. kNotFound when no hit has fitted parameters (naming the
// query), besides the errors of collectVisemeHits.
VisemeLibrary buildVisemeLibrary(const std::filesystem::path& corpusFile,
                                 const VisemeLibraryOptions& options = {});

// The library as a coarticulation table over its group keys: each group's targets are its
// midpoint means (a parameter without a mean keeps the base's target for that phoneme, else
// the rest target) and its dominance is the base table's for the phoneme ("AH" for "AH1/loud";
// fitting::Dominance{} when the base lacks it). Rest, silence labels and scales come from
// `base`, except that a dimension the library groups by is measured, not modelled: grouping by
// stress sets every stress factor to 1 (the segments' labels are then the keys, stress
// included). Errors of fitting::validateVisemeTable.
fitting::VisemeTable visemeTableFromLibrary(const std::vector<VisemeGroup>& groups,
                                            const fitting::VisemeTable& base,
                                            VisemeGrouping grouping);

}  // namespace prosodb::analysis
