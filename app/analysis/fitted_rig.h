// app/analysis/fitted_rig.h: the rig a stored fit was made with, the markers it moves, and the
// fit's take in that rig's frame.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "db/corpus.h"
#include "fitting/face_rig.h"
#include "fitting/rig_definition.h"
#include "fitting/rig_fit.h"

namespace prosodb::analysis {

// The virtual markers some parameter moves by more than 0.001 mm between its bounds (all
// others at rest): the face, without the head jig or other still markers.
std::vector<std::size_t> movingMarkers(const fitting::FaceRig& rig);

// `rig` checked by fitting::validateRig, its errors within `where`.
fitting::RigDefinition validatedRig(fitting::RigDefinition rig, const std::string& where);

// A rig document (importers::parseRig), checked by fitting::validateRig: kParse as
// importers::parseRig; kInvalidArgument from validateRig, within `where`.
fitting::RigDefinition rigFromJson(const std::string& json, const std::string& where);

// A stored rig compiled, with its moving markers.
struct FittedRig {
    fitting::FaceRig rig;
    std::vector<std::size_t> moving;
};

// Rig `rigId` of the corpus (kNotFound when absent; errors of rigFromJson).
FittedRig loadFittedRig(db::Corpus& corpus, schema::RowId rigId);

// The take's markers in the rig's order and frame: mapped by the calibration the fit's
// settings record (x_rig = scale R x_take + t), unchanged for a fit without calibration;
// then, when lm refitted the head pose and the bundle's kHeadPoseTrack is this fit's, each
// frame moved by the inverse of its pose (fitting::removeHeadPoses), so that the rig's markers
// at the fitted parameters meet them. kCorrupt naming the fit when its calibration or head
// pivot is malformed.
fitting::RigObservations fitObservations(db::Corpus& corpus,
                                         const fitting::FaceRig& rig,
                                         schema::RowId takeId,
                                         const std::string& fitSettings,
                                         schema::RowId fitId);

// Whether the fit's settings say the solver fitted a head-pose correction per frame with the
// parameters (lm's head_pose). The poses are stored (kHeadPoseTrack) and fitObservations
// undoes them, so the rig's rendering of a frame's parameters meets the observations it
// returns as the solver's did. false for settings that are not a JSON object or lack the flag.
bool fitCorrectedHeadPose(const std::string& fitSettings);

}  // namespace prosodb::analysis
