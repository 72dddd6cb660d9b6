// app/pipeline/export_emudb.h: any corpus out as an emuDB folder that emuR and the EMU-webApp load.
#pragma once

#include <cstddef>
#include <filesystem>

#include "db/corpus.h"

namespace prosodb::pipeline {

struct EmuDbExportOptions {
    bool tracks = true;  // Write the corpus tracks as SSFF files with their track definitions.
};

struct EmuDbExportSummary {
    std::filesystem::path folder;  // The <name>_emuDB folder written.
    std::size_t bundles = 0;
    std::size_t items = 0;
    std::size_t links = 0;
    std::size_t trackFiles = 0;
    std::size_t bundleLists = 0;  // bundleLists/NAME_bundleList.json files written.
};

// Writes `<name>_emuDB/` with `<name>_DBconfig.json` (the corpus hierarchy, its uuid, track
// definitions, a default EMUwebAppConfig), `<session>_ses/<bundle>_bndl/` holding
// `<bundle>.wav` (copied after checking size and SHA-256; non-WAV media converted to 16-bit
// WAV), `<bundle>_annot.json` and one SSFF file per track file extension, and
// `bundleLists/NAME_bundleList.json` for each annotator that has bundles. `target` ending in
// "_emuDB" is the folder itself (name = its stem); otherwise the folder is
// target/<corpus name>_emuDB. kConflict when the folder exists and is not empty, kNotFound or
// kCorrupt when a bundle's media is missing or differs from what the corpus recorded, kIo
// when writing fails. A failed export may leave a partial folder behind.
EmuDbExportSummary exportEmuDb(db::Corpus& corpus,
                               const std::filesystem::path& target,
                               const EmuDbExportOptions& options = {});

}  // namespace prosodb::pipeline
