// app/pipeline/rig_lookup.h: the rig and viseme-target files by name ("default" is the shipped one)
// or path, read and checked against the model's rules.
#pragma once

#include <filesystem>
#include <string>

#include "fitting/coarticulation.h"
#include "fitting/rig_definition.h"

namespace prosodb::pipeline {

// The shipped default rig file, default_rig.json in shippedRigDir() (app/platform/data_dir.h):
// $PROSODB_RIG_DIR when set, else <exe_dir>/../share/prosodb/rigs. kNotFound naming the places
// looked in when there is none.
std::filesystem::path defaultRigPath();

// Reads a rig: "default" is the shipped rig; anything else is a file path. kIo when the file
// cannot be read; errors as analysis::rigFromJson, within the path.
fitting::RigDefinition loadRig(const std::string& nameOrPath);

// The shipped table: viseme_targets.json beside the default rig, in shippedRigDir();
// kNotFound as defaultRigPath() when the rigs are not found.
std::filesystem::path defaultVisemeTargetsPath();

// Reads a viseme-target table: "default" is the shipped one; anything else is a file path.
// kIo when the file cannot be read; kParse as importers::parseVisemeTargets; kInvalidArgument
// from fitting::validateVisemeTable, within the path.
fitting::VisemeTable loadVisemeTargets(const std::string& nameOrPath);

}  // namespace prosodb::pipeline
