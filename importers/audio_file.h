// importers/audio_file.h: audio files through libsndfile (WAV, FLAC, AIFF, and what else it reads).
#pragma once

#include <filesystem>

#include "schema/audio.h"

namespace prosodb::importers {

// Reads the header and checks the data: fails with kIo when the file cannot be opened, kParse
// when libsndfile does not recognise it as audio or when it is truncated (fewer frames of
// data than its header declares). Any sample rate, any channel count.
schema::AudioInfo readAudioInfo(const std::filesystem::path& path);

// Reads every frame as float in [-1, 1], interleaved; fails as readAudioInfo does.
schema::AudioData readAudio(const std::filesystem::path& path);

// Writes 16-bit PCM WAV (or 32-bit float when `floatSamples`), for fixtures and exports.
// kInvalidArgument for a non-positive rate or channel count or a partial last frame; kIo when
// the file cannot be written.
void writeWav(const std::filesystem::path& path,
              const schema::AudioData& audio,
              bool floatSamples = false);

}  // namespace prosodb::importers
