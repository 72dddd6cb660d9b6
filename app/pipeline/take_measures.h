// app/pipeline/take_measures.h: derived articulatory measures of a take, stored as tracks of its
// bundle.
#pragma once

#include <vector>

#include "db/corpus.h"
#include "fitting/marker_measure.h"
#include "schema/track.h"

namespace prosodb::pipeline {

// Computes each measure on take `takeId` (normally a head-aligned take) and stores it as a
// track of the take's bundle named "<take name>.<measure name>": one column in mm, frame rate
// the take's, start time the take's audio offset, NaN where a marker is missing, algorithm
// "mocap-distance" with the take and markers in its settings JSON. All in one transaction; a
// track of the same name is replaced. kNotFound for an unknown take or marker.
std::vector<schema::Track> storeTakeMeasures(db::Corpus& corpus,
                                             schema::RowId takeId,
                                             const std::vector<fitting::MarkerMeasure>& measures);

}  // namespace prosodb::pipeline
