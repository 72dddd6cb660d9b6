// app/studio/models/bundle_data.cpp: reading a bundle's audio, annotation and tracks.
#include "app/studio/models/bundle_data.h"

#include <QTemporaryFile>
#include <algorithm>

#include "app/pipeline/media_check.h"
#include "db/hierarchy_store.h"
#include "db/session_store.h"
#include "db/track_store.h"
#include "importers/audio_file.h"
#include "schema/error.h"

namespace prosodb::studio {

namespace {

std::vector<float> mixDown(const schema::AudioData& audio) {
    const int channels = std::max(1, audio.info.channels);
    std::vector<float> mono(audio.samples.size() / static_cast<std::size_t>(channels));
    for (std::size_t f = 0; f < mono.size(); ++f) {
        float sum = 0.0f;
        for (int c = 0; c < channels; ++c)
            sum +=
                audio.samples[f * static_cast<std::size_t>(channels) + static_cast<std::size_t>(c)];
        mono[f] = sum / static_cast<float>(channels);
    }
    return mono;
}

// libsndfile reads files, so embedded bytes go through a temporary one.
schema::AudioData readEmbedded(db::Corpus& corpus, const schema::Bundle& bundle) {
    const std::vector<std::uint8_t> bytes = corpus.sessions().embeddedMedia(bundle.id);
    QTemporaryFile file;
    if (!file.open() ||
        file.write(reinterpret_cast<const char*>(bytes.data()),
                   static_cast<qint64>(bytes.size())) != static_cast<qint64>(bytes.size())) {
        throw schema::Error(schema::ErrorKind::kIo,
                            "bundle " + bundle.sessionName + "/" + bundle.name,
                            "cannot write the embedded audio to a temporary file");
    }
    file.flush();
    return importers::readAudio(file.fileName().toStdString());
}

}  // namespace

const schema::Track* BundleData::track(const std::string& name) const {
    for (const schema::Track& t : tracks) {
        if (t.name == name) return &t;
    }
    return nullptr;
}

BundleData loadBundle(db::Corpus& corpus, schema::RowId bundleId) {
    BundleData data;
    data.bundle = corpus.sessions().bundle(bundleId);
    data.definitions = corpus.hierarchy().definitions();
    data.annotation = corpus.hierarchy().readAnnotation(bundleId);
    for (const db::TrackSummary& summary : corpus.tracks().list(bundleId)) {
        if (auto track = corpus.tracks().find(bundleId, summary.name))
            data.tracks.push_back(std::move(*track));
    }
    const pipeline::MediaStatus media = pipeline::checkMedia(corpus, data.bundle, false);
    try {
        if (media.state == pipeline::MediaState::kEmbedded) {
            data.mono = mixDown(readEmbedded(corpus, data.bundle));
        } else if (media.state == pipeline::MediaState::kOk) {
            data.mono = mixDown(importers::readAudio(media.file));
        } else {
            data.mediaWarning = media.message;
        }
    } catch (const schema::Error& e) {
        data.mediaWarning = e.where() + ": " + e.message();
    }
    return data;
}

}  // namespace prosodb::studio
