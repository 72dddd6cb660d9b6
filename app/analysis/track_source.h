// app/analysis/track_source.h: a track name of a bundle (stored track, fitted parameter, marker
// coordinate, derived measure) resolved to sampled values over time.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "db/corpus.h"
#include "schema/fit.h"
#include "schema/session.h"

namespace prosodb::analysis {

// Values of one track of one bundle on a regular frame grid. Frame k is at
// startTime + k / frameRate seconds on the bundle's audio clock (a take's offset to its bundle
// already applied). Missing values (unvoiced F0 frames, missing markers, frames a fit could not
// solve) are NaN: they are marked, never filled in.
struct SampledTrack {
    std::string name;            // As asked for, e.g. "fm:1", "param:OPEN_JAW".
    double startTime = 0.0;      // Seconds.
    double frameRate = 100.0;    // Hz, > 0.
    int columns = 1;             // >= 1.
    std::string unit;            // "Hz", "dB", "mm", "" for parameters.
    std::vector<double> values;  // frames × columns, row-major.
    // kStored: the stored version read, 0 for the track as computed or imported, n >= 1 for its
    // n-th hand correction (db/track_editor.h). 0 for the other kinds.
    std::int64_t version = 0;

    std::int64_t frames() const {
        return columns > 0 ? static_cast<std::int64_t>(values.size()) / columns : 0;
    }
    double time(std::int64_t frame) const {
        return startTime + static_cast<double>(frame) / frameRate;
    }
    double at(std::int64_t frame, int column) const {
        return values[static_cast<std::size_t>(frame * columns + column)];
    }
};

// The kinds of track name, parsed from the text (see TrackSource::get).
struct TrackSpec {
    // kStored is a stored track, or else a derived measure of that name.
    enum class Kind { kStored, kParameter, kMarker };
    Kind kind = Kind::kStored;
    std::string name;           // Stored track or measure, parameter or marker name.
    std::optional<int> column;  // kStored: one column (0-based) instead of all.
    int axis = 0;               // kMarker: 0 x, 1 y, 2 z.
    std::string selector;       // After '@': a fit (id or method) or a take (name).
    std::string text;           // The whole name as given.
};

// Parses a track name; kInvalidArgument for an empty name, a marker without :x|:y|:z, an
// unknown parameter name, or an '@' selector that is empty.
TrackSpec parseTrackSpec(const std::string& text);

// The measure names TrackSource knows with their aliases: lip_aperture (aperture), jaw_opening
// (jaw), mouth_width (width), lip_protrusion (protrusion). An unknown name is returned as given.
std::string canonicalMeasureName(const std::string& name);

// Resolves track names for bundles of one corpus, keeping what it read (up to about 160 MB of
// values, then it starts afresh) so that several passes over a result list read each track
// once. Not thread-safe.
class TrackSource {
public:
    explicit TrackSource(db::Corpus& corpus);

    // The track `name` of bundle `bundleId`:
    //  - a stored track by its name ("f0", "intensity", "fm", "fms.bw", "fit:error_mm",
    //    "<take>.lip_aperture"), all its columns; "NAME:K" for column K (0-based) alone, as in
    //    "fm:1" for the second formant; "F1".."F9" and "B1".."B9" for fm:0.. and bw:0.. (when
    //    no track has that very name). A one-column track named f0/F0/pitch (or made by Praat's
    //    pitch algorithms) has its unvoiced frames (0 Hz) marked missing; so have fm and bw (or
    //    tracks of Praat's Burg formants) their absent formants (0 Hz as emuR writes them).
    //    The track's current version is read: its newest hand correction, if it has one.
    //  - "param:NAME[@FIT]": a fitted parameter (OPEN_JAW … INCISIVE_INF) of the latest fit of
    //    any of the bundle's takes, or of fit FIT given by id or by method ("lm", "grid": the
    //    latest fit with that method); frames the solver found no markers for are missing.
    //  - "marker:NAME:x|y|z[@TAKE]": a marker coordinate in mm from the bundle's latest
    //    head-aligned take (else its latest take), or from the take named TAKE; frames where
    //    the marker was not seen are missing.
    //  - a derived measure (lip_aperture, jaw_opening, mouth_width, lip_protrusion, or their
    //    aliases aperture, jaw, width, protrusion; any other name a measure track of that name
    //    stored by `prosodb measure` as "<take>.<name>"), "[@TAKE]" choosing among takes as for
    //    markers.
    // A stored track of exactly the given name always wins over the other readings.
    // kNotFound names the bundle and what it lacks; kInvalidArgument for a bad name or column.
    // The reference is valid until the next call of get.
    const SampledTrack& get(schema::RowId bundleId, const std::string& name);

    // True when any bundle of the corpus could give `name` (used to choose default tracks).
    bool existsInCorpus(const std::string& name);

    // The hand-corrected stored tracks get has read so far, sorted, as "f0 of 0000/msajc003
    // (version 2)": what an output reading them must state.
    std::vector<std::string> correctedTracks() const;

private:
    SampledTrack resolve(schema::RowId bundleId, const TrackSpec& spec);
    SampledTrack storedTrack(schema::RowId bundleId, const TrackSpec& spec, bool& found);
    SampledTrack parameterTrack(schema::RowId bundleId, const TrackSpec& spec);
    SampledTrack markerTrack(schema::RowId bundleId, const TrackSpec& spec);
    SampledTrack measureTrack(schema::RowId bundleId, const TrackSpec& spec);
    std::string bundleName(schema::RowId bundleId);

    db::Corpus& m_corpus;
    std::map<std::pair<schema::RowId, std::string>, SampledTrack> m_cache;
    std::size_t m_cachedValues = 0;
    // The fit read last: its 19 parameters are asked for one after another, and a fit is
    // written once, so its id names its values.
    std::optional<schema::Fit> m_lastFit;
    std::set<std::string> m_corrected;
};

}  // namespace prosodb::analysis
