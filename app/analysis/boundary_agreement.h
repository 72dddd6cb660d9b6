// app/analysis/boundary_agreement.h: how well one segmentation's boundaries agree with a
// reference's, the standard measure of forced alignment (share within 20 ms and 50 ms).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "schema/hierarchy.h"

namespace prosodb::analysis {

// An item's span in seconds.
struct TimedSpan {
    double start = 0.0;
    double end = 0.0;
};

struct BoundaryAgreement {
    std::size_t boundaries = 0;
    std::size_t within10ms = 0;
    std::size_t within20ms = 0;
    std::size_t within25ms = 0;
    std::size_t within50ms = 0;
    double meanAbsoluteError = 0.0;    // Seconds.
    double medianSignedError = 0.0;    // Seconds, hypothesis minus reference.
    std::size_t sequencesSkipped = 0;  // Pairs whose item counts differ (not compared).

    double share(std::size_t within) const {
        return boundaries ? static_cast<double>(within) / static_cast<double>(boundaries) : 0.0;
    }
    // Adds another comparison's boundaries to this one (the median is recomputed only by
    // compareBoundaries; here it becomes the boundary-weighted mean of the two medians).
    void add(const BoundaryAgreement& other);
};

// The boundaries of a sequence of items: each item's start, and its end unless the next item
// starts there (a boundary between two items counts once). Reference and hypothesis are paired
// item by item, so both must hold the same items in the same order; when their counts differ
// the pair is skipped and counted in sequencesSkipped.
BoundaryAgreement compareBoundaries(const std::vector<std::vector<TimedSpan>>& reference,
                                    const std::vector<std::vector<TimedSpan>>& hypothesis);

// The spans of one level's items of an annotation, in order, in seconds at `sampleRate` (ITEM
// levels by their derived times; EVENTs as empty spans). Items without times, and those whose
// own label is one of `skipLabels` (pauses: "pau", "H#", "<p:>", ""), are left out.
std::vector<TimedSpan> levelSpans(const schema::Annotation& annotation,
                                  const std::string& level,
                                  double sampleRate,
                                  const std::vector<std::string>& skipLabels = {});

}  // namespace prosodb::analysis
