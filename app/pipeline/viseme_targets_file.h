// app/pipeline/viseme_targets_file.h: viseme-target JSON files (docs/viseme-targets.md) to fitting::VisemeTable, and the shipped default table.
#pragma once

#include <filesystem>
#include <string>

#include "fitting/coarticulation.h"

namespace prosodb::pipeline {

// Parses a viseme-target document. kParse naming `where` and the JSON path
// ("phonemes.B.targets.OPEN_JAW") for malformed JSON, a mistyped or unknown member, an
// unknown parameter name or a missing "phonemes"; then the table is validated
// (kInvalidArgument, see fitting::validateVisemeTable). A phoneme's listed targets take its
// "alpha", unlisted parameters keep the rest target with its "alpha_unlisted"; per-parameter
// "dominance" entries override either.
fitting::VisemeTable parseVisemeTargets(const std::string& json, const std::string& where);

// The shipped table: viseme_targets.json beside the default rig, in shippedRigDir()
// (app/pipeline/data_dir.h); kNotFound as defaultRigPath() when the rigs are not found.
std::filesystem::path defaultVisemeTargetsPath();

// Reads a table: "default" is the shipped one; anything else is a file path. kIo when the
// file cannot be read; parse errors as parseVisemeTargets.
fitting::VisemeTable loadVisemeTargets(const std::string& nameOrPath);

}  // namespace prosodb::pipeline
