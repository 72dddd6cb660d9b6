// app/pipeline/rig_file.h: face rig JSON files (docs/rig-format.md) to and from fitting::RigDefinition, and the shipped default rig.
#pragma once

#include <filesystem>
#include <string>

#include "fitting/rig_definition.h"

namespace prosodb::pipeline {

// Parses a rig document. kParse naming `where` and the JSON path ("muscles[2].radius_mm") for
// malformed JSON, a missing or mistyped member, or an unknown parameter name; then the
// rig is validated (kInvalidArgument, see fitting::validateRig).
fitting::RigDefinition parseRig(const std::string& json, const std::string& where);

// The rig as a JSON document that parseRig reads back to the same definition.
std::string rigToJson(const fitting::RigDefinition& rig);

// The shipped default rig file, default_rig.json in shippedRigDir() (app/pipeline/data_dir.h):
// $PROSODB_RIG_DIR when set, else <exe_dir>/../share/prosodb/rigs. kNotFound naming the places
// looked in when there is none.
std::filesystem::path defaultRigPath();

// Reads a rig: "default" is the shipped rig; anything else is a file path. kIo when the file
// cannot be read; parse errors as parseRig.
fitting::RigDefinition loadRig(const std::string& nameOrPath);

}  // namespace prosodb::pipeline
