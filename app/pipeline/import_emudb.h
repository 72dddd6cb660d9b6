// app/pipeline/import_emudb.h: a whole emuDB folder into a corpus, in one transaction.
#pragma once

#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "db/corpus.h"
#include "schema/track.h"

namespace prosodb::pipeline {

struct EmuDbImportOptions {
    bool embed = false;  // Store the media bytes in the corpus instead of a relative path.
    bool tracks = true;  // Import the SSFF files of the track definitions as corpus tracks.
};

struct EmuDbImportSummary {
    std::size_t sessions = 0;  // Sessions the emuDB holds (added when new).
    std::size_t bundles = 0;
    std::size_t items = 0;
    std::size_t links = 0;
    std::size_t tracks = 0;
    std::size_t bundleLists = 0;     // bundleLists/NAME_bundleList.json files applied.
    bool hierarchyReplaced = false;  // The corpus was empty and took the emuDB's definitions.
};

// Called after each bundle with (bundles done, bundles in all, bundle name).
using EmuDbProgress = std::function<void(std::size_t, std::size_t, const std::string&)>;

// Imports an emuDB: when the corpus holds no items yet its hierarchy definitions become the
// emuDB's (levels, attributes, label groups, legal labels, links); otherwise every level of
// the emuDB must already be defined with the same type and attributes (kConflict naming the
// level). Each bundle's media is checked (libsndfile) and hashed (SHA-256); its annotation
// is stored item for item (bundle-local ids, labels, sample positions, links); each SSFF file
// named by a track definition becomes one track per column (importers/ssff_tracks.h).
// Everything happens in one transaction: any failure (kParse naming file and place, kIo,
// kConflict for a bundle that exists, the store's refusal naming the bundle) leaves the
// corpus as it was. A missing SSFF file is skipped (emuR computes them on demand). Each
// bundleLists/NAME_bundleList.json assigns its bundles to NAME with their finished flags and
// comments (pipeline::importBundleList).
EmuDbImportSummary importEmuDb(db::Corpus& corpus,
                               const std::filesystem::path& emuDbFolder,
                               const EmuDbImportOptions& options = {},
                               const EmuDbProgress& progress = {});

// Tracks read from SSFF files (importers::readSsffTracks), each with the file it came from.
using SsffFileTracks = std::vector<std::pair<std::filesystem::path, std::vector<schema::Track>>>;

// Stores them as tracks of bundle `bundleId`; a refusal of the store names the file. Returns
// how many tracks were stored.
std::size_t putSsffTracks(db::Corpus& corpus, schema::RowId bundleId, SsffFileTracks& files);

}  // namespace prosodb::pipeline
