// app/studio/jobs/fit_request.h: what an align or fit started from the studio's Fit menu asks for,
// and running it through the pipeline functions `prosodb align` and `prosodb fit` use.
#pragma once

#include <QString>
#include <string>
#include <vector>

#include "app/pipeline/align_take.h"
#include "app/pipeline/fit_take.h"
#include "app/studio/jobs/background_job.h"
#include "schema/session.h"

namespace prosodb::studio {

struct FitRequest {
    std::vector<schema::RowId> takes;  // Stored takes, in order.
    // Head-align each take first (pipeline::alignTake, a derived take named
    // "<take>-aligned"); a fit then fits the derived take.
    bool align = false;
    pipeline::AlignOptions alignOptions;  // Its name is ignored (one per take).
    bool fit = true;                      // Fit the rig (pipeline::fitStoredTake).
    std::string rig = "default";          // A rig stored in the corpus, "default" or a rig file.
    pipeline::FitOptions fitOptions;
};

// Runs the steps take after take in one transaction, calling `progress` with (thousandths of
// steps done, of all steps, "take N: aligned", "take N: fitting frame F of M" every 64 frames,
// "take N: fitted"), and returns a one-line summary
// (the fits' mean final error). Throws the pipeline's schema::Error with "take N" added and
// what `progress` throws; either way nothing of the request stays in the corpus.
// kInvalidArgument for no takes or neither step.
QString runFitRequest(db::Corpus& corpus, const FitRequest& request, const JobProgress& progress);

}  // namespace prosodb::studio
