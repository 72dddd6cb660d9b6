// app/analysis/group_comparison.cpp: queries, normalised curves and per-hit measures, summarised
// and tested group against group.
#include "app/analysis/group_comparison.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <optional>

#include <fmt/format.h>

#include "app/analysis/track_extraction.h"
#include "app/analysis/track_source.h"
#include "db/corpus.h"
#include "fitting/rig_definition.h"
#include "schema/error.h"

namespace prosodb::analysis {

namespace {

using schema::Error;
using schema::ErrorKind;

enum class Stat { kDuration, kMean, kPeak, kMin, kMid, kExtreme };

struct MeasureSpec {
    std::string name;
    std::string track;
    Stat stat = Stat::kDuration;
};

MeasureSpec parseMeasure(const std::string& text) {
    MeasureSpec m;
    m.name = text;
    if (text == "duration") return m;
    const std::size_t colon = text.rfind(':');
    const std::string stat = colon == std::string::npos ? "" : text.substr(colon + 1);
    if (stat == "mean")
        m.stat = Stat::kMean;
    else if (stat == "peak" || stat == "max")
        m.stat = Stat::kPeak;
    else if (stat == "min")
        m.stat = Stat::kMin;
    else if (stat == "mid")
        m.stat = Stat::kMid;
    else if (stat == "extreme")
        m.stat = Stat::kExtreme;
    else {
        throw Error(
            ErrorKind::kInvalidArgument, fmt::format("measure '{}'", text),
            "expected duration or TRACK:STAT with STAT one of mean, peak, min, mid, extreme "
            "(e.g. f0:mean, param:OPEN_JAW:mid)");
    }
    m.track = text.substr(0, colon);
    if (m.track.empty())
        throw Error(ErrorKind::kInvalidArgument, fmt::format("measure '{}'", text),
                    "names no track");
    return m;
}

// The measure of one hit, NaN when it has none (no frame inside, all frames missing).
double hitMeasure(const SampledTrack& track, Stat stat, double start, double end) {
    if (stat == Stat::kMid) return interpolateAt(track, (start + end) / 2, 0);
    const auto [first, last] = framesWithin(track, start, end);
    double result = std::numeric_limits<double>::quiet_NaN(), sum = 0.0;
    std::size_t n = 0;
    for (std::int64_t k = first; k <= last; ++k) {
        const double v = track.at(k, 0);
        if (std::isnan(v)) continue;
        ++n;
        sum += v;
        switch (stat) {
            case Stat::kPeak:
                result = n == 1 ? v : std::max(result, v);
                break;
            case Stat::kMin:
                result = n == 1 ? v : std::min(result, v);
                break;
            case Stat::kExtreme:
                result = n == 1 || std::fabs(v) > std::fabs(result) ? v : result;
                break;
            case Stat::kMean:
            case Stat::kMid:
            case Stat::kDuration:
                break;
        }
    }
    if (stat == Stat::kMean)
        return n ? sum / static_cast<double>(n) : std::numeric_limits<double>::quiet_NaN();
    return result;
}

std::vector<PairComparison> pairsOf(const std::vector<fitting::SampleSummary>& groups) {
    std::vector<PairComparison> pairs;
    for (std::size_t a = 0; a < groups.size(); ++a) {
        for (std::size_t b = a + 1; b < groups.size(); ++b) {
            pairs.push_back({a, b, fitting::welchTest(groups[a], groups[b]),
                             fitting::cohensD(groups[a], groups[b])});
        }
    }
    return pairs;
}

std::vector<std::string> defaultMeasures(TrackSource& source) {
    std::vector<std::string> out{"duration"};
    for (const char* track : {"f0", "intensity"}) {
        if (!source.existsInCorpus(track)) continue;
        out.push_back(std::string(track) + ":mean");
        out.push_back(std::string(track) + ":peak");
    }
    if (source.existsInCorpus("param:OPEN_JAW")) {
        for (const std::string& p : fitting::rigParameterNames()) {
            out.push_back("param:" + p + ":mid");
            out.push_back("param:" + p + ":extreme");
        }
    }
    for (const char* measure : {"jaw_opening", "lip_aperture"}) {
        if (source.existsInCorpus(measure)) out.push_back(std::string(measure) + ":peak");
    }
    return out;
}

}  // namespace

Comparison compareGroups(const std::filesystem::path& corpusFile,
                         const std::vector<ComparisonGroup>& groups,
                         const ComparisonOptions& options) {
    if (groups.size() < 2)
        throw Error(ErrorKind::kInvalidArgument, "compare",
                    fmt::format("needs at least 2 queries, got {}", groups.size()));
    if (options.points < 2 || options.points > 100000)
        throw Error(ErrorKind::kInvalidArgument, "--points",
                    fmt::format("{} is not within 2..100000", options.points));
    if (!(options.contextSeconds >= 0.0) || !std::isfinite(options.contextSeconds))
        throw Error(ErrorKind::kInvalidArgument, "--context",
                    fmt::format("{} s is not a length >= 0", options.contextSeconds));
    std::vector<MeasureSpec> asked;
    for (const std::string& m : options.measures) asked.push_back(parseMeasure(m));

    db::eql::QueryEngine engine(corpusFile);
    db::Corpus corpus = db::Corpus::open(corpusFile, db::OpenMode::kReadOnly);
    TrackSource source(corpus);

    Comparison out;
    out.points = options.points;
    out.contextSeconds = options.contextSeconds;
    out.speakerNormalisation = options.speakerNormalisation;
    // One normaliser per track name, each keeping its speakers' statistics.
    std::map<std::string, SpeakerNormaliser> normalisers;
    auto normaliserOf = [&](const std::string& track) -> SpeakerNormaliser& {
        return normalisers.try_emplace(track, corpus, source, track, options.speakerNormalisation)
            .first->second;
    };
    std::vector<db::eql::ResultList> hits;
    for (const ComparisonGroup& g : groups) {
        GroupSummary summary;
        summary.label = g.label.empty() ? g.eql : g.label;
        summary.eql = g.eql;
        try {
            hits.push_back(engine.query(g.eql, options.query));
            keepSpeakersWhere(corpus, options.speakerWhere, hits.back());
        } catch (const Error& e) {
            throw e.within(fmt::format("group '{}'", summary.label));
        }
        std::vector<double> durations;
        for (const db::eql::ResultRow& row : hits.back()) {
            const auto span = rowSpanSeconds(row);
            if (!span) continue;
            ++summary.n;
            durations.push_back(row.type == "EVENT" ? std::numeric_limits<double>::quiet_NaN()
                                                    : (span->second - span->first) * 1000.0);
        }
        summary.durationMs = fitting::summarise(durations);
        out.groups.push_back(std::move(summary));
    }

    // Curves: every group's hits at N normalised points; a multi-column track is a curve per
    // column.
    std::vector<std::string> tracks = options.tracks;
    if (tracks.empty()) {
        for (const char* t : {"f0", "intensity"}) {
            if (source.existsInCorpus(t)) tracks.emplace_back(t);
        }
    }
    ExtractionOptions extraction;
    extraction.normalise = options.points;
    extraction.contextSeconds = options.contextSeconds;
    for (const std::string& name : tracks) {
        std::vector<TrackData> data;
        for (const db::eql::ResultList& rows : hits) {
            data.push_back(extractTrack(source, rows, name, extraction));
            if (options.speakerNormalisation != Normalisation::kNone)
                normaliserOf(name).apply(data.back(), rows);
        }
        int columns = 1;
        for (const TrackData& d : data) {
            if (d.frames() > 0) columns = d.columns;
        }
        const auto n = static_cast<std::size_t>(options.points);
        for (int c = 0; c < columns; ++c) {
            CurveBand band;
            band.track = columns > 1 ? fmt::format("{}:{}", name, c) : name;
            for (const TrackData& d : data) {
                if (d.frames() > 0) band.unit = d.unit;
            }
            for (std::size_t p = 0; p < n; ++p)
                band.x.push_back(static_cast<double>(p) / static_cast<double>(n - 1));
            for (const TrackData& d : data) {
                std::vector<std::vector<double>> atPoint(n);
                for (std::size_t f = 0; f < d.frames(); ++f) atPoint[f % n].push_back(d.at(f, c));
                std::vector<fitting::SampleSummary> summaries;
                for (const auto& values : atPoint) summaries.push_back(fitting::summarise(values));
                band.groups.push_back(std::move(summaries));
            }
            out.curves.push_back(std::move(band));
        }
    }

    // Measures: the asked ones strictly (a bundle without the track is an error), the default
    // ones where they exist (a hit whose bundle lacks the track has no value).
    const bool strict = !asked.empty();
    if (!strict) {
        for (const std::string& m : defaultMeasures(source)) asked.push_back(parseMeasure(m));
    }
    for (const MeasureSpec& m : asked) {
        MeasureComparison mc;
        mc.name = m.name;
        mc.unit = m.stat == Stat::kDuration ? "ms" : "";
        for (std::size_t g = 0; g < hits.size(); ++g) {
            std::vector<double> values;
            if (m.stat == Stat::kDuration) {
                for (const db::eql::ResultRow& row : hits[g]) {
                    const auto span = rowSpanSeconds(row);
                    if (span && row.type != "EVENT")
                        values.push_back((span->second - span->first) * 1000.0);
                }
            } else {
                for (const db::eql::ResultRow& row : hits[g]) {
                    const auto span = rowSpanSeconds(row);
                    if (!span) continue;
                    const SampledTrack* track = nullptr;
                    try {
                        track = &source.get(row.bundleId, m.track);
                    } catch (const Error& e) {
                        if (strict || e.kind() != ErrorKind::kNotFound)
                            throw e.within(fmt::format("measure {}", m.name));
                        continue;
                    }
                    if (track->columns != 1) {
                        throw Error(ErrorKind::kInvalidArgument, fmt::format("measure {}", m.name),
                                    fmt::format("track {} has {} columns: name one, e.g. {}:1:{}",
                                                m.track, track->columns, m.track,
                                                m.name.substr(m.name.rfind(':') + 1)));
                    }
                    mc.unit = normalisedUnit(options.speakerNormalisation, track->unit);
                    const double value = hitMeasure(*track, m.stat, span->first, span->second);
                    // After the measure: normalising may read other bundles' tracks.
                    values.push_back(options.speakerNormalisation == Normalisation::kNone
                                         ? value
                                         : normaliserOf(m.track).apply(row.bundleId, 0, value));
                }
            }
            mc.groups.push_back(fitting::summarise(values));
        }
        mc.pairs = pairsOf(mc.groups);
        out.measures.push_back(std::move(mc));
    }
    out.correctedTracks = source.correctedTracks();
    return out;
}

}  // namespace prosodb::analysis
