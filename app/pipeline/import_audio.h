// app/pipeline/import_audio.h: audio files into a corpus as bundles, in one transaction.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "db/corpus.h"
#include "schema/session.h"

namespace prosodb::pipeline {

struct AudioImportOptions {
    std::string session = "0000";  // emuR's default session name; created when new.
    std::string speaker;           // Empty: none (an existing session keeps its speaker).
    std::string condition;         // Empty: "normal" for a new session, unchanged for an old one.
    bool embed = false;            // Store the bytes in the corpus instead of a relative path.
};

// Called after each file with (files done, files in all, file just imported).
using ImportProgress = std::function<void(std::size_t, std::size_t, const std::filesystem::path&)>;

// Imports each file as a bundle named after the file's stem, in the given session. Every
// file is read and checked (libsndfile's header, complete data) and hashed (SHA-256) before
// anything is written; then all are written in one transaction. Fails, leaving the corpus
// unchanged, when a file is not readable audio or is truncated (kParse, naming the file),
// when two files or an existing bundle share a name (kConflict), or when the options
// contradict an existing session (kConflict: a different speaker or condition).
std::vector<schema::Bundle> importAudio(db::Corpus& corpus,
                                        const std::vector<std::filesystem::path>& files,
                                        const AudioImportOptions& options,
                                        const ImportProgress& progress = {});

}  // namespace prosodb::pipeline
