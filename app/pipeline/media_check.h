// app/pipeline/media_check.h: is a bundle's media still the file that was imported?
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "db/corpus.h"
#include "schema/session.h"

namespace prosodb::pipeline {

enum class MediaState { kOk, kEmbedded, kMissing, kSizeChanged, kContentChanged };

struct MediaStatus {
    MediaState state = MediaState::kOk;
    std::filesystem::path file;  // Where the media is looked for (empty when embedded).
    std::string message;  // Empty when kOk or kEmbedded; otherwise names the file and the problem.
};

// Looks the file up relative to the corpus folder and compares its size with the stored
// one; with `hash`, its SHA-256 too (reads the whole file). Never throws for a missing file.
MediaStatus checkMedia(const db::Corpus& corpus, const schema::Bundle& bundle, bool hash);

// How a bundle refers to a media file: relative to the corpus folder `root` (so corpus and
// recordings can move together), or absolute when no relative path exists.
std::string corpusMediaPath(const std::filesystem::path& file, const std::filesystem::path& root);

// A bundle for the audio file `media` (rate, samples, channels, format, size, SHA-256), its
// path relative to `corpusRoot`, or with `embed` its bytes put in `bytes` for addBundle.
// Session and name are left to the caller. kIo / kParse / kUnsupported as readAudioInfo fails.
schema::Bundle bundleFromMedia(const std::filesystem::path& media,
                               const std::filesystem::path& corpusRoot,
                               bool embed,
                               std::vector<std::uint8_t>& bytes);

// "ok", "embedded", "missing", "size changed", "content changed".
const char* mediaStateName(MediaState state);

}  // namespace prosodb::pipeline
