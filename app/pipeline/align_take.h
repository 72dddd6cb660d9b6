// app/pipeline/align_take.h: a stored take made head-fixed, gap-filled and low-passed, as a derived
// take.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "db/corpus.h"
#include "fitting/noise_estimate.h"
#include "schema/mocap.h"

namespace prosodb::pipeline {

struct AlignOptions {
    std::vector<std::string> reference;  // Head-reference markers; empty: the thesis jig.
    std::vector<std::string>
        noiseObject;  // A rigid object's markers; empty: noise from the reference residual.
    std::int64_t neutralStart =
        0;  // Frames [start, end) of the neutral stretch; end < 0: the whole take.
    std::int64_t neutralEnd = -1;
    double outlierFactor = 4.0;  // × the take's median reference residual; see RigidTrackOptions.
    int fillGaps = 0;            // Longest gap filled, frames; 0: none.
    double lowpassHz = 0.0;      // Butterworth cut-off; 0: no filtering.
    int lowpassOrder = 4;        // Even, 2-8.
    std::string name;            // Empty: "<source name>-aligned".
};

struct AlignResult {
    schema::MocapTake take;         // As stored, with its id.
    fitting::NoiseEstimate noise;   // Per-axis marker noise, mm.
    std::string noiseSource;        // "object" or "reference".
    std::int64_t solvedFrames = 0;  // Frames with a head transform.
    std::int64_t rejected = 0;      // Reference samples dropped as outliers.
    std::int64_t gapsFilled = 0;    // Samples filled.
    double medianResidualMm = 0;    // Over the solved frames' per-frame reference residuals.
    double maxResidualMm = 0;
};

// Removes head motion from take `takeId` with the reference markers, estimates the noise,
// fills short gaps and low-passes, then stores the result as a take derived from it (its
// transforms, per-frame residuals and, in its settings JSON, the options and the noise
// estimate) in one transaction. kNotFound for an unknown take or marker, kInvalidArgument for
// unusable options (fewer than 3 markers, a cut-off at or above half the frame rate),
// kConflict when the name is taken.
AlignResult alignTake(db::Corpus& corpus, schema::RowId takeId, const AlignOptions& options);

}  // namespace prosodb::pipeline
