// fitting/marker_measure.cpp: point-to-point distances per frame.
#include "fitting/marker_measure.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "schema/error.h"

namespace prosodb::fitting {

namespace {

using schema::Error;
using schema::ErrorKind;

std::vector<std::string> split(const std::string& s, char sep) {
    std::vector<std::string> out;
    std::size_t start = 0;
    while (true) {
        const std::size_t at = s.find(sep, start);
        out.push_back(s.substr(start, at == std::string::npos ? std::string::npos : at - start));
        if (at == std::string::npos) return out;
        start = at + 1;
    }
}

std::vector<std::size_t> indices(const schema::MocapTake& take,
                                 const std::vector<std::string>& names) {
    std::vector<std::size_t> out;
    for (const std::string& name : names) {
        const auto it = std::find(take.markerNames.begin(), take.markerNames.end(), name);
        if (it == take.markerNames.end())
            throw Error(ErrorKind::kNotFound, fmt::format("take {}", take.name),
                        fmt::format("has no marker {}", name));
        out.push_back(static_cast<std::size_t>(it - take.markerNames.begin()));
    }
    return out;
}

}  // namespace

MarkerMeasure parseMarkerMeasure(const std::string& text) {
    const std::size_t eq = text.find('=');
    const auto bad = [&] {
        return Error(ErrorKind::kInvalidArgument, fmt::format("measure '{}'", text),
                     "expected NAME=A,B with markers A and B (or A1+A2 for a midpoint)");
    };
    if (eq == std::string::npos || eq == 0) throw bad();
    const std::vector<std::string> points = split(text.substr(eq + 1), ',');
    if (points.size() != 2) throw bad();
    MarkerMeasure m;
    m.name = text.substr(0, eq);
    m.from = split(points[0], '+');
    m.to = split(points[1], '+');
    for (const auto* list : {&m.from, &m.to}) {
        for (const std::string& name : *list)
            if (name.empty()) throw bad();
    }
    m.relativeToMedian = m.name == "lip_protrusion";
    return m;
}

std::vector<double> computeMeasure(const schema::MocapTake& take, const MarkerMeasure& measure) {
    const std::vector<std::size_t> a = indices(take, measure.from), b = indices(take, measure.to);
    const std::size_t m = take.markerCount();
    const auto frames = static_cast<std::size_t>(take.frames);
    std::vector<double> out(frames, std::numeric_limits<double>::quiet_NaN());
    const auto point = [&](std::size_t f, const std::vector<std::size_t>& ids, double* p) {
        p[0] = p[1] = p[2] = 0;
        for (std::size_t j : ids) {
            if (!take.valid[f * m + j]) return false;
            for (std::size_t k = 0; k < 3; ++k) p[k] += take.positions[(f * m + j) * 3 + k];
        }
        for (std::size_t k = 0; k < 3; ++k) p[k] /= static_cast<double>(ids.size());
        return true;
    };
    std::vector<double> seen;
    for (std::size_t f = 0; f < frames; ++f) {
        double p[3], q[3];
        if (!point(f, a, p) || !point(f, b, q)) continue;
        out[f] = std::sqrt((p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) +
                           (p[2] - q[2]) * (p[2] - q[2]));
        seen.push_back(out[f]);
    }
    if (measure.relativeToMedian && !seen.empty()) {
        std::nth_element(seen.begin(), seen.begin() + static_cast<std::ptrdiff_t>(seen.size() / 2),
                         seen.end());
        const double median = seen[seen.size() / 2];
        for (double& v : out) v -= median;
    }
    return out;
}

}  // namespace prosodb::fitting
