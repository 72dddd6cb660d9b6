// tests/support/signals.h: synthetic audio with known answers, written with libsndfile.
#pragma once

#include <filesystem>
#include <vector>

namespace prosodb::testing {

// frames × channels samples of a sine of `hz` at `amplitude` (channel c is phase-shifted by
// c quarter periods), interleaved.
std::vector<float> sine(
    double hz, double rateHz, long frames, int channels = 1, double amplitude = 0.5);

// Writes samples to a file whose type follows the extension (.wav, .flac, .aiff); 16-bit PCM.
void writeAudio(const std::filesystem::path& path,
                const std::vector<float>& samples,
                int rateHz,
                int channels);

// Copies the first `bytes` bytes of a file, as a truncated download would leave it.
void truncateCopy(const std::filesystem::path& from,
                  const std::filesystem::path& to,
                  std::size_t bytes);

// Writes text or raw bytes to a file.
void writeText(const std::filesystem::path& path, const std::string& text);

}  // namespace prosodb::testing
