// schema/audio.h: what an audio file holds, as the importers read it.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace prosodb::schema {

struct AudioInfo {
    std::string format;       // "WAV (Microsoft) / Signed 16 bit PCM".
    double sampleRate = 0.0;  // Hz.
    std::int64_t frames = 0;  // Samples per channel.
    int channels = 0;

    double durationSeconds() const { return sampleRate > 0 ? frames / sampleRate : 0.0; }
};

// Samples as float in [-1, 1], frames × channels interleaved.
struct AudioData {
    AudioInfo info;
    std::vector<float> samples;
};

}  // namespace prosodb::schema
