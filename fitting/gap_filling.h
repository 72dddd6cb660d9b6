// fitting/gap_filling.h: fills short gaps in marker trajectories with cubic splines.
#pragma once

#include <cstdint>

#include "schema/mocap.h"

namespace prosodb::fitting {

// Fills every gap (a run of invalid frames of one marker with valid frames on both sides) of
// at most `maxFrames` frames with a natural cubic spline through up to `context` valid frames
// on each side of the gap, coordinate by coordinate, and marks the filled samples valid.
// Longer gaps and gaps at the start or end of the take stay missing. Returns the number of
// samples filled. kInvalidArgument for maxFrames < 0 or context < 2.
std::int64_t fillGaps(schema::MocapTake& take, int maxFrames, int context = 4);

}  // namespace prosodb::fitting
