// app/analysis/viseme_library.cpp: hits of a query, their fitted parameters through TrackSource,
// grouped and summarised.
#include "app/analysis/viseme_library.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <set>

#include <fmt/chrono.h>
#include <fmt/format.h>

#include "app/analysis/track_extraction.h"
#include "app/analysis/track_source.h"
#include "db/hierarchy_store.h"
#include "db/rig_store.h"
#include "db/session_store.h"
#include "schema/error.h"

namespace prosodb::analysis {

namespace {

using schema::Error;
using schema::ErrorKind;

constexpr int kLibraryParameters = fitting::kRigParameters;

std::string nowUtc() {
    const auto now = std::chrono::system_clock::now();
    return fmt::format("{:%Y-%m-%dT%H:%M:%SZ}",
                       fmt::gmtime(std::chrono::system_clock::to_time_t(now)));
}

bool isTakeNumber(const std::string& s) {
    return !s.empty() && s.size() < 18 &&
           std::all_of(s.begin(), s.end(), [](unsigned char c) { return c >= '0' && c <= '9'; });
}

// Words of one bundle: local id → text, read once per bundle.
class WordIndex {
public:
    WordIndex(db::Corpus& corpus, const std::string& level) : m_corpus(corpus), m_level(level) {
        const schema::HierarchyDef def = corpus.hierarchy().definitions();
        const schema::LevelDef* l = def.findLevel(level);
        m_present = l != nullptr;
        if (l) {
            for (const schema::AttributeDef& a : l->attributes) {
                if (a.name == "Text") m_attribute = "Text";
            }
            if (m_attribute.empty()) m_attribute = level;
        }
    }

