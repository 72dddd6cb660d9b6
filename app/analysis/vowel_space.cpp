// app/analysis/vowel_space.cpp: vowel tokens from the fm track, their groups and ellipses.
#include "app/analysis/vowel_space.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include <fmt/format.h>

#include "app/analysis/track_extraction.h"
#include "db/session_store.h"
#include "schema/error.h"

namespace prosodb::analysis {

namespace {

constexpr double kVowelNaN = std::numeric_limits<double>::quiet_NaN();

bool formantNormalisation(Normalisation n) {
    return n == Normalisation::kNone || n == Normalisation::kBark || n == Normalisation::kLobanov ||
           n == Normalisation::kNearey;
}

// F1 and F2 of one row, normalised; NaN when missing.
std::pair<double, double> vowelFormants(const SampledTrack& track,
                                        SpeakerNormaliser& normaliser,
                                        schema::RowId bundle,
                                        double start,
                                        double end,
                                        VowelMeasure at) {
    if (at == VowelMeasure::kMid) {
        const double mid = 0.5 * (start + end);
        return {normaliser.apply(bundle, 0, interpolateAt(track, mid, 0)),
                normaliser.apply(bundle, 1, interpolateAt(track, mid, 1))};
    }
    const auto [first, last] = framesWithin(track, start, end);
    double sum[2] = {0, 0};
    int n[2] = {0, 0};
    for (std::int64_t f = first; f <= last; ++f)
        for (int c = 0; c < 2; ++c) {
            const double v = normaliser.apply(bundle, c, track.at(f, c));
            if (std::isfinite(v)) {
                sum[c] += v;
                ++n[c];
            }
        }
    return {n[0] ? sum[0] / n[0] : kVowelNaN, n[1] ? sum[1] / n[1] : kVowelNaN};
}

}  // namespace

std::string vowelGroupLabel(VowelGrouping grouping, const std::string& label) {
    if (grouping == VowelGrouping::kPhoneme && label.size() > 1 &&
        (label.back() == '0' || label.back() == '1' || label.back() == '2'))
        return label.substr(0, label.size() - 1);
    return label;
}

VowelSpace measureVowels(db::Corpus& corpus,
                         TrackSource& source,
                         const db::eql::ResultList& rows,
                         const VowelOptions& options) {
    if (!formantNormalisation(options.normalisation))
        throw schema::Error(schema::ErrorKind::kInvalidArgument, "vowels",
                            fmt::format("normalisation {} is for F0, not formants",
                                        normalisationName(options.normalisation)));
    VowelSpace space;
    space.options = options;
    space.normalisation = options.normalisation;
    space.unit = normalisedUnit(options.normalisation, "Hz");
    SpeakerNormaliser normaliser(corpus, source, options.track, options.normalisation);
    std::map<std::string, std::string> conditionOfSession;
    for (const schema::Session& s : corpus.sessions().sessions())
        conditionOfSession[s.name] = s.condition;
    for (std::size_t i = 0; i < rows.size(); ++i) {
        const db::eql::ResultRow& row = rows[i];
        const auto span = rowSpanSeconds(row);
        if (!span) {
            space.missed.push_back(i);
            continue;
        }
        // Statistics first: they read other bundles' tracks, which would invalidate `track`.
        if (options.normalisation == Normalisation::kLobanov ||
            options.normalisation == Normalisation::kNearey)
            normaliser.statistics(normaliser.speakerOf(row.bundleId));
        const SampledTrack& track = source.get(row.bundleId, options.track);
        if (track.columns < 2)
            throw schema::Error(schema::ErrorKind::kInvalidArgument, "vowels",
                                fmt::format("track {} of bundle {}/{} has {} column, not F1 and F2",
                                            options.track, row.session, row.bundle, track.columns));
        const auto [f1, f2] =
            vowelFormants(track, normaliser, row.bundleId, span->first, span->second, options.at);
        if (!std::isfinite(f1) || !std::isfinite(f2)) {
            space.missed.push_back(i);
            continue;
        }
        VowelToken token{i, {}, f1, f2};
        switch (options.grouping) {
            case VowelGrouping::kPhoneme:
            case VowelGrouping::kPhonemeStress:
                token.group = vowelGroupLabel(options.grouping, row.labels);
                break;
            case VowelGrouping::kCondition:
                token.group = conditionOfSession[row.session];
                break;
            case VowelGrouping::kSpeaker:
                token.group = normaliser.speakerOf(row.bundleId);
                break;
        }
        space.tokens.push_back(std::move(token));
    }
    space.groups = groupStatistics(space.tokens);
    space.correctedTracks = source.correctedTracks();
    return space;
}

std::vector<VowelGroup> groupStatistics(std::span<const VowelToken> tokens) {
    std::map<std::string, std::vector<const VowelToken*>> byGroup;
    for (const VowelToken& t : tokens) byGroup[t.group].push_back(&t);
    std::vector<VowelGroup> out;
    for (const auto& [label, members] : byGroup) {
        VowelGroup g;
        g.label = label;
        g.n = members.size();
        for (const VowelToken* t : members) {
            g.meanF1 += t->f1;
            g.meanF2 += t->f2;
        }
        const double n = static_cast<double>(g.n);
        g.meanF1 /= n;
        g.meanF2 /= n;
        double s11 = 0, s22 = 0, s12 = 0;
        for (const VowelToken* t : members) {
            s11 += (t->f1 - g.meanF1) * (t->f1 - g.meanF1);
            s22 += (t->f2 - g.meanF2) * (t->f2 - g.meanF2);
            s12 += (t->f1 - g.meanF1) * (t->f2 - g.meanF2);
        }
        if (g.n > 1) {
            g.sdF1 = std::sqrt(s11 / (n - 1));
            g.sdF2 = std::sqrt(s22 / (n - 1));
            g.covariance = s12 / (n - 1);
        } else {
            g.sdF1 = g.sdF2 = g.covariance = kVowelNaN;
        }
        out.push_back(std::move(g));
    }
    return out;
}

namespace {

// Eigen-decomposition of the 2×2 covariance [[var F2, cov], [cov, var F1]] scaled by `scale`.
Ellipse covarianceEllipse(const VowelGroup& g, double scale) {
    Ellipse e;
    e.centreF2 = g.meanF2;
    e.centreF1 = g.meanF1;
    if (g.n < 2 || !std::isfinite(g.covariance)) return e;
    const double a = g.sdF2 * g.sdF2, d = g.sdF1 * g.sdF1, b = g.covariance;
    const double mean = 0.5 * (a + d), diff = 0.5 * (a - d);
    const double root = std::sqrt(diff * diff + b * b);
    const double l1 = mean + root, l2 = std::max(0.0, mean - root);
    e.semiAxis1 = std::sqrt(scale * l1);
    e.semiAxis2 = std::sqrt(scale * l2);
    e.angle = 0.5 * std::atan2(2.0 * b, a - d);
    return e;
}

}  // namespace

Ellipse sdEllipse(const VowelGroup& group, double k) {
    return covarianceEllipse(group, k * k);
}

Ellipse confidenceEllipse(const VowelGroup& group) {
    constexpr double kChiSquare2Df95 = 5.991464547107979;
    return covarianceEllipse(group, group.n ? kChiSquare2Df95 / static_cast<double>(group.n) : 0);
}

}  // namespace prosodb::analysis
