// tests/support/signals.cpp: synthetic signals and damaged files.
#include "tests/support/signals.h"

#include <cmath>
#include <fstream>
#include <numbers>
#include <stdexcept>
#include <string>

#include <sndfile.h>

namespace prosodb::testing {

std::vector<float> sine(double hz, double rateHz, long frames, int channels, double amplitude) {
    std::vector<float> out(static_cast<std::size_t>(frames) * channels);
    for (long i = 0; i < frames; ++i) {
        for (int c = 0; c < channels; ++c) {
            const double phase = 2 * std::numbers::pi * hz * i / rateHz + c * std::numbers::pi / 2;
            out[static_cast<std::size_t>(i) * channels + c] =
                static_cast<float>(amplitude * std::sin(phase));
        }
    }
    return out;
}

void writeAudio(const std::filesystem::path& path,
                const std::vector<float>& samples,
                int rateHz,
                int channels) {
    const std::string ext = path.extension().string();
    SF_INFO info{};
    info.samplerate = rateHz;
    info.channels = channels;
    info.format = ext == ".flac"   ? SF_FORMAT_FLAC | SF_FORMAT_PCM_16
                  : ext == ".aiff" ? SF_FORMAT_AIFF | SF_FORMAT_PCM_16
                                   : SF_FORMAT_WAV | SF_FORMAT_PCM_16;
    SNDFILE* f = sf_open(path.c_str(), SFM_WRITE, &info);
    if (!f) throw std::runtime_error("cannot write " + path.string() + ": " + sf_strerror(nullptr));
    sf_writef_float(f, samples.data(), static_cast<sf_count_t>(samples.size() / channels));
    sf_close(f);
}

void truncateCopy(const std::filesystem::path& from,
                  const std::filesystem::path& to,
                  std::size_t bytes) {
    std::ifstream in(from, std::ios::binary);
    std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    data.resize(std::min(bytes, data.size()));
    writeText(to, data);
}

void writeText(const std::filesystem::path& path, const std::string& text) {
    std::ofstream out(path, std::ios::binary);
    out << text;
}

}  // namespace prosodb::testing
