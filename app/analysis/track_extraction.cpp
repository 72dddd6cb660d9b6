// app/analysis/track_extraction.cpp: emuR's frame selection, cut and npoints, and time
// normalisation.
#include "app/analysis/track_extraction.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "schema/error.h"

namespace prosodb::analysis {

namespace {

using schema::Error;
using schema::ErrorKind;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// 1e-6 ms in frame units is far below any frame step yet absorbs the rounding of
// (sample ± 0.5) / rate against start + k / frameRate.
constexpr double kToleranceSeconds = 1e-9;

void validate(const ExtractionOptions& o) {
    if (o.cut && !(*o.cut >= 0.0 && *o.cut <= 1.0))
        throw Error(ErrorKind::kInvalidArgument, "--cut",
                    fmt::format("{} is not within 0..1", *o.cut));
    if (o.npoints < 1)
        throw Error(ErrorKind::kInvalidArgument, "--npoints",
                    fmt::format("{} is not >= 1", o.npoints));
    if (o.normalise && *o.normalise < 2)
        throw Error(ErrorKind::kInvalidArgument, "--normalise",
                    fmt::format("{} points: need at least 2 (use --cut for one)", *o.normalise));
    if (o.normalise && *o.normalise > 100000)
        throw Error(ErrorKind::kInvalidArgument, "--normalise",
                    fmt::format("{} points is more than 100000", *o.normalise));
    if (o.npoints > 100000)
        throw Error(ErrorKind::kInvalidArgument, "--npoints",
                    fmt::format("{} is more than 100000", o.npoints));
    if (!(o.contextSeconds >= 0.0) || !std::isfinite(o.contextSeconds))
        throw Error(ErrorKind::kInvalidArgument, "--context",
                    fmt::format("{} s is not a length >= 0", o.contextSeconds));
    if (o.cut && o.normalise)
        throw Error(ErrorKind::kInvalidArgument, "--cut", "cannot be combined with --normalise");
    if (o.cut && o.contextSeconds > 0)
        throw Error(ErrorKind::kInvalidArgument, "--context", "has no meaning with --cut");
}

// The frame nearest t among [first, last] (the earlier one on a tie, as R's which.min).
std::int64_t nearestFrame(const SampledTrack& track,
                          double t,
                          std::int64_t first,
                          std::int64_t last) {
    const double exact = (t - track.startTime) * track.frameRate;
    auto k = static_cast<std::int64_t>(std::floor(exact));
    k = std::clamp(k, first, last);
    if (k < last && std::fabs(track.time(k + 1) - t) < std::fabs(track.time(k) - t)) ++k;
    return k;
}

struct Appender {
    TrackData& out;
    const SampledTrack& track;

