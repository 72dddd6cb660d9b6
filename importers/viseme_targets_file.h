// importers/viseme_targets_file.h: viseme-target JSON documents (docs/viseme-targets.md) to
// schema::VisemeTable.
#pragma once

#include <filesystem>
#include <string>

#include "schema/viseme_table.h"

namespace prosodb::importers {

// Parses a viseme-target document. kParse naming `where` and the JSON path
// ("phonemes.B.targets.OPEN_JAW") for malformed JSON, a mistyped or unknown member, an
// unknown parameter name, a phoneme name with a stress digit or surrounding spaces, or a
// missing "phonemes". A phoneme's listed targets take its "alpha", unlisted parameters keep
// the rest target with its "alpha_unlisted"; per-parameter "dominance" entries override
// either. The ranges of the values are the model's to check (fitting::validateVisemeTable).
schema::VisemeTable parseVisemeTargets(const std::string& json, const std::string& where);

// Reads and parses a viseme-target file; `where` is the path. kIo when the file cannot be
// read; parse errors as parseVisemeTargets.
schema::VisemeTable readVisemeTargetsFile(const std::filesystem::path& path);

}  // namespace prosodb::importers
