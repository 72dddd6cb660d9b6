// app/analysis/boundary_agreement.cpp: boundaries paired item by item and their errors counted.
#include "app/analysis/boundary_agreement.h"

#include <algorithm>
#include <cmath>

namespace prosodb::analysis {

namespace {

// Half a sample at 8 kHz: spans whose ends meet closer than this share the boundary.
constexpr double kSharedBoundarySeconds = 0.5 / 8000.0;

}  // namespace

void BoundaryAgreement::add(const BoundaryAgreement& other) {
    const std::size_t total = boundaries + other.boundaries;
    if (total > 0) {
        meanAbsoluteError = (meanAbsoluteError * static_cast<double>(boundaries) +
                             other.meanAbsoluteError * static_cast<double>(other.boundaries)) /
                            static_cast<double>(total);
        medianSignedError = (medianSignedError * static_cast<double>(boundaries) +
                             other.medianSignedError * static_cast<double>(other.boundaries)) /
                            static_cast<double>(total);
    }
    boundaries = total;
    within10ms += other.within10ms;
    within20ms += other.within20ms;
    within25ms += other.within25ms;
    within50ms += other.within50ms;
    sequencesSkipped += other.sequencesSkipped;
}

BoundaryAgreement compareBoundaries(const std::vector<std::vector<TimedSpan>>& reference,
                                    const std::vector<std::vector<TimedSpan>>& hypothesis) {
    BoundaryAgreement out;
    std::vector<double> signedErrors;
    double absoluteSum = 0.0;
    for (std::size_t s = 0; s < reference.size(); ++s) {
        const std::vector<TimedSpan>& ref = reference[s];
        if (s >= hypothesis.size() || hypothesis[s].size() != ref.size()) {
            ++out.sequencesSkipped;
            continue;
        }
        const std::vector<TimedSpan>& hyp = hypothesis[s];
        const auto count = [&](double r, double h) {
            const double e = h - r;
            signedErrors.push_back(e);
            absoluteSum += std::fabs(e);
            const double a = std::fabs(e) + 1e-9;
            out.within10ms += a <= 0.010;
            out.within20ms += a <= 0.020;
            out.within25ms += a <= 0.025;
            out.within50ms += a <= 0.050;
        };
        for (std::size_t i = 0; i < ref.size(); ++i) {
            count(ref[i].start, hyp[i].start);
            const bool shared = i + 1 < ref.size() &&
                                std::fabs(ref[i + 1].start - ref[i].end) < kSharedBoundarySeconds;
            if (!shared) count(ref[i].end, hyp[i].end);
        }
    }
    out.boundaries = signedErrors.size();
    if (!signedErrors.empty()) {
        out.meanAbsoluteError = absoluteSum / static_cast<double>(signedErrors.size());
        const auto mid =
            signedErrors.begin() + static_cast<std::ptrdiff_t>(signedErrors.size() / 2);
        std::nth_element(signedErrors.begin(), mid, signedErrors.end());
        out.medianSignedError = *mid;
    }
    return out;
}

std::vector<TimedSpan> levelSpans(const schema::Annotation& annotation,
                                  const std::string& level,
                                  double sampleRate,
                                  const std::vector<std::string>& skipLabels) {
    std::vector<TimedSpan> spans;
    for (const schema::Item& item : annotation.items) {
        if (item.level != level) continue;
        const std::string own = item.labels.empty() ? "" : item.labels.front().value;
        if (std::find(skipLabels.begin(), skipLabels.end(), own) != skipLabels.end()) continue;
        // Sample positions to seconds as emuR reports segment times: start at the start sample,
        // end after the last sample.
        if (item.sampleStart && item.sampleDur) {
            spans.push_back(
                {static_cast<double>(*item.sampleStart) / sampleRate,
                 static_cast<double>(*item.sampleStart + *item.sampleDur + 1) / sampleRate});
        } else if (item.samplePoint) {
            const double t = static_cast<double>(*item.samplePoint) / sampleRate;
            spans.push_back({t, t});
        } else if (item.derivedStart && item.derivedEnd) {
            spans.push_back({static_cast<double>(*item.derivedStart) / sampleRate,
                             static_cast<double>(*item.derivedEnd + 1) / sampleRate});
        }
    }
    return spans;
}

}  // namespace prosodb::analysis
