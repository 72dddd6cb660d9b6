// app/analysis/track_source.cpp: stored tracks, fits, takes and measure tracks read as sampled
// tracks.
#include "app/analysis/track_source.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "db/fit_store.h"
#include "db/session_store.h"
#include "db/take_store.h"
#include "db/track_store.h"
#include "fitting/rig_definition.h"
#include "fitting/rig_fit.h"
#include "schema/error.h"

namespace prosodb::analysis {

namespace {

using schema::Error;
using schema::ErrorKind;

bool allDigits(const std::string& s) {
    return !s.empty() &&
           std::all_of(s.begin(), s.end(), [](unsigned char c) { return std::isdigit(c) != 0; });
}

std::string lowerCase(std::string s) {
    for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

// emuR's forest (and so an imported ae corpus) writes 0 Hz for a formant a frame lacks, and
// prosodb's own fm/bw tracks NaN: either way no value to average.
bool isFormantTrack(const schema::Track& t) {
    const std::string name = lowerCase(t.name);
    return name == "fm" || name == "bw" || t.algorithm == "praat-burg";
}

// "F1".."F9" and "B1".."B9" as columns of fm and bw: {"fm", 0} for "F1"; nullopt otherwise.
std::optional<std::pair<std::string, int>> formantAlias(const std::string& name) {
    if (name.size() != 2 || (name[0] != 'F' && name[0] != 'B') || name[1] < '1' || name[1] > '9')
        return std::nullopt;
    return std::make_pair(std::string(name[0] == 'F' ? "fm" : "bw"), name[1] - '1');
}

// Splits "BASE@SELECTOR" at its last '@'; an '@' at the end is an error.
std::string takeSelector(std::string& base, const std::string& text) {
    const std::size_t at = base.rfind('@');
    if (at == std::string::npos) return {};
    std::string selector = base.substr(at + 1);
    base.resize(at);
    if (selector.empty() || base.empty())
        throw Error(ErrorKind::kInvalidArgument, fmt::format("track '{}'", text),
                    "expected NAME@SELECTOR with both parts");
    return selector;
}

}  // namespace

std::string canonicalMeasureName(const std::string& name) {
    if (name == "aperture") return "lip_aperture";
    if (name == "jaw") return "jaw_opening";
    if (name == "width") return "mouth_width";
    if (name == "protrusion") return "lip_protrusion";
    return name;
}

TrackSpec parseTrackSpec(const std::string& text) {
    TrackSpec spec;
    spec.text = text;
    const std::string where = fmt::format("track '{}'", text);
    if (text.empty()) throw Error(ErrorKind::kInvalidArgument, "track", "the track name is empty");
    if (text.rfind("param:", 0) == 0) {
        spec.kind = TrackSpec::Kind::kParameter;
        std::string base = text.substr(6);
        spec.selector = takeSelector(base, text);
        if (!fitting::findRigParameter(base)) {
            throw Error(
                ErrorKind::kInvalidArgument, where,
                fmt::format("unknown parameter '{}' (OPEN_JAW, JAW_IN, ... INCISIVE_INF)", base));
        }
        spec.name = base;
        return spec;
    }
    if (text.rfind("marker:", 0) == 0) {
        spec.kind = TrackSpec::Kind::kMarker;
        std::string base = text.substr(7);
        spec.selector = takeSelector(base, text);
        const std::size_t colon = base.rfind(':');
        const std::string axis = colon == std::string::npos ? "" : base.substr(colon + 1);
        if (colon == std::string::npos || colon == 0 ||
            (axis != "x" && axis != "y" && axis != "z")) {
            throw Error(ErrorKind::kInvalidArgument, where,
                        "expected marker:NAME:x, marker:NAME:y or marker:NAME:z");
        }
        spec.axis = axis[0] - 'x';
        spec.name = base.substr(0, colon);
        return spec;
    }
    std::string base = text;
    spec.selector = takeSelector(base, text);
    spec.name = base;
    const std::size_t colon = base.rfind(':');
    if (colon != std::string::npos && colon > 0 && allDigits(base.substr(colon + 1))) {
        const std::string digits = base.substr(colon + 1);
        if (digits.size() > 6)
            throw Error(ErrorKind::kInvalidArgument, where, "column number out of range");
        spec.column = std::stoi(digits);
    }
    return spec;
}

TrackSource::TrackSource(db::Corpus& corpus) : m_corpus(corpus) {}

std::string TrackSource::bundleName(schema::RowId bundleId) {
    const schema::Bundle b = m_corpus.sessions().bundle(bundleId);
    return fmt::format("bundle {}/{}", b.sessionName, b.name);
}

const SampledTrack& TrackSource::get(schema::RowId bundleId, const std::string& name) {
    constexpr std::size_t kBudgetValues = 20'000'000;
    const auto key = std::make_pair(bundleId, name);
    if (const auto it = m_cache.find(key); it != m_cache.end()) return it->second;
    SampledTrack track = resolve(bundleId, parseTrackSpec(name));
    track.name = name;
    if (m_cachedValues + track.values.size() > kBudgetValues) {
        m_cache.clear();
        m_cachedValues = 0;
    }
    m_cachedValues += track.values.size();
    return m_cache.emplace(key, std::move(track)).first->second;
}

SampledTrack TrackSource::resolve(schema::RowId bundleId, const TrackSpec& spec) {
    switch (spec.kind) {
        case TrackSpec::Kind::kParameter:
            return parameterTrack(bundleId, spec);
        case TrackSpec::Kind::kMarker:
            return markerTrack(bundleId, spec);
        case TrackSpec::Kind::kStored:
            break;
    }
    bool found = false;
    SampledTrack stored = storedTrack(bundleId, spec, found);
    if (found) return stored;
    return measureTrack(bundleId, spec);
}

SampledTrack TrackSource::storedTrack(schema::RowId bundleId, const TrackSpec& spec, bool& found) {
    found = false;
    std::optional<int> column;
    std::optional<schema::Track> track;
    if (spec.selector.empty()) track = m_corpus.tracks().find(bundleId, spec.text);
    if (!track && spec.column && spec.selector.empty()) {
        track = m_corpus.tracks().find(bundleId, spec.name.substr(0, spec.name.rfind(':')));
        column = spec.column;
    }
    if (!track && spec.selector.empty()) {
        if (const auto alias = formantAlias(spec.text)) {
            track = m_corpus.tracks().find(bundleId, alias->first);
            column = alias->second;
        }
    }
    if (!track) return {};
    found = true;
    if (column && *column >= track->columns) {
        throw Error(ErrorKind::kInvalidArgument,
                    fmt::format("{}, track {}", bundleName(bundleId), track->name),
                    fmt::format("has {} column(s) (0 to {}), not column {}", track->columns,
                                track->columns - 1, *column));
    }
    SampledTrack out;
    out.version = track->version;
    if (track->version > 0) {
        const schema::Bundle b = m_corpus.sessions().bundle(bundleId);
        m_corrected.insert(fmt::format("{} of {}/{} (version {})", track->name, b.sessionName,
                                       b.name, track->version));
    }
    out.startTime = track->startTime;
    out.frameRate = track->frameRate;
    out.unit = track->unit;
    const std::int64_t frames = track->frames();
    if (column) {
        out.columns = 1;
        out.values.resize(static_cast<std::size_t>(frames));
        for (std::int64_t f = 0; f < frames; ++f) {
            out.values[static_cast<std::size_t>(f)] =
                track->values[static_cast<std::size_t>(f * track->columns + *column)];
        }
    } else {
        out.columns = track->columns;
        out.values = std::move(track->values);
    }
    // Praat and wrassp write 0 Hz for an unvoiced frame; it is no pitch, so it must not be
    // averaged.
    if (schema::isPitchTrack(*track) || isFormantTrack(*track)) {
        for (double& v : out.values) {
            if (v <= 0) v = std::numeric_limits<double>::quiet_NaN();
        }
    }
    return out;
}

std::vector<std::string> TrackSource::correctedTracks() const {
    return {m_corrected.begin(), m_corrected.end()};
}

SampledTrack TrackSource::parameterTrack(schema::RowId bundleId, const TrackSpec& spec) {
    const int parameter = *fitting::findRigParameter(spec.name);
    std::optional<db::FitSummary> chosen;
    std::optional<db::TakeSummary> chosenTake;
    const bool byId = allDigits(spec.selector) && spec.selector.size() < 18;
    for (const db::TakeSummary& take : m_corpus.takes().list(bundleId)) {
        for (const db::FitSummary& fit : m_corpus.fits().list(take.id)) {
            if (byId && fit.id != std::stoll(spec.selector)) continue;
            if (!byId && !spec.selector.empty() && fit.method != spec.selector) continue;
            if (!chosen || fit.id > chosen->id) {
                chosen = fit;
                chosenTake = take;
            }
        }
    }
    if (!chosen) {
        const std::string what = spec.selector.empty()
                                     ? "no fitted take"
                                     : fmt::format("no fit '{}' of its takes", spec.selector);
        throw Error(ErrorKind::kNotFound, bundleName(bundleId),
                    fmt::format("has {} for track {} (run prosodb fit first)", what, spec.text));
    }
    if (!m_lastFit || m_lastFit->id != chosen->id) m_lastFit = m_corpus.fits().get(chosen->id);
    const schema::Fit& fit = *m_lastFit;
    if (parameter >= fit.parameters) {
        throw Error(ErrorKind::kCorrupt, fmt::format("fit {}", fit.id),
                    fmt::format("has {} parameters, not {}", fit.parameters, spec.name));
    }
    SampledTrack out;
    out.startTime = chosenTake->audioOffset;
    out.frameRate = chosenTake->frameRate;
    out.values.resize(static_cast<std::size_t>(fit.frames));
    for (std::int64_t f = 0; f < fit.frames; ++f) {
        const auto i = static_cast<std::size_t>(f);
        const bool solved =
            i >= fit.outcomes.size() ||
            fit.outcomes[i] != static_cast<std::uint8_t>(fitting::FitOutcome::kNoMarkers);
        out.values[i] = solved ? fit.values[i * static_cast<std::size_t>(fit.parameters) +
                                            static_cast<std::size_t>(parameter)]
                               : std::numeric_limits<double>::quiet_NaN();
    }
    return out;
}

namespace {

// The take a marker or measure comes from: the one named `selector`, else the newest
// head-aligned take (head motion removed), else the newest take.
std::optional<db::TakeSummary> preferredTake(const std::vector<db::TakeSummary>& takes,
                                             const std::string& selector) {
    std::optional<db::TakeSummary> best;
    for (const db::TakeSummary& t : takes) {
        if (!selector.empty()) {
            if (t.name == selector) return t;
            continue;
        }
        const bool aligned = t.derivation.rfind("head-aligned", 0) == 0;
        const bool bestAligned = best && best->derivation.rfind("head-aligned", 0) == 0;
        if (!best || (aligned && !bestAligned) || (aligned == bestAligned && t.id > best->id))
            best = t;
    }
    return best;
}

}  // namespace

SampledTrack TrackSource::markerTrack(schema::RowId bundleId, const TrackSpec& spec) {
    const std::optional<db::TakeSummary> summary =
        preferredTake(m_corpus.takes().list(bundleId), spec.selector);
    if (!summary) {
        throw Error(
            ErrorKind::kNotFound, bundleName(bundleId),
            spec.selector.empty()
                ? fmt::format("has no motion-capture take for track {}", spec.text)
                : fmt::format("has no take named {} for track {}", spec.selector, spec.text));
    }
    const schema::MocapTake take = m_corpus.takes().get(summary->id);
    const auto it = std::find(take.markerNames.begin(), take.markerNames.end(), spec.name);
    if (it == take.markerNames.end()) {
        throw Error(ErrorKind::kNotFound,
                    fmt::format("{}, take {}", bundleName(bundleId), take.name),
                    fmt::format("has no marker {} for track {}", spec.name, spec.text));
    }
    const auto marker = static_cast<std::size_t>(it - take.markerNames.begin());
    const std::size_t markers = take.markerCount();
    SampledTrack out;
    out.startTime = take.audioOffset;
    out.frameRate = take.frameRate;
    out.unit = "mm";
    out.values.resize(static_cast<std::size_t>(take.frames));
    for (std::size_t f = 0; f < out.values.size(); ++f) {
        const std::size_t sample = f * markers + marker;
        out.values[f] = take.valid[sample]
                            ? static_cast<double>(
                                  take.positions[sample * 3 + static_cast<std::size_t>(spec.axis)])
                            : std::numeric_limits<double>::quiet_NaN();
    }
    return out;
}

SampledTrack TrackSource::measureTrack(schema::RowId bundleId, const TrackSpec& spec) {
    // Measures are the tracks app/pipeline/take_measures stored as "<take>.<measure>"; the
    // distances themselves are computed there (fitting::computeMeasure), not again here.
    const std::string measure = canonicalMeasureName(spec.name);
    const std::vector<db::TakeSummary> takes = m_corpus.takes().list(bundleId);
    const std::string suffix = "." + measure;
    std::vector<db::TakeSummary> withMeasure;
    const std::vector<db::TrackSummary> stored = m_corpus.tracks().list(bundleId);
    for (const db::TakeSummary& take : takes) {
        for (const db::TrackSummary& t : stored) {
            if (t.name == take.name + suffix) withMeasure.push_back(take);
        }
    }
    const std::optional<db::TakeSummary> take = preferredTake(withMeasure, spec.selector);
    if (!take) {
        std::string names;
        for (const db::TrackSummary& t : stored) names += (names.empty() ? "" : ", ") + t.name;
        throw Error(
            ErrorKind::kNotFound, bundleName(bundleId),
            fmt::format(
                "has no track {}{} (its tracks: {}; fitted parameters are param:NAME, markers "
                "marker:NAME:x|y|z, measures are stored by prosodb measure)",
                spec.text, spec.selector.empty() ? "" : " from take " + spec.selector,
                names.empty() ? "none" : names));
    }
    TrackSpec exact;
    exact.text = take->name + suffix;
    exact.name = exact.text;
    bool found = false;
    return storedTrack(bundleId, exact, found);
}

bool TrackSource::existsInCorpus(const std::string& name) {
    const TrackSpec spec = parseTrackSpec(name);
    switch (spec.kind) {
        case TrackSpec::Kind::kParameter:
            return !m_corpus.fits().list().empty();
        case TrackSpec::Kind::kMarker:
            return !m_corpus.takes().list().empty();
        case TrackSpec::Kind::kStored:
            break;
    }
    const std::string base = spec.column ? spec.name.substr(0, spec.name.rfind(':')) : spec.name;
    const std::string suffix = "." + canonicalMeasureName(spec.name);
    const auto alias = formantAlias(spec.text);
    for (const db::TrackSummary& t : m_corpus.tracks().list()) {
        if (t.name == spec.text || t.name == base) return true;
        if (alias && t.name == alias->first) return true;
        if (t.name.size() > suffix.size() &&
            t.name.compare(t.name.size() - suffix.size(), suffix.size(), suffix) == 0)
            return true;
    }
    return false;
}

}  // namespace prosodb::analysis