    // The word dominating item `localId` of the bundle: (text, word id), or nullopt.
    std::optional<std::pair<std::string, std::int64_t>> wordOf(schema::RowId bundleId,
                                                               std::int64_t localId,
                                                               const std::string& hitLevel) {
        if (!m_present || hitLevel == m_level) return std::nullopt;
        const std::vector<std::int64_t> ids =
            m_corpus.hierarchy().ancestors(bundleId, localId, m_level);
        if (ids.empty()) return std::nullopt;
        auto it = m_texts.find(bundleId);
        if (it == m_texts.end()) {
            std::map<std::int64_t, std::string> texts;
            for (const schema::Item& item : m_corpus.hierarchy().items(bundleId, m_level)) {
                const std::string* text = item.label(m_attribute);
                const std::string* label = item.label(m_level);
                texts[item.localId] =
                    text && !text->empty() ? *text : (label ? *label : std::string());
            }
            it = m_texts.emplace(bundleId, std::move(texts)).first;
        }
        const auto t = it->second.find(ids.front());
        if (t == it->second.end()) return std::nullopt;
        return std::make_pair(t->second, ids.front());
    }

private:
    db::Corpus& m_corpus;
    std::string m_level;
    std::string m_attribute;
    bool m_present = false;
    std::map<schema::RowId, std::map<std::int64_t, std::string>> m_texts;
};

}  // namespace

const char* visemeGroupingName(VisemeGrouping grouping) {
    switch (grouping) {
        case VisemeGrouping::kPhoneme:
            return "phoneme";
        case VisemeGrouping::kPhonemeStress:
            return "phoneme+stress";
        case VisemeGrouping::kPhonemeCondition:
            return "phoneme+condition";
        case VisemeGrouping::kPhonemeStressCondition:
            return "phoneme+stress+condition";
    }
    return "phoneme";
}

std::optional<VisemeGrouping> visemeGroupingFromName(std::string_view name) {
    for (VisemeGrouping g :
         {VisemeGrouping::kPhoneme, VisemeGrouping::kPhonemeStress,
          VisemeGrouping::kPhonemeCondition, VisemeGrouping::kPhonemeStressCondition}) {
        if (name == visemeGroupingName(g)) return g;
    }
    return std::nullopt;
}

bool groupsByStress(VisemeGrouping grouping) {
    return grouping == VisemeGrouping::kPhonemeStress ||
           grouping == VisemeGrouping::kPhonemeStressCondition;
}

bool groupsByCondition(VisemeGrouping grouping) {
    return grouping == VisemeGrouping::kPhonemeCondition ||
           grouping == VisemeGrouping::kPhonemeStressCondition;
}

std::string visemeGroupKey(const std::string& phoneme,
                           int stress,
                           const std::string& condition,
                           VisemeGrouping grouping) {
    std::string key = phoneme;
    if (groupsByStress(grouping) && stress >= 0) key += std::to_string(stress);
    if (groupsByCondition(grouping)) key += "/" + condition;
    return key;
}

std::optional<BundleFit> bundleFit(db::Corpus& corpus,
                                   schema::RowId bundleId,
                                   const std::string& selector) {
    std::optional<BundleFit> chosen;
    const bool byId = isTakeNumber(selector);
    for (const db::TakeSummary& take : corpus.takes().list(bundleId)) {
        for (const db::FitSummary& fit : corpus.fits().list(take.id)) {
            if (byId && fit.id != std::stoll(selector)) continue;
            if (!byId && !selector.empty() && fit.method != selector) continue;
            if (!chosen || fit.id > chosen->fit.id) chosen = BundleFit{fit, take};
        }
    }
    return chosen;
}

std::vector<VisemeHit> collectVisemeHits(db::Corpus& corpus,
                                         db::eql::QueryEngine& engine,
                                         const VisemeLibraryOptions& options,
                                         std::size_t& hitsWithTimes,
                                         std::size_t& withoutFit,
                                         std::vector<VisemeFitSource>* fits) {
    if (options.points < 2 || options.points > 1000)
        throw Error(ErrorKind::kInvalidArgument, "--points",
                    fmt::format("{} is not within 2..1000", options.points));
    const db::eql::ResultList rows = engine.query(options.query, options.queryOptions);
    TrackSource source(corpus);
    WordIndex words(corpus, options.wordLevel);
    std::map<std::string, std::string> conditions;
    for (const schema::Session& s : corpus.sessions().sessions()) conditions[s.name] = s.condition;
    std::map<schema::RowId, std::optional<BundleFit>> fitOf;
    std::set<schema::RowId> listed;
    const std::string suffix = options.fit.empty() ? "" : "@" + options.fit;
    const auto& names = fitting::rigParameterNames();
    hitsWithTimes = 0;
    withoutFit = 0;
    std::vector<VisemeHit> hits;
    for (const db::eql::ResultRow& row : rows) {
        const auto span = rowSpanSeconds(row);
        if (!span || row.type == "EVENT") continue;
        ++hitsWithTimes;
        auto f = fitOf.find(row.bundleId);
        if (f == fitOf.end())
            f = fitOf.emplace(row.bundleId, bundleFit(corpus, row.bundleId, options.fit)).first;
        if (!f->second) {
            ++withoutFit;
            continue;
        }
        VisemeHit hit;
        hit.bundleId = row.bundleId;
        hit.session = row.session;
        hit.bundle = row.bundle;
        hit.condition = conditions.count(row.session) ? conditions[row.session] : "";
        hit.level = row.level;
        hit.itemId = row.startItemId;
        hit.label = row.labels;
        const fitting::PhoneSegment split = fitting::phoneSegment(row.labels, 0.0, 1.0);
        hit.phoneme = split.label;
        hit.stress = split.stress;
        hit.start = span->first;
        hit.end = span->second;
        hit.fitId = f->second->fit.id;
        if (const auto w = words.wordOf(row.bundleId, row.startItemId, row.level)) {
            hit.word = w->first;
            hit.wordItemId = w->second;
        }
        const auto n = static_cast<std::size_t>(options.points);
        hit.trajectory.assign(n, fitting::RigParameters{});
        for (int p = 0; p < kLibraryParameters; ++p) {
            const SampledTrack& track =
                source.get(row.bundleId, "param:" + names[static_cast<std::size_t>(p)] + suffix);
            hit.midpoint[static_cast<std::size_t>(p)] =
                interpolateAt(track, (hit.start + hit.end) / 2, 0);
            for (std::size_t i = 0; i < n; ++i) {
                const double t = hit.start + static_cast<double>(i) * (hit.end - hit.start) /
                                                 static_cast<double>(n - 1);
                hit.trajectory[i][static_cast<std::size_t>(p)] = interpolateAt(track, t, 0);
            }
        }
        if (fits && listed.insert(hit.fitId).second) {
            const BundleFit& bf = *f->second;
            VisemeFitSource s;
            s.fitId = bf.fit.id;
            s.takeId = bf.take.id;
            s.takeName = bf.take.name;
            s.bundle = row.session + "/" + row.bundle;
            s.method = bf.fit.method;
            s.created = bf.fit.created;
            s.settings = corpus.fits().get(bf.fit.id).settings;
            const schema::Rig rig = corpus.rigs().get(bf.fit.rigId);
            s.rigId = rig.id;
            s.rigName = rig.name;
            s.rigSha256 = rig.sha256;
            fits->push_back(std::move(s));
        }
        hits.push_back(std::move(hit));
    }
    if (fits)
        std::sort(fits->begin(), fits->end(),
                  [](const auto& a, const auto& b) { return a.fitId < b.fitId; });
    return hits;
}

std::vector<VisemeGroup> summariseVisemeHits(const std::vector<VisemeHit>& hits,
                                             VisemeGrouping grouping,
                                             const std::vector<bool>* include) {
    std::map<std::string, std::vector<std::size_t>> members;
    for (std::size_t i = 0; i < hits.size(); ++i) {
        if (include && !(*include)[i]) continue;
        members[visemeGroupKey(hits[i].phoneme, hits[i].stress, hits[i].condition, grouping)]
            .push_back(i);
    }
    std::vector<VisemeGroup> out;
    std::vector<double> values;
    for (const auto& [key, idx] : members) {
        const VisemeHit& first = hits[idx.front()];
        VisemeGroup g;
        g.key = key;
        g.phoneme = first.phoneme;
        if (groupsByStress(grouping) && first.stress >= 0) g.stress = first.stress;
        if (groupsByCondition(grouping)) g.condition = first.condition;
        g.n = idx.size();
        values.clear();
        for (std::size_t i : idx) values.push_back((hits[i].end - hits[i].start) * 1000.0);
        g.durationMs = fitting::summarise(values);
        for (std::size_t p = 0; p < static_cast<std::size_t>(kLibraryParameters); ++p) {
            values.clear();
            for (std::size_t i : idx) values.push_back(hits[i].midpoint[p]);
            g.midpoint[p] = fitting::summarise(values);
        }
        const std::size_t points = first.trajectory.size();
        g.trajectory.resize(points);
        for (std::size_t k = 0; k < points; ++k) {
            for (std::size_t p = 0; p < static_cast<std::size_t>(kLibraryParameters); ++p) {
                values.clear();
                for (std::size_t i : idx)
                    values.push_back(k < hits[i].trajectory.size()
                                         ? hits[i].trajectory[k][p]
                                         : std::numeric_limits<double>::quiet_NaN());
                g.trajectory[k][p] = fitting::summarise(values);
            }
        }
        // Complete cases only, so the matrix is a proper (positive semi-definite) covariance.
        std::array<double, kLibraryParameters> mean{};
        std::vector<const fitting::RigParameters*> complete;
        for (std::size_t i : idx) {
            const auto& m = hits[i].midpoint;
            if (std::all_of(m.begin(), m.end(), [](double v) { return std::isfinite(v); }))
                complete.push_back(&m);
        }
        g.covarianceN = complete.size();
        for (auto& r : g.covariance) r.fill(std::numeric_limits<double>::quiet_NaN());
        if (complete.size() >= 2) {
            for (const auto* m : complete)
                for (std::size_t p = 0; p < static_cast<std::size_t>(kLibraryParameters); ++p)
                    mean[p] += (*m)[p];
            for (double& v : mean) v /= static_cast<double>(complete.size());
            for (std::size_t a = 0; a < static_cast<std::size_t>(kLibraryParameters); ++a) {
                for (std::size_t b = a; b < static_cast<std::size_t>(kLibraryParameters); ++b) {
                    double s = 0.0;
                    for (const auto* m : complete) s += ((*m)[a] - mean[a]) * ((*m)[b] - mean[b]);
                    g.covariance[a][b] = g.covariance[b][a] =
                        s / static_cast<double>(complete.size() - 1);
                }
            }
        }
        out.push_back(std::move(g));
    }
    return out;
}

VisemeLibrary buildVisemeLibrary(const std::filesystem::path& corpusFile,
                                 const VisemeLibraryOptions& options) {
    db::eql::QueryEngine engine(corpusFile);
    db::Corpus corpus = db::Corpus::open(corpusFile, db::OpenMode::kReadOnly);
    VisemeLibrary lib;
    const db::CorpusMeta meta = corpus.meta();
    lib.corpusPath = std::filesystem::absolute(corpusFile).lexically_normal().string();
    lib.corpusName = meta.name;
    lib.corpusUuid = meta.uuid;
    lib.created = nowUtc();
    lib.query = options.query;
    lib.grouping = options.grouping;
    lib.points = options.points;
    lib.fitSelector = options.fit;
    const std::vector<VisemeHit> hits =
        collectVisemeHits(corpus, engine, options, lib.hits, lib.hitsWithoutFit, &lib.fits);
    if (hits.empty()) {
        throw Error(
            ErrorKind::kNotFound, fmt::format("query '{}'", options.query),
            lib.hits == 0
                ? "has no hits with times"
                : fmt::format("its {} hits are in bundles without a fit{} (run prosodb fit first)",
                              lib.hits, options.fit.empty() ? "" : " '" + options.fit + "'"));
    }
    lib.groups = summariseVisemeHits(hits, options.grouping);
    return lib;
}

fitting::VisemeTable visemeTableFromLibrary(const std::vector<VisemeGroup>& groups,
                                            const fitting::VisemeTable& base,
                                            VisemeGrouping grouping) {
    fitting::VisemeTable table = base;
    table.phonemes.clear();
    for (const VisemeGroup& g : groups) {
        const auto known = base.phonemes.find(g.phoneme);
        fitting::Viseme v;
        if (known != base.phonemes.end())
            v = known->second;
        else
            v.target = base.rest.target;
        for (std::size_t p = 0; p < static_cast<std::size_t>(kLibraryParameters); ++p) {
            if (g.midpoint[p].n > 0 && std::isfinite(g.midpoint[p].mean))
                v.target[p] = g.midpoint[p].mean;
        }
        table.phonemes[g.key] = v;
    }
    if (groupsByStress(grouping)) {
        table.stressScale = {1.0, 1.0, 1.0};
        table.unmarkedStress = 1.0;
    }
    fitting::validateVisemeTable(table);
    return table;
}

}  // namespace prosodb::analysis
