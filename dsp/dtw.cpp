// dsp/dtw.cpp: symmetric DTW with a band, two rows of costs and a byte of back-pointer per cell.
#include "dsp/dtw.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include <fmt/format.h>

#include "schema/error.h"

namespace prosodb::dsp {

using schema::Error;
using schema::ErrorKind;

namespace {

enum : std::uint8_t { kDtwNone = 0, kDtwDiagonal = 1, kDtwReference = 2, kDtwQuery = 3 };

float localDistance(std::span<const float> a, std::span<const float> b, int first) {
    float sum = 0.0f;
    for (std::size_t k = static_cast<std::size_t>(first); k < a.size(); ++k) {
        const float d = a[k] - b[k];
        sum += d * d;
    }
    return std::sqrt(sum);
}

void validateDtw(const FeatureMatrix& reference,
                 const FeatureMatrix& query,
                 const DtwSettings& settings) {
    const char* where = "dtw";
    if (reference.frames <= 0 || query.frames <= 0)
        throw Error(ErrorKind::kInvalidArgument, where, "a feature sequence is empty");
    if (reference.dims != query.dims) {
        throw Error(
            ErrorKind::kInvalidArgument, where,
            fmt::format("the sequences have {} and {} dimensions", reference.dims, query.dims));
    }
    if (settings.firstDim < 0 || settings.firstDim >= reference.dims) {
        throw Error(ErrorKind::kInvalidArgument, where,
                    fmt::format("first dimension {} is outside [0, {})", settings.firstDim,
                                reference.dims));
    }
    if (!(settings.band > 0.0 && settings.band <= 1.0))
        throw Error(ErrorKind::kInvalidArgument, where,
                    fmt::format("band {} is outside (0, 1]", settings.band));
    if (settings.confidenceFrames < 0)
        throw Error(ErrorKind::kInvalidArgument, where, "confidence frames must be >= 0");
}

}  // namespace

DtwPath warp(const FeatureMatrix& reference,
             const FeatureMatrix& query,
             const DtwSettings& settings) {
    validateDtw(reference, query, settings);
    const int n = reference.frames;
    const int m = query.frames;
    const double inf = std::numeric_limits<double>::infinity();
    const double halfWidth = settings.band * std::max(n, m);
    const auto columns = [&](int i) {
        const double centre = n > 1 ? static_cast<double>(i) * (m - 1) / (n - 1) : 0.0;
        const int lo = std::max(0, static_cast<int>(std::floor(centre - halfWidth)));
        const int hi = std::min(m - 1, static_cast<int>(std::ceil(centre + halfWidth)));
        return std::pair(lo, hi);
    };
    std::vector<std::uint8_t> back(static_cast<std::size_t>(n) * static_cast<std::size_t>(m),
                                   kDtwNone);
    std::vector<double> previous(static_cast<std::size_t>(m), inf);
    std::vector<double> current(static_cast<std::size_t>(m), inf);
    for (int i = 0; i < n; ++i) {
        std::fill(current.begin(), current.end(), inf);
        const auto [lo, hi] = columns(i);
        const std::span<const float> r = reference.row(i);
        for (int j = lo; j <= hi; ++j) {
            const double d = localDistance(r, query.row(j), settings.firstDim);
            std::uint8_t from = kDtwNone;
            double best = inf;
            if (i == 0 && j == 0) {
                best = d;
                from = kDtwDiagonal;
            } else {
                if (i > 0 && j > 0 && previous[j - 1] + 2.0 * d < best) {
                    best = previous[j - 1] + 2.0 * d;
                    from = kDtwDiagonal;
                }
                if (i > 0 && previous[j] + d < best) {
                    best = previous[j] + d;
                    from = kDtwReference;
                }
                if (j > 0 && current[j - 1] + d < best) {
                    best = current[j - 1] + d;
                    from = kDtwQuery;
                }
            }
            current[j] = best;
            back[static_cast<std::size_t>(i) * m + j] = from;
        }
        std::swap(previous, current);
    }
    if (!std::isfinite(previous[m - 1])) {
        throw Error(ErrorKind::kInvalidArgument, "dtw",
                    fmt::format("a band of {} cannot join sequences of {} and {} frames",
                                settings.band, n, m));
    }
    DtwPath path;
    path.cost = previous[m - 1];
    int i = n - 1;
    int j = m - 1;
    while (true) {
        path.steps.emplace_back(i, j);
        path.stepDistance.push_back(
            localDistance(reference.row(i), query.row(j), settings.firstDim));
        const std::uint8_t from = back[static_cast<std::size_t>(i) * m + j];
        if (i == 0 && j == 0) break;
        if (from == kDtwDiagonal) {
            --i;
            --j;
        } else if (from == kDtwReference) {
            --i;
        } else {
            --j;
        }
    }
    std::reverse(path.steps.begin(), path.steps.end());
    std::reverse(path.stepDistance.begin(), path.stepDistance.end());
    double sum = 0.0;
    for (const float d : path.stepDistance) sum += d;
    path.meanDistance = sum / static_cast<double>(path.stepDistance.size());
    return path;
}

WarpedBoundary warpBoundary(const DtwPath& path,
                            const FeatureMatrix& reference,
                            const FeatureMatrix& query,
                            double referenceTime,
                            const DtwSettings& settings) {
    const int n = reference.frames;
    // The boundary lies before reference frame b (the first whose centre is later).
    const int b =
        static_cast<int>(std::ceil((referenceTime - reference.firstTime) / reference.step));
    if (b <= 0) return {query.time(0) - 0.5 * query.step, 1.0};
    if (b >= n) return {query.time(query.frames - 1) + 0.5 * query.step, 1.0};
    int lastBefore = -1;
    std::size_t firstAfterStep = 0;
    for (std::size_t s = 0; s < path.steps.size(); ++s) {
        if (path.steps[s].first == b - 1) lastBefore = path.steps[s].second;
        if (path.steps[s].first == b) {
            firstAfterStep = s;
            break;
        }
    }
    const int firstAfter = path.steps[firstAfterStep].second;
    WarpedBoundary out;
    out.time = 0.5 * (query.time(lastBefore) + query.time(firstAfter));

    // Confidence: how close the two sequences are near the boundary, against the whole path,
    // and how near to diagonal the warp runs there (long runs of one sequence mean the warp
    // had no clear place to put it).
    const int k = settings.confidenceFrames;
    const std::size_t from = firstAfterStep >= static_cast<std::size_t>(k) ? firstAfterStep - k : 0;
    const std::size_t to = std::min(path.steps.size() - 1, firstAfterStep + k);
    double local = 0.0;
    for (std::size_t s = from; s <= to; ++s) local += path.stepDistance[s];
    local /= static_cast<double>(to - from + 1);
    const double closeness =
        path.meanDistance > 0 ? std::exp(-std::max(0.0, local / path.meanDistance - 1.0)) : 1.0;
    const double refSpan = path.steps[to].first - path.steps[from].first + 1;
    const double querySpan = path.steps[to].second - path.steps[from].second + 1;
    const double slope = std::min(refSpan, querySpan) / std::max(refSpan, querySpan);
    out.confidence = std::clamp(closeness * slope, 0.0, 1.0);
    return out;
}

}  // namespace prosodb::dsp
