// app/studio/jobs/import_request.h: what an import started from the studio's File menu asks for,
// and running it through the pipeline functions the CLI's import commands use.
#pragma once

#include <QString>
#include <filesystem>
#include <string>
#include <vector>

#include "app/studio/jobs/background_job.h"

namespace prosodb::db {
class Corpus;
}

namespace prosodb::studio {

enum class ImportKind { kAudio, kEmuDb, kTextGrid, kMocap, kFestival };

// The fields each kind reads; the others are ignored. Defaults are the CLI's.
struct ImportRequest {
    ImportKind kind = ImportKind::kAudio;
    // Audio, TextGrid, C3D/TRC or text files; for an emuDB its folder (exactly one).
    std::vector<std::filesystem::path> files;
    std::string session =
        "0000";             // Audio, TextGrid, Festival; motion capture: the bundle's (empty: any).
    std::string speaker;    // Audio, Festival: speaker of a new session; empty: none.
    std::string condition;  // Audio, Festival: condition of a new session; empty: "normal".
    bool embed = false;     // Audio, emuDB, Festival: store the media inside the corpus.
    bool tracks = true;     // emuDB: import its SSFF tracks.
    std::vector<std::string> tierMap;          // TextGrid: "TIER=LEVEL" or "TIER=LEVEL:ATTRIBUTE".
    std::vector<std::filesystem::path> audio;  // TextGrid: audio for new bundles, matched by stem.
    std::string bundle;   // Motion capture: the bundle the takes belong to (required).
    double offset = 0.0;  // Motion capture: seconds on the audio of each take's first frame.
    std::string voice;    // Festival: voice; empty: Festival's default.
};

// "Import audio files" and the like, for the job's title.
QString importTitle(ImportKind kind);

// Runs the import on `corpus` in one transaction (several motion-capture files included), calling
// `progress` after each file or bundle, and returns a one-line summary. Throws what the pipeline
// function throws (schema::Error naming file and place; the corpus is then unchanged), and what
// `progress` throws (JobCancelled), which rolls the import back too. kInvalidArgument for no
// files, or not exactly one emuDB folder.
QString runImport(db::Corpus& corpus, const ImportRequest& request, const JobProgress& progress);

}  // namespace prosodb::studio
