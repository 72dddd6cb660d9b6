// app/pipeline/media_check.cpp: media presence, size and hash checks.
#include "app/pipeline/media_check.h"

#include <system_error>

#include <fmt/format.h>

#include "importers/audio_file.h"
#include "importers/file_hash.h"

namespace prosodb::pipeline {

namespace fs = std::filesystem;

const char* mediaStateName(MediaState state) {
    switch (state) {
        case MediaState::kOk:
            return "ok";
        case MediaState::kEmbedded:
            return "embedded";
        case MediaState::kMissing:
            return "missing";
        case MediaState::kSizeChanged:
            return "size changed";
        case MediaState::kContentChanged:
            return "content changed";
    }
    return "ok";
}

std::string corpusMediaPath(const fs::path& file, const fs::path& root) {
    std::error_code ec;
    const fs::path absolute = fs::weakly_canonical(fs::absolute(file), ec);
    const fs::path base = fs::weakly_canonical(root, ec);
    const fs::path relative = absolute.lexically_relative(base);
    if (relative.empty() || ec) return absolute.string();
    return relative.generic_string();
}

schema::Bundle bundleFromMedia(const fs::path& media,
                               const fs::path& corpusRoot,
                               bool embed,
                               std::vector<std::uint8_t>& bytes) {
    const schema::AudioInfo info = importers::readAudioInfo(media);
    schema::Bundle b;
    b.sampleRate = info.sampleRate;
    b.samples = info.frames;
    b.channels = info.channels;
    b.media.format = info.format;
    b.media.embedded = embed;
    if (embed) {
        bytes = importers::readFileBytes(media);
        b.media.size = static_cast<std::int64_t>(bytes.size());
        b.media.sha256 = importers::sha256(bytes);
    } else {
        b.media.size = static_cast<std::int64_t>(fs::file_size(media));
        b.media.sha256 = importers::sha256File(media);
        b.media.path = corpusMediaPath(media, corpusRoot);
    }
    return b;
}

MediaStatus checkMedia(const db::Corpus& corpus, const schema::Bundle& bundle, bool hash) {
    MediaStatus status;
    if (bundle.media.embedded) {
        status.state = MediaState::kEmbedded;
        return status;
    }
    const fs::path stored(bundle.media.path);
    status.file = stored.is_absolute() ? stored : corpus.mediaRoot() / stored;
    std::error_code ec;
    const auto size = fs::file_size(status.file, ec);
    if (ec) {
        status.state = MediaState::kMissing;
        status.message = fmt::format("media file {} of bundle {}/{} is missing",
                                     status.file.string(), bundle.sessionName, bundle.name);
        return status;
    }
    if (static_cast<std::int64_t>(size) != bundle.media.size) {
        status.state = MediaState::kSizeChanged;
        status.message = fmt::format(
            "media file {} of bundle {}/{} is {} bytes, but {} were imported", status.file.string(),
            bundle.sessionName, bundle.name, size, bundle.media.size);
        return status;
    }
    if (hash && importers::sha256File(status.file) != bundle.media.sha256) {
        status.state = MediaState::kContentChanged;
        status.message =
            fmt::format("media file {} of bundle {}/{} has changed since import (SHA-256 differs)",
                        status.file.string(), bundle.sessionName, bundle.name);
    }
    return status;
}

}  // namespace prosodb::pipeline
