// fitting/rig_definition.h: fitting's view of the face rig's values (schema/rig.h): their names
// here, the Eigen form of their vectors, and the rules a usable rig obeys.
#pragma once

#include <Eigen/Core>

#include "schema/rig.h"

namespace prosodb::fitting {

// The rig's values are schema types, so that importers can read and write rig files without
// fitting; fitting names them as its own, since they are what its model is built from.
using schema::findRigParameter;
using schema::kRigParameters;
using schema::RigDefinition;
using schema::RigJaw;
using schema::RigLinearMuscle;
using schema::RigLipRoll;
using schema::rigParameterNames;
using schema::RigParameters;
using schema::RigSphincter;
using schema::VirtualMarker;

// A rig vector (mm, head frame) as Eigen, and back; both exact.
inline Eigen::Vector3d toEigen(const schema::Vec3& v) {
    return Eigen::Vector3d(v.x, v.y, v.z);
}
inline schema::Vec3 toVec3(const Eigen::Vector3d& v) {
    return {v.x(), v.y(), v.z()};
}

// kInvalidArgument naming the offending part (`where` = "rig <name>") for: a parameter index
// outside 0-18, a non-positive radius, lower > upper, a non-finite number, a zero axis, a jaw
// weight outside [0, 1], duplicate marker names, weightTopY <= weightBottomY, or a parameter
// that no part of the rig drives.
void validateRig(const RigDefinition& rig);

}  // namespace prosodb::fitting
