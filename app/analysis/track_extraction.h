// app/analysis/track_extraction.h: the frames of a track for each row of an EQL result (emuR's
// get_trackdata), at a cut point, or at time-normalised points.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "app/analysis/track_source.h"
#include "db/eql/result.h"

namespace prosodb::analysis {

// What to take from each row's segment [start, end] (times as the result gives them, ms).
struct ExtractionOptions {
    // Set: one frame nearest to start + cut × (end − start), 0..1 (emuR's cut).
    std::optional<double> cut;
    // With cut (or for EVENT rows): this many frames around the cut frame, >= 1; odd counts
    // are centred on it, even ones have one frame more after it (emuR's npoints).
    int npoints = 1;
    // Set: this many points, >= 2, linearly spaced over [start − context, end + context] and
    // linearly interpolated between the two frames around each (see extractTrack).
    std::optional<int> normalise;
    // Seconds, >= 0: widens the segment on both sides (frames and normalise, not cut).
    double contextSeconds = 0.0;
};

// Frames of all rows, in row order; frames of one row are contiguous, in time order. Columns
// follow emuR's emuRtrackdata: times_orig (ms), times_rel (ms since the row's first frame),
// times_norm (times_rel / the row's last times_rel; NaN for a single frame), T1..Tn.
struct TrackData {
    std::string track;
    std::string unit;
    int columns = 1;
    std::vector<std::size_t> row;   // 0-based index into the result list (emuR's sl_rowIdx − 1).
    std::vector<double> timesOrig;  // ms on the bundle's audio clock.
    std::vector<double> timesRel;   // ms.
    std::vector<double> timesNorm;
    std::vector<double> values;  // frames × columns; NaN = missing.
    // Rows that gave no frame: NA rows and rows without times, and segments shorter than the
    // track's frame step with no frame inside them (emuR stops with an error there).
    std::vector<std::size_t> emptyRows;

    std::size_t frames() const { return row.size(); }
    double at(std::size_t frame, int column) const {
        return values[frame * static_cast<std::size_t>(columns) + static_cast<std::size_t>(column)];
    }
};

// Extracts `trackName` (any name TrackSource::get accepts) for each row of `rows`:
//  - frames (no cut, no normalise): emuR's rule, the frames k whose time t_k satisfies
//    start − context ≤ t_k ≤ end + context (times in ms, inclusive at both ends, a frame within
//    1e-6 ms of a boundary counting as on it); an EVENT row takes the frame nearest its time.
//  - cut: among the frames with start ≤ t_k ≤ end, the one nearest the cut time (the earlier on
//    a tie), then npoints frames around it; frames before the track's first or after its last
//    frame are kept, with missing values, so every row has npoints frames.
//  - normalise N: points t_i = s + i (e − s) / (N − 1), i = 0..N−1, s = start − context,
//    e = end + context; each value is the linear interpolation between the frames k and k + 1
//    with t_k ≤ t_i ≤ t_{k+1} (the frame itself when t_i is on one), missing when either is
//    missing or t_i lies outside the track; times_norm is i / (N − 1).
// kInvalidArgument for a cut outside 0..1, npoints < 1, N < 2, a negative context, cut with
// normalise, npoints > 1 without cut on a SEGMENT row, or normalise on an EVENT row; errors
// of TrackSource::get (a bundle without the track) propagate naming the bundle.
TrackData extractTrack(TrackSource& source,
                       const db::eql::ResultList& rows,
                       const std::string& trackName,
                       const ExtractionOptions& options = {});

// The segment of a row in seconds (start, end); an EVENT has start == end. nullopt for NA
// rows and rows without times.
std::optional<std::pair<double, double>> rowSpanSeconds(const db::eql::ResultRow& row);

// First and last frame (inclusive) with from ≤ t_k ≤ to (seconds, emuR's rule with the same
// tolerance as extractTrack); first > last when none.
std::pair<std::int64_t, std::int64_t> framesWithin(const SampledTrack& track,
                                                   double from,
                                                   double to);

// Column `column` of the track at time t (seconds) by linear interpolation, as normalise does;
// NaN when missing.
double interpolateAt(const SampledTrack& track, double t, int column);

}  // namespace prosodb::analysis
