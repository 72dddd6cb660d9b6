// app/pipeline/import_legacy_emu.h: a whole legacy EMU database (.tpl, .hlb, .lab, .tone, media)
// into a corpus.
#pragma once

#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "db/corpus.h"

namespace prosodb::pipeline {

struct LegacyEmuImportOptions {
    std::string session = "0000";  // Session of bundles whose template paths have no wildcards.
    // Folders searched (with their subfolders, 4 deep) for <bundle>.<media extension> before
    // the template's own media path.
    std::vector<std::filesystem::path> mediaDirs;
    bool embed = false;  // Store the media bytes in the corpus instead of a relative path.
    bool tracks = true;  // Import the SSFF files of the template's "track" lines as corpus tracks.
};

struct LegacyEmuImportSummary {
    std::size_t sessions = 0;
    std::size_t bundles = 0;
    std::size_t items = 0;
    std::size_t links = 0;
    std::size_t droppedLinks = 0;    // Legacy EMU's redundant (transitive) links, not stored.
    std::size_t tracks = 0;          // Corpus tracks made from SSFF files (one per column).
    bool hierarchyReplaced = false;  // The corpus was empty and took the template's definitions.
    std::vector<std::string> bundlesWithoutHlb;  // Imported from their label files only.
};

// Called after each bundle with (bundles done, bundles in all, "session/bundle").
using LegacyEmuProgress = std::function<void(std::size_t, std::size_t, const std::string&)>;

// Imports the legacy database that `templateFile` describes (importers/legacy_emu.h says how
// its files are found and merged). When the corpus holds no items yet its hierarchy becomes
// the template's; otherwise every template level must exist with the same type and attributes
// (kConflict naming the level). Each bundle needs its media file for the sample rate
// (kNotFound naming the bundle and the folders searched; pass mediaDirs); its media is
// checked (libsndfile) and hashed. Each SSFF file of a "track" line (found as the media is;
// a missing one is skipped, as emuR computes them on demand) becomes one track per column,
// named as the emuDB import names them (importers/ssff_tracks.h). One transaction: any failure
// (kParse "file:line: ...", kNotFound, kConflict for a bundle that exists, the store's refusal
// naming the file) leaves the corpus unchanged.
LegacyEmuImportSummary importLegacyEmu(db::Corpus& corpus,
                                       const std::filesystem::path& templateFile,
                                       const LegacyEmuImportOptions& options = {},
                                       const LegacyEmuProgress& progress = {});

}  // namespace prosodb::pipeline
