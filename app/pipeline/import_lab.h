// app/pipeline/import_lab.h: ESPS/xlabel .lab files as one level of existing (or new) bundles.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "db/corpus.h"

namespace prosodb::pipeline {

struct LabImportOptions {
    std::string session = "0000";  // Session of the bundles (created when new).
    // Level the files fill: empty means the corpus's first SEGMENT level (its first EVENT
    // level for files ending in .tone). It must be a SEGMENT or EVENT level.
    std::string level;
    std::string bundle;        // Bundle name; empty: each file's stem. Only with one file.
    double timeFactor = 1000;  // Milliseconds per file unit, as a template's :time-factor.
};

struct LabImportSummary {
    std::size_t files = 0;
    std::size_t newBundles = 0;  // Created from <stem>.wav beside the file.
    std::size_t items = 0;
    std::size_t keptIds = 0;       // Files whose marks matched the level's items one to one.
    std::size_t droppedLinks = 0;  // Links to replaced items, removed.
};

// Each file becomes the items of the level in its bundle (importers::labItems: EMU's
// end-of-segment convention, samples at the bundle's rate). When the level already holds as
// many items as the file has marks, the items keep their ids (so their links stay) and take
// the file's times and labels; otherwise they are replaced by new items (ids after the
// bundle's largest) and links to the old ones are removed. A bundle the session lacks is
// created from <stem>.wav beside the file. One transaction for all files; failures (kParse
// "file:line: ...", kNotFound for a missing level or audio, kInvalidArgument for an ITEM
// level or --bundle with several files, the store's refusals naming the file) leave the
// corpus unchanged.
LabImportSummary importLabFiles(db::Corpus& corpus,
                                const std::vector<std::filesystem::path>& files,
                                const LabImportOptions& options);

}  // namespace prosodb::pipeline
