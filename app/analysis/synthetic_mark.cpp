// app/analysis/synthetic_mark.cpp: the synthetic mark read from settings, followed up derived
// takes' sources, and found in comparisons.
#include "app/analysis/synthetic_mark.h"

#include <algorithm>
#include <map>
#include <set>

#include <nlohmann/json.hpp>

#include "app/analysis/track_source.h"
#include "db/eql/query_engine.h"
#include "db/track_store.h"

namespace prosodb::analysis {

namespace {

// Algorithms of the tracks that take_measures and fit_take store from a take.
constexpr const char* kMeasureAlgorithm = "mocap-distance";
constexpr const char* kFitAlgorithmPrefix = "rig-fit-";

bool startsWith(const std::string& text, const char* prefix) {
    return text.rfind(prefix, 0) == 0;
}

// The names of the corpus's stored tracks made from takes, as compareGroups names them.
std::vector<std::string> takeTrackNames(db::Corpus& corpus) {
    std::set<std::string> names;
    for (const db::TrackSummary& t : corpus.tracks().list()) {
        const std::size_t dot = t.name.rfind('.');
        if (t.algorithm == kMeasureAlgorithm && dot != std::string::npos)
            names.insert(t.name.substr(dot + 1));
        else if (startsWith(t.algorithm, kFitAlgorithmPrefix))
            names.insert(t.name);
    }
    return {names.begin(), names.end()};
}

}  // namespace

std::optional<std::string> settingsSyntheticNote(const std::string& settings) {
    const nlohmann::json json = nlohmann::json::parse(settings, nullptr, false);
    if (json.is_discarded() || !json.is_object()) return std::nullopt;
    const auto it = json.find(kSyntheticSetting);
    if (it == json.end() || !it->is_string()) return std::nullopt;
    return it->get<std::string>();
}

std::string withSyntheticNote(const std::string& settings, const std::optional<std::string>& note) {
    if (!note) return settings;
    nlohmann::json json = nlohmann::json::parse(settings, nullptr, false);
    if (json.is_discarded() || !json.is_object()) json = nlohmann::json::object();
    json[kSyntheticSetting] = *note;
    return json.dump();
}

std::string syntheticMarkerText(const std::string& note) {
    std::string details = note;
    if (startsWith(details, kSyntheticMark))
        details.erase(0, std::char_traits<char>::length(kSyntheticMark));
    const auto first = details.find_first_not_of(": \t");
    details = first == std::string::npos
                  ? ""
                  : details.substr(first, details.find_last_not_of(" \t\r\n") + 1 - first);
    return std::string(kSyntheticDataMarker) + (details.empty() ? "" : " (" + details + ")") +
           ", not a recording";
}

std::optional<std::string> takeSyntheticNote(const std::vector<db::TakeSummary>& takes,
                                             schema::RowId takeId) {
    std::optional<schema::RowId> id = takeId;
    // A source chain is a few takes long; the bound only guards against a cycle in a corrupt
    // corpus.
    for (std::size_t step = 0; id && step <= takes.size(); ++step) {
        const auto take = std::find_if(takes.begin(), takes.end(),
                                       [&](const db::TakeSummary& t) { return t.id == *id; });
        if (take == takes.end()) return std::nullopt;
        if (auto note = settingsSyntheticNote(take->settings)) return note;
        id = take->sourceTakeId;
    }
    return std::nullopt;
}

std::optional<std::string> takeSyntheticNote(db::Corpus& corpus, schema::RowId takeId) {
    return takeSyntheticNote(corpus.takes().list(), takeId);
}

std::optional<std::string> bundleSyntheticNote(db::Corpus& corpus, schema::RowId bundleId) {
    // Derived takes are stored on their source's bundle, so the bundle's takes hold each chain.
    const std::vector<db::TakeSummary> takes = corpus.takes().list(bundleId);
    for (const db::TakeSummary& t : takes) {
        if (auto note = takeSyntheticNote(takes, t.id)) return note;
    }
    return std::nullopt;
}

std::optional<std::string> visemeLibrarySyntheticNote(db::Corpus& corpus,
                                                      const VisemeLibrary& library) {
    const std::vector<db::TakeSummary> takes = corpus.takes().list();
    for (const VisemeFitSource& f : library.fits) {
        if (auto note = settingsSyntheticNote(f.settings)) return note;
        if (auto note = takeSyntheticNote(takes, f.takeId)) return note;
    }
    return std::nullopt;
}

bool readsMotionCapture(const std::string& name, const std::vector<std::string>& takeTracks) {
    for (const char* prefix : {"param:", "marker:", "fit:"}) {
        if (startsWith(name, prefix)) return true;
    }
    const std::string base = canonicalMeasureName(name.substr(0, name.find_first_of(":@")));
    for (const char* measure : {"lip_aperture", "jaw_opening", "mouth_width", "lip_protrusion"}) {
        if (base == measure) return true;
    }
    return std::find(takeTracks.begin(), takeTracks.end(), base) != takeTracks.end();
}

std::optional<SyntheticComparison> syntheticPartOf(const std::filesystem::path& corpusFile,
                                                   const std::vector<ComparisonGroup>& groups,
                                                   const ComparisonOptions& options,
                                                   const Comparison& comparison) {
    db::Corpus corpus = db::Corpus::open(corpusFile, db::OpenMode::kReadOnly);
    const std::vector<std::string> takeTracks = takeTrackNames(corpus);
    SyntheticComparison out;
    for (const CurveBand& c : comparison.curves)
        if (readsMotionCapture(c.track, takeTracks)) out.curves.push_back(c.track);
    for (const MeasureComparison& m : comparison.measures)
        if (m.name != "duration" && readsMotionCapture(m.name, takeTracks))
            out.measures.push_back(m.name);
    if (out.curves.empty() && out.measures.empty()) return std::nullopt;

    db::eql::QueryEngine engine(corpusFile);
    std::map<schema::RowId, std::optional<std::string>> bundles;
    for (const ComparisonGroup& g : groups) {
        db::eql::ResultList rows = engine.query(g.eql, options.query);
        keepSpeakersWhere(corpus, options.speakerWhere, rows);
        for (const db::eql::ResultRow& row : rows) {
            auto [it, added] = bundles.try_emplace(row.bundleId);
            if (added) it->second = bundleSyntheticNote(corpus, row.bundleId);
            if (it->second) {
                out.note = *it->second;
                return out;
            }
        }
    }
    return std::nullopt;
}

}  // namespace prosodb::analysis
