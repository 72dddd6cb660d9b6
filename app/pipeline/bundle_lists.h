// app/pipeline/bundle_lists.h: emuR's bundle lists in and out of a corpus's assignments, status
// and comments.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "db/corpus.h"
#include "importers/emur_bundle_list.h"

namespace prosodb::pipeline {

// What importBundleList changed.
struct BundleListImport {
    std::string annotator;
    int assigned = 0;       // Bundles the list named (all are assigned to the annotator).
    int finished = 0;       // Of them, marked finished.
    int commentsAdded = 0;  // Comments that were not already the bundle's newest.
};

// Assigns every bundle of the list to `annotator` (required, not empty), marks those with
// finishedEditing as finished (and finished ones without it as in progress, since the list
// says their work goes on), and adds a list's non-empty comment as the annotator's comment
// unless it is the bundle's newest comment already, so that importing a list twice changes
// nothing more. One transaction: a bundle the corpus lacks is kNotFound naming `where`, the
// entry and the bundle, and nothing changes. kInvalidArgument for an empty annotator.
BundleListImport importBundleList(db::Corpus& corpus,
                                  const std::vector<importers::EmurBundleListEntry>& entries,
                                  const std::string& annotator,
                                  const std::string& where);

// The bundle list of an annotator's bundles, ordered by session and name: finishedEditing when
// the status is finished, the comment the bundle's newest (emuR's list holds one per bundle).
std::vector<importers::EmurBundleListEntry> bundleListOf(db::Corpus& corpus,
                                                         const std::string& annotator);

// The annotators that have bundles, sorted.
std::vector<std::string> annotators(db::Corpus& corpus);

}  // namespace prosodb::pipeline
