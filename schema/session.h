// schema/session.h: speakers, sessions and bundles, the corpus's recordings and their media.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

namespace prosodb::schema {

using RowId = std::int64_t;  // A corpus row's id; 0 means "not stored yet".

struct Speaker {
    RowId id = 0;
    std::string name;
    std::string metadata = "{}";  // Free JSON object.
};

// A recording session, tagged with the speaking condition (the thesis: normal, loud, soft,
// fast, slow) and the repetition number (1-based).
struct Session {
    RowId id = 0;
    std::string name;
    std::optional<RowId> speakerId;
    std::string speakerName;  // Filled on reads; empty when the session has no speaker.
    std::string condition = "normal";
    int repetition = 1;
    std::string metadata = "{}";
};

// Where a bundle's audio lives: a path relative to the corpus file's folder, or embedded bytes.
// size (bytes) and sha256 (lower-case hex) are checked on use.
struct MediaRef {
    std::string path;  // Empty when embedded.
    bool embedded = false;
    std::string format;  // libsndfile's description, e.g. "WAV (Microsoft) / Signed 16 bit PCM".
    std::int64_t size = 0;
    std::string sha256;
};

// One recording with its annotation: emuDB's bundle.
struct Bundle {
    RowId id = 0;
    RowId sessionId = 0;
    std::string sessionName;  // Filled on reads.
    std::string name;
    MediaRef media;
    double sampleRate = 0.0;   // Hz, > 0.
    std::int64_t samples = 0;  // Frames per channel.
    int channels = 1;
    // The text the speaker read, from a prompt list (`prosodb segment --prompts`); empty: none.
    std::string prompt;

    double durationSeconds() const { return sampleRate > 0 ? samples / sampleRate : 0.0; }
};

}  // namespace prosodb::schema
