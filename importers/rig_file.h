// importers/rig_file.h: face rig JSON documents (docs/rig-format.md) to and from
// schema::RigDefinition.
#pragma once

#include <filesystem>
#include <string>

#include "schema/rig.h"

namespace prosodb::importers {

// Parses a rig document. kParse naming `where` and the JSON path ("muscles[2].radius_mm") for
// malformed JSON, a missing or mistyped member, or an unknown parameter name. Members the
// document leaves out take schema::RigDefinition's defaults. The rig is not checked against
// the model's rules (fitting::validateRig): a rig that parses can still be refused by the model.
schema::RigDefinition parseRig(const std::string& json, const std::string& where);

// The rig as a JSON document (one-space indent, members sorted) that parseRig reads back to an
// equal definition, except that the landmarks come back sorted by role (a JSON object's order).
std::string rigToJson(const schema::RigDefinition& rig);

// Reads and parses a rig file; `where` is the path. kIo when the file cannot be read; parse
// errors as parseRig.
schema::RigDefinition readRigFile(const std::filesystem::path& path);

}  // namespace prosodb::importers