    void frame(std::size_t row, std::int64_t k) {
        out.row.push_back(row);
        // In ms as emuR steps them (start + k × step), which keeps 2.5 + 207 × 5 = 1037.5 exact.
        out.timesOrig.push_back(track.startTime * 1000.0 +
                                static_cast<double>(k) * (1000.0 / track.frameRate));
        const bool inside = k >= 0 && k < track.frames();
        for (int c = 0; c < track.columns; ++c)
            out.values.push_back(inside ? track.at(k, c) : kNaN);
    }
    void point(std::size_t row, double t, std::vector<double>& scratch) {
        out.row.push_back(row);
        out.timesOrig.push_back(t * 1000.0);
        for (int c = 0; c < track.columns; ++c)
            scratch[static_cast<std::size_t>(c)] = interpolateAt(track, t, c);
        out.values.insert(out.values.end(), scratch.begin(), scratch.end());
    }
};

// emuR: times_rel from the row's first frame, times_norm = times_rel / its maximum.
void relativeTimes(TrackData& out, std::size_t from) {
    const std::size_t to = out.timesOrig.size();
    if (from == to) return;
    const double first = out.timesOrig[from];
    const double span = out.timesOrig[to - 1] - first;
    for (std::size_t i = from; i < to; ++i) {
        const double rel = out.timesOrig[i] - first;
        out.timesRel.push_back(rel);
        out.timesNorm.push_back(span > 0 ? rel / span : kNaN);
    }
}

}  // namespace

std::optional<std::pair<double, double>> rowSpanSeconds(const db::eql::ResultRow& row) {
    if (row.missing || !row.startMs) return std::nullopt;
    if (row.type == "EVENT") return std::make_pair(*row.startMs / 1000.0, *row.startMs / 1000.0);
    if (!row.endMs) return std::nullopt;
    return std::make_pair(*row.startMs / 1000.0, *row.endMs / 1000.0);
}

std::pair<std::int64_t, std::int64_t> framesWithin(const SampledTrack& track,
                                                   double from,
                                                   double to) {
    const std::int64_t frames = track.frames();
    if (frames == 0 || to < from) return {0, -1};
    const double a = std::ceil((from - kToleranceSeconds - track.startTime) * track.frameRate);
    const double b = std::floor((to + kToleranceSeconds - track.startTime) * track.frameRate);
    // Clamp in double first: a segment far outside the track must not overflow the cast.
    const auto first = static_cast<std::int64_t>(std::clamp(a, 0.0, static_cast<double>(frames)));
    const auto last =
        static_cast<std::int64_t>(std::clamp(b, -1.0, static_cast<double>(frames - 1)));
    return {first, last};
}

double interpolateAt(const SampledTrack& track, double t, int column) {
    const std::int64_t frames = track.frames();
    if (frames == 0) return kNaN;
    const double exact = (t - track.startTime) * track.frameRate;
    const double nearest = std::round(exact);
    if (std::fabs(exact - nearest) <= kToleranceSeconds * track.frameRate) {
        if (nearest < 0 || nearest > static_cast<double>(frames - 1)) return kNaN;
        return track.at(static_cast<std::int64_t>(nearest), column);
    }
    if (exact < 0 || exact > static_cast<double>(frames - 1)) return kNaN;
    const auto k = static_cast<std::int64_t>(std::floor(exact));
    const double a = track.at(k, column), b = track.at(k + 1, column);
    if (std::isnan(a) || std::isnan(b)) return kNaN;
    const double w = exact - static_cast<double>(k);
    return a + (b - a) * w;
}

TrackData extractTrack(TrackSource& source,
                       const db::eql::ResultList& rows,
                       const std::string& trackName,
                       const ExtractionOptions& options) {
    validate(options);
    TrackData out;
    out.track = trackName;
    bool described = false;
    std::vector<double> scratch;
    for (std::size_t i = 0; i < rows.size(); ++i) {
        const db::eql::ResultRow& row = rows[i];
        const auto span = rowSpanSeconds(row);
        if (!span) {
            out.emptyRows.push_back(i);
            continue;
        }
        const bool event = row.type == "EVENT";
        const std::string where =
            fmt::format("row {} ({} {}/{})", i + 1, row.labels, row.session, row.bundle);
        if (event && options.normalise)
            throw Error(ErrorKind::kInvalidArgument, where,
                        "is an EVENT: time normalisation needs segments");
        if (!event && !options.cut && !options.normalise && options.npoints > 1)
            throw Error(ErrorKind::kInvalidArgument, where,
                        "--npoints needs --cut for segments (emuR's rule)");
        const SampledTrack& track = source.get(row.bundleId, trackName);
        if (!described) {
            out.unit = track.unit;
            out.columns = track.columns;
            scratch.assign(static_cast<std::size_t>(track.columns), 0.0);
            described = true;
        } else if (track.columns != out.columns) {
            throw Error(ErrorKind::kInvalidArgument, where,
                        fmt::format("track {} has {} columns here but {} in earlier rows",
                                    trackName, track.columns, out.columns));
        }
        Appender add{out, track};
        const std::size_t before = out.row.size();
        const auto [start, end] = *span;
        if (options.normalise) {
            const int n = *options.normalise;
            const double s = start - options.contextSeconds, e = end + options.contextSeconds;
            for (int p = 0; p < n; ++p) {
                add.point(i, s + (e - s) * p / (n - 1), scratch);
                out.timesRel.push_back(out.timesOrig.back() - s * 1000.0);
                out.timesNorm.push_back(static_cast<double>(p) / (n - 1));
            }
            continue;
        }
        std::int64_t centre = 0;
        if (event) {
            // emuR looks at the last frame before the event and the first at or after it.
            if (track.frames() == 0) {
                out.emptyRows.push_back(i);
                continue;
            }
            centre = nearestFrame(track, start, 0, track.frames() - 1);
        } else {
            const double c = options.cut ? 0.0 : options.contextSeconds;
            const auto [first, last] = framesWithin(track, start - c, end + c);
            if (first > last) {
                out.emptyRows.push_back(i);
                continue;
            }
            if (!options.cut) {
                for (std::int64_t k = first; k <= last; ++k) add.frame(i, k);
                relativeTimes(out, before);
                continue;
            }
            centre = nearestFrame(track, start + (end - start) * *options.cut, first, last);
        }
        const int half = (options.npoints - 1) / 2;
        for (std::int64_t k = centre - half; k <= centre + (options.npoints - 1 - half); ++k)
            add.frame(i, k);
        relativeTimes(out, before);
    }
    return out;
}

}  // namespace prosodb::analysis
