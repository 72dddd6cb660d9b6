// fitting/head_alignment.h: removes rigid head motion from a take using its head-reference markers.
#pragma once

#include <string>
#include <vector>

#include "fitting/rigid_tracker.h"
#include "schema/mocap.h"

namespace prosodb::fitting {

// The thesis's head jig, the default reference markers.
const std::vector<std::string>& defaultHeadReference();

// A derived take (derivation "head-aligned", sourceTakeId = take.id, same bundle, rate,
// markers and offset) whose every marker is expressed in the head frame of `track`:
// x_head = R_f x_lab + t_f. Frames the track could not solve have no valid markers. The
// transforms (frames × 12) and per-frame reference residuals (mm) of the track are kept.
schema::MocapTake applyHeadTrack(const schema::MocapTake& take, const RigidTrack& track);

}  // namespace prosodb::fitting
