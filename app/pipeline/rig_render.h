// app/pipeline/rig_render.h: parameter trajectories through a rig's forward model to marker takes
// and C3D/TRC files.
#pragma once

#include <filesystem>

#include "fitting/face_rig.h"
#include "schema/mocap.h"
#include "schema/param_trajectory.h"

namespace prosodb::pipeline {

// One frame per row of the trajectory, every virtual marker valid, in the rig's head frame
// (mm). The frame rate is (rows − 1) / (last − first time), or 120 Hz for one row; audioOffset
// is the first time. kInvalidArgument for no rows or rows whose spacing varies by more than
// 1% (a take has one frame rate).
schema::MocapTake renderTrajectory(const fitting::FaceRig& rig,
                                   const schema::ParamTrajectory& trajectory);

// Writes a take as C3D (float storage, Intel) or TRC (mm), chosen by the extension (.c3d,
// .trc; any case). kInvalidArgument for another extension; kIo when it cannot be written.
void writeMocapFile(const std::filesystem::path& file, const schema::MocapTake& take);

}  // namespace prosodb::pipeline
