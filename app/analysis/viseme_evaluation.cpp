// app/analysis/viseme_evaluation.cpp: leave one word out, predict through Coarticulation and the
// fit's rig, compare with the fit and the markers.
#include "app/analysis/viseme_evaluation.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <set>

#include <fmt/format.h>

#include "app/analysis/fitted_rig.h"
#include "app/analysis/track_extraction.h"
#include "app/analysis/track_source.h"
#include "db/fit_store.h"
#include "db/hierarchy_store.h"
#include "schema/error.h"

namespace prosodb::analysis {

namespace {

using schema::Error;
using schema::ErrorKind;

constexpr std::size_t kEvalParameters = fitting::kRigParameters;

// One item of the hits' level in a bundle, for the phoneme sequence a word is predicted in.
struct ContextSegment {
    std::int64_t itemId = 0;
    std::string phoneme;
    int stress = -1;
    double start = 0.0;
    double end = 0.0;
};

int oppositeStress(int stress) {
    return stress == 0 ? 1 : 0;
}

bool isSilence(const fitting::VisemeTable& table, const std::string& phoneme) {
    return phoneme.empty() || std::find(table.silenceLabels.begin(), table.silenceLabels.end(),
                                        phoneme) != table.silenceLabels.end();
}

// What a token's prediction needs from its bundle's fit, read once per fit.
struct FitContext {
    const FittedRig* rig = nullptr;
    fitting::RigObservations observations;
};

}  // namespace

void PredictionError::add(const PredictionError& o) {
    frames += o.frames;
    markerSamples += o.markerSamples;
    for (std::size_t p = 0; p < kEvalParameters; ++p) sumSq[p] += o.sumSq[p];
    markerSumSq += o.markerSumSq;
    fitMarkerSumSq += o.fitMarkerSumSq;
}

void PredictionError::finish() {
    const double nan = std::nan("");
    double all = 0.0;
    for (std::size_t p = 0; p < kEvalParameters; ++p) {
        parameterRms[p] = frames ? std::sqrt(sumSq[p] / static_cast<double>(frames)) : nan;
        all += sumSq[p];
    }
    parameterRmsAll = frames ? std::sqrt(all / static_cast<double>(frames * kEvalParameters)) : nan;
    markerRmsMm = markerSamples ? std::sqrt(markerSumSq / static_cast<double>(markerSamples)) : nan;
    fitMarkerRmsMm =
        markerSamples ? std::sqrt(fitMarkerSumSq / static_cast<double>(markerSamples)) : nan;
}

VisemeEvaluation evaluateVisemeLibrary(const std::filesystem::path& corpusFile,
                                       const VisemeLibraryOptions& library,
                                       const VisemeEvaluationOptions& options) {
    db::eql::QueryEngine engine(corpusFile);
    db::Corpus corpus = db::Corpus::open(corpusFile, db::OpenMode::kReadOnly);
    if (!corpus.hierarchy().definitions().findLevel(library.wordLevel)) {
        throw Error(
            ErrorKind::kInvalidArgument, "--evaluate",
            fmt::format("the corpus has no level {} to leave words out by", library.wordLevel));
    }
    std::size_t withTimes = 0, withoutFit = 0;
    std::vector<VisemeHit> hits = collectVisemeHits(corpus, engine, library, withTimes, withoutFit);
    if (hits.empty()) {
        throw Error(ErrorKind::kNotFound, fmt::format("query '{}'", library.query),
                    withTimes == 0 ? "has no hits with times"
                                   : "has no hits in bundles with a fit (run prosodb fit first)");
    }
    for (VisemeHit& h : hits) h.trajectory.clear();  // Only midpoints make targets.
    const fitting::VisemeTable& base = options.targets;
    fitting::validateVisemeTable(base);

    VisemeEvaluation out;
    out.grouping = library.grouping;
    out.stress = options.stress;
    std::map<std::string, std::set<std::pair<schema::RowId, std::int64_t>>> tokens;
    std::map<std::pair<schema::RowId, std::int64_t>, std::string> tokenCondition;
    std::set<std::string> levels;
    for (const VisemeHit& h : hits) {
        if (!h.word) {
            ++out.hitsWithoutWord;
            continue;
        }
        tokens[*h.word].insert({h.bundleId, h.wordItemId});
        tokenCondition[{h.bundleId, h.wordItemId}] = h.condition;
        levels.insert(h.level);
    }
    if (tokens.empty()) {
        throw Error(
            ErrorKind::kInvalidArgument, "--evaluate",
            fmt::format("no hit of '{}' lies in a {} item, so there are no words to leave out",
                        library.query, library.wordLevel));
    }

    // Every item of the hits' levels, so that a word is predicted within its neighbours.
    std::map<std::string, std::map<schema::RowId, std::vector<ContextSegment>>> context;
    for (const std::string& level : levels) {
        for (const db::eql::ResultRow& row :
             engine.query(fmt::format("{} =~ .*", level), library.queryOptions)) {
            const auto span = rowSpanSeconds(row);
            if (!span || row.type == "EVENT" || !(span->second > span->first)) continue;
            const fitting::PhoneSegment s = fitting::phoneSegment(row.labels, 0.0, 1.0);
            context[level][row.bundleId].push_back(
                {row.startItemId, s.label, s.stress, span->first, span->second});
        }
        for (auto& [bundle, segments] : context[level]) {
            std::sort(segments.begin(), segments.end(),
                      [](const auto& a, const auto& b) { return a.start < b.start; });
        }
    }

    TrackSource source(corpus);
    const std::string suffix = library.fit.empty() ? "" : "@" + library.fit;
    const auto& names = fitting::rigParameterNames();
    std::map<schema::RowId, std::unique_ptr<FittedRig>> rigs;
    std::map<schema::RowId, std::unique_ptr<FitContext>> fits;
    std::map<std::string, PhonemeEvaluation> phonemes;
    std::map<schema::RowId, std::string> levelOfBundleWord;
    for (const VisemeHit& h : hits) levelOfBundleWord[h.bundleId] = h.level;

    for (const auto& [word, wordTokens] : tokens) {
        WordEvaluation we;
        we.word = word;
        std::vector<bool> include(hits.size());
        for (std::size_t i = 0; i < hits.size(); ++i) {
            include[i] = !(hits[i].word && *hits[i].word == word);
            if (!include[i]) ++we.hitsLeftOut;
        }
        fitting::VisemeTable table = visemeTableFromLibrary(
            summariseVisemeHits(hits, library.grouping, &include), base, library.grouping);
        // Fallbacks: the phoneme pooled over stress and condition, else the targets table. When
        // the library is split by stress its table no longer scales by stress, so the fallbacks
        // are stored pre-scaled per stress digit ("table:AW1") as the model would scale them.
        const bool byStress = groupsByStress(library.grouping);
        const auto addFallback = [&](const std::string& name, const fitting::Viseme& v) {
            table.phonemes[name] = v;
            if (!byStress) return;
            for (int s = 0; s < 3; ++s) {
                fitting::Viseme scaled = v;
                for (std::size_t p = 0; p < kEvalParameters; ++p)
                    scaled.target[p] =
                        base.rest.target[p] + base.stressScale[static_cast<std::size_t>(s)] *
                                                  (v.target[p] - base.rest.target[p]);
                table.phonemes[name + std::to_string(s)] = scaled;
            }
            fitting::Viseme unmarked = v;
            for (std::size_t p = 0; p < kEvalParameters; ++p)
                unmarked.target[p] =
                    base.rest.target[p] + base.unmarkedStress * (v.target[p] - base.rest.target[p]);
            table.phonemes[name] = unmarked;
        };
        std::set<std::string> pooled;
        for (const VisemeGroup& g : summariseVisemeHits(hits, VisemeGrouping::kPhoneme, &include)) {
            fitting::Viseme v = base.phonemes.count(g.phoneme)
                                    ? base.phonemes.at(g.phoneme)
                                    : fitting::Viseme{base.rest.target, {}};
            for (std::size_t p = 0; p < kEvalParameters; ++p) {
                if (g.midpoint[p].n > 0) v.target[p] = g.midpoint[p].mean;
            }
            addFallback("pooled:" + g.phoneme, v);
            pooled.insert(g.phoneme);
        }
        for (const auto& [phoneme, v] : base.phonemes) addFallback("table:" + phoneme, v);
        const fitting::Coarticulation model(table);

        for (const auto& token : wordTokens) {
            const auto [bundleId, wordItem] = token;
            const std::string& level = levelOfBundleWord[bundleId];
            const std::vector<std::int64_t> ids =
                corpus.hierarchy().descendants(bundleId, wordItem, level);
            const std::set<std::int64_t> inWord(ids.begin(), ids.end());
            const std::vector<ContextSegment>& all = context[level][bundleId];
            const std::string condition = tokenCondition[token];
            std::vector<fitting::PhoneSegment> segments;
            std::vector<std::string>
                ownKeys;  // Per segment: its group key when in the word, else "".
            double wordStart = INFINITY, wordEnd = -INFINITY;
            for (const ContextSegment& c : all) {
                if (!segments.empty() && c.start < segments.back().end - 1e-6) continue;
                const bool held = inWord.count(c.itemId) > 0;
                std::string label;
                if (!isSilence(base, c.phoneme)) {
                    const int stress =
                        held && options.stress == StressChoice::kOpposite && c.stress >= 0
                            ? oppositeStress(c.stress)
                            : c.stress;
                    const std::string key =
                        visemeGroupKey(c.phoneme, stress, condition, library.grouping);
                    const std::string digit = byStress && stress >= 0 ? std::to_string(stress) : "";
                    if (table.phonemes.count(key))
                        label = key;
                    else if (pooled.count(c.phoneme)) {
                        label = "pooled:" + c.phoneme + digit;
                        we.pooledFallbacks += held ? 1 : 0;
                    } else {
                        // The targets table's viseme, or rest when nothing knows this phoneme.
                        if (base.phonemes.count(c.phoneme)) label = "table:" + c.phoneme + digit;
                        we.tableFallbacks += held ? 1 : 0;
                    }
                }
                segments.push_back({label, c.start, c.end, c.stress});
                ownKeys.push_back(
                    held ? visemeGroupKey(c.phoneme, c.stress, condition, library.grouping) : "");
                if (held) {
                    wordStart = std::min(wordStart, c.start);
                    wordEnd = std::max(wordEnd, c.end);
                    ++we.segments;
                }
            }
            if (!(wordEnd > wordStart)) continue;
            ++we.tokens;
            const double conditionScale =
                groupsByCondition(library.grouping) || !base.conditionScale.count(condition)
                    ? 1.0
                    : base.conditionScale.at(condition);
            const std::vector<fitting::RigParameters> targets =
                model.scaledTargets(segments, conditionScale);

            const std::optional<BundleFit> bf = bundleFit(corpus, bundleId, library.fit);
            auto& fc = fits[bf->fit.id];
            if (!fc) {
                fc = std::make_unique<FitContext>();
                auto& rig = rigs[bf->fit.rigId];
                if (!rig) rig = std::make_unique<FittedRig>(loadFittedRig(corpus, bf->fit.rigId));
                fc->rig = rig.get();
                fc->observations =
                    fitObservations(corpus, rig->rig, bf->take.id,
                                    corpus.fits().get(bf->fit.id).settings, bf->fit.id);
                if (out.markers.empty()) {
                    for (std::size_t m : rig->moving)
                        out.markers.push_back(rig->rig.markerNames()[m]);
                }
            }
            const fitting::FaceRig& rig = fc->rig->rig;
            std::vector<std::vector<double>> fitted(kEvalParameters);
            SampledTrack grid;
            for (std::size_t p = 0; p < kEvalParameters; ++p) {
                const SampledTrack& t = source.get(bundleId, "param:" + names[p] + suffix);
                fitted[p] = t.values;
                if (p == 0) grid = t;
            }
            const auto [first, last] = framesWithin(grid, wordStart, wordEnd);
            Eigen::VectorXd predicted, fittedMarkers;
            for (std::int64_t f = first; f <= last; ++f) {
                const auto fi = static_cast<std::size_t>(f);
                fitting::RigParameters kFit{};
                bool complete = true;
                for (std::size_t p = 0; p < kEvalParameters; ++p) {
                    kFit[p] = fitted[p][fi];
                    complete = complete && std::isfinite(kFit[p]);
                }
                if (!complete) continue;
                const double t = grid.time(f);
                const fitting::RigParameters kPred = rig.clamp(model.valueAt(segments, targets, t));
                PredictionError e;
                e.frames = 1;
                for (std::size_t p = 0; p < kEvalParameters; ++p)
                    e.sumSq[p] = (kPred[p] - kFit[p]) * (kPred[p] - kFit[p]);
                if (f < fc->observations.frames) {
                    rig.evaluate(kPred, predicted);
                    rig.evaluate(kFit, fittedMarkers);
                    const double* measured = fc->observations.frame(f);
                    const std::uint8_t* valid = fc->observations.validity(f);
                    for (std::size_t m : fc->rig->moving) {
                        if (!valid[m]) continue;
                        const Eigen::Vector3d at(measured[3 * m], measured[3 * m + 1],
                                                 measured[3 * m + 2]);
                        const auto row = static_cast<Eigen::Index>(3 * m);
                        e.markerSumSq += (predicted.segment<3>(row) - at).squaredNorm();
                        e.fitMarkerSumSq += (fittedMarkers.segment<3>(row) - at).squaredNorm();
                        ++e.markerSamples;
                    }
                }
                we.error.add(e);
                // The frame's phoneme: the held-out segment whose span holds it (the earlier on a
                // boundary).
                for (std::size_t s = 0; s < segments.size(); ++s) {
                    if (ownKeys[s].empty() || t < segments[s].start - 1e-9 ||
                        t > segments[s].end + 1e-9)
                        continue;
                    PhonemeEvaluation& pe = phonemes[ownKeys[s]];
                    pe.key = ownKeys[s];
                    pe.error.add(e);
                    break;
                }
            }
            for (std::size_t s = 0; s < segments.size(); ++s) {
                if (!ownKeys[s].empty()) ++phonemes[ownKeys[s]].segments;
            }
        }
        we.error.finish();
        out.overall.add(we.error);
        out.words.push_back(std::move(we));
    }
    out.overall.finish();
    for (auto& [key, pe] : phonemes) {
        pe.key = key;
        pe.error.finish();
        out.phonemes.push_back(std::move(pe));
    }
    out.compared = fmt::format(
        "Leave one word out by the text of {} items: each word's tokens are predicted from a "
        "library of every other word's hits "
        "of '{}' grouped by {}, {} stress{}, through the Cohen-Massaro model (dominance, rest and "
        "unmeasured scalings from the "
        "viseme targets '{}'), over the bundle's {} sequence. Frames: the fit's frames within the "
        "word's span (first phoneme start "
        "to last phoneme end, emuR's frame rule) where all 19 fitted parameters exist. Parameters: "
        "RMS of predicted minus fitted, "
        "in the parameters' units, per parameter and over all 19. Markers: RMS 3D distance in mm "
        "between the rig's virtual markers "
        "rendered from the prediction and the take's measured markers mapped into the fitted rig's "
        "frame (its calibration), over "
        "the {} markers the rig moves, valid samples only; fit_marker_rms_mm is the same for the "
        "fitted parameters (the floor a "
        "perfect prediction would reach).",
        library.wordLevel, library.query, visemeGroupingName(library.grouping),
        options.stress == StressChoice::kMatching ? "matching" : "opposite",
        options.stress == StressChoice::kMatching
            ? ""
            : " (vowels predicted from the other stress's group)",
        options.targetsName, levels.empty() ? std::string("phoneme") : *levels.begin(),
        out.markers.size());
    return out;
}

}  // namespace prosodb::analysis
