// app/pipeline/export_lab.h: SEGMENT and EVENT levels of a corpus as ESPS/xlabel label files.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>

#include "db/corpus.h"

namespace prosodb::pipeline {

struct LabExportOptions {
    std::string level;        // One SEGMENT or EVENT level; empty: every one of them.
    std::string bundleRegex;  // ECMAScript regex searched in bundle names; empty: all bundles.
};

// Writes each bundle's level as <dir>/<bundle>.<ext> (<dir>/<session>/... when the corpus has
// more than one session), through importers::labFromItems (EMU's conventions, times that read
// back to the same samples). The extension is "lab" for SEGMENT and "tone" for EVENT levels,
// as EMU's templates name them; when two exported levels would share one, the level's name
// comes first: <bundle>.<Level>.lab. Bundles with no items on a level get no file for it.
// Returns the number of files; kNotFound for an unknown level, kInvalidArgument for an ITEM
// level or a bad regex, kIo when writing fails.
std::size_t exportLabFiles(db::Corpus& corpus,
                           const std::filesystem::path& dir,
                           const LabExportOptions& options = {});

}  // namespace prosodb::pipeline
