// importers/audio_file.cpp: libsndfile behind the audio reader.
#include "importers/audio_file.h"

#include <cstdio>
#include <memory>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

#include <fmt/format.h>
#include <sndfile.h>

#include "schema/error.h"

namespace prosodb::importers {

namespace fs = std::filesystem;
using schema::Error;
using schema::ErrorKind;

namespace {

struct SndfileCloser {
    void operator()(SNDFILE* f) const { sf_close(f); }
};
using SndfileHandle = std::unique_ptr<SNDFILE, SndfileCloser>;

std::string formatName(int format) {
    SF_FORMAT_INFO major{};
    major.format = format & SF_FORMAT_TYPEMASK;
    sf_command(nullptr, SFC_GET_FORMAT_INFO, &major, sizeof major);
    SF_FORMAT_INFO minor{};
    minor.format = format & SF_FORMAT_SUBMASK;
    sf_command(nullptr, SFC_GET_FORMAT_INFO, &minor, sizeof minor);
    return fmt::format("{} / {}", major.name ? major.name : "unknown",
                       minor.name ? minor.name : "unknown");
}

struct OpenFile {
    SndfileHandle handle;
    SF_INFO info{};
};

OpenFile openAudio(const fs::path& path) {
    const std::string where = path.string();
    std::error_code ec;
    if (!fs::exists(path, ec)) throw Error(ErrorKind::kIo, where, "no such file");
    if (fs::is_directory(path, ec))
        throw Error(ErrorKind::kIo, where, "is a folder, not an audio file");
    OpenFile file;
    file.handle.reset(sf_open(path.c_str(), SFM_READ, &file.info));
    if (!file.handle) {
        throw Error(
            ErrorKind::kParse, where,
            fmt::format("not an audio file libsndfile can read ({})", sf_strerror(nullptr)));
    }
    if (file.info.samplerate <= 0 || file.info.channels <= 0) {
        throw Error(ErrorKind::kParse, where,
                    fmt::format("header gives {} Hz and {} channels", file.info.samplerate,
                                file.info.channels));
    }
    return file;
}

// A truncated WAV or AIFF opens with its frame count cut to the data present, and only
// libsndfile's log says so ("data : 116178 (should be 59956)"); a truncated FLAC opens with
// its declared count and fails when the missing frames are read. Both are refused here.
void checkComplete(SNDFILE* handle, const SF_INFO& info, const fs::path& path) {
    char log[8192] = {};
    sf_command(handle, SFC_GET_LOG_INFO, log, sizeof log);
    std::istringstream lines(log);
    std::string line;
    while (std::getline(lines, line)) {
        char chunk[8] = {};
        long long declared = 0;
        long long present = 0;
        if (std::sscanf(line.c_str(), "%7s : %lld (should be %lld)", chunk, &declared, &present) ==
                3 &&
            (std::string(chunk) == "data" || std::string(chunk) == "SSND") && declared > present) {
            throw Error(ErrorKind::kParse, path.string(),
                        fmt::format("truncated audio: its header declares {} bytes of samples, but "
                                    "the file holds {}",
                                    declared, present));
        }
    }
    if (info.frames > 0) {
        std::vector<float> last(static_cast<std::size_t>(info.channels));
        if (sf_seek(handle, info.frames - 1, SEEK_SET) != info.frames - 1 ||
            sf_readf_float(handle, last.data(), 1) != 1) {
            throw Error(ErrorKind::kParse, path.string(),
                        fmt::format("truncated or damaged audio: its header declares {} frames, "
                                    "but the last of them cannot be read",
                                    info.frames));
        }
        sf_seek(handle, 0, SEEK_SET);
    }
}

schema::AudioInfo toInfo(const SF_INFO& info) {
    return {formatName(info.format), static_cast<double>(info.samplerate),
            static_cast<std::int64_t>(info.frames), info.channels};
}

}  // namespace

schema::AudioInfo readAudioInfo(const fs::path& path) {
    OpenFile file = openAudio(path);
    checkComplete(file.handle.get(), file.info, path);
    return toInfo(file.info);
}

schema::AudioData readAudio(const fs::path& path) {
    OpenFile file = openAudio(path);
    checkComplete(file.handle.get(), file.info, path);
    schema::AudioData audio;
    audio.info = toInfo(file.info);
    audio.samples.resize(static_cast<std::size_t>(file.info.frames) * file.info.channels);
    const sf_count_t read =
        sf_readf_float(file.handle.get(), audio.samples.data(), file.info.frames);
    if (read != file.info.frames) {
        throw Error(ErrorKind::kParse, path.string(),
                    fmt::format("header declares {} frames but only {} could be read",
                                file.info.frames, read));
    }
    return audio;
}

void writeWav(const fs::path& path, const schema::AudioData& audio, bool floatSamples) {
    const std::string where = path.string();
    const int channels = audio.info.channels;
    if (channels <= 0 || !(audio.info.sampleRate > 0)) {
        throw Error(
            ErrorKind::kInvalidArgument, where,
            fmt::format("cannot write {} channels at {} Hz", channels, audio.info.sampleRate));
    }
    if (audio.samples.size() % static_cast<std::size_t>(channels) != 0) {
        throw Error(ErrorKind::kInvalidArgument, where,
                    fmt::format("{} samples do not make whole frames of {} channels",
                                audio.samples.size(), channels));
    }
    SF_INFO info{};
    info.samplerate = static_cast<int>(audio.info.sampleRate);
    info.channels = channels;
    info.format = SF_FORMAT_WAV | (floatSamples ? SF_FORMAT_FLOAT : SF_FORMAT_PCM_16);
    SndfileHandle handle(sf_open(path.c_str(), SFM_WRITE, &info));
    if (!handle) {
        throw Error(ErrorKind::kIo, where, fmt::format("cannot write: {}", sf_strerror(nullptr)));
    }
    sf_command(handle.get(), SFC_SET_CLIPPING, nullptr, SF_TRUE);
    const auto frames =
        static_cast<sf_count_t>(audio.samples.size() / static_cast<std::size_t>(channels));
    if (sf_writef_float(handle.get(), audio.samples.data(), frames) != frames) {
        throw Error(ErrorKind::kIo, where,
                    fmt::format("write failed: {}", sf_strerror(handle.get())));
    }
}

}  // namespace prosodb::importers
