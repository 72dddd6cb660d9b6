// app/pipeline/export_emudb.cpp: corpus stores to emuDB JSON, WAV and SSFF files.
#include "app/pipeline/export_emudb.h"

#include <map>
#include <set>
#include <system_error>

#include <fmt/format.h>

#include "app/pipeline/bundle_lists.h"
#include "db/hierarchy_store.h"
#include "db/session_store.h"
#include "db/track_store.h"
#include "importers/audio_file.h"
#include "importers/emudb.h"
#include "importers/file_hash.h"
#include "importers/ssff.h"
#include "importers/ssff_tracks.h"
#include "schema/error.h"

namespace prosodb::pipeline {

namespace fs = std::filesystem;
using schema::Error;
using schema::ErrorKind;

namespace {

bool isWav(const schema::MediaRef& media) {
    return media.format.rfind("WAV", 0) == 0;
}

void writeBytes(const fs::path& path, const std::vector<std::uint8_t>& bytes) {
    importers::writeTextFile(
        path, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

void exportMedia(db::Corpus& corpus, const schema::Bundle& bundle, const fs::path& wav) {
    const std::string where = fmt::format("bundle {}/{}", bundle.sessionName, bundle.name);
    std::vector<std::uint8_t> bytes;
    fs::path source;
    if (bundle.media.embedded) {
        bytes = corpus.sessions().embeddedMedia(bundle.id);
    } else {
        source = fs::path(bundle.media.path).is_absolute() ? fs::path(bundle.media.path)
                                                           : corpus.mediaRoot() / bundle.media.path;
        std::error_code ec;
        if (!fs::exists(source, ec))
            throw Error(ErrorKind::kNotFound, where,
                        fmt::format("media file {} is missing", source.string()));
        bytes = importers::readFileBytes(source);
    }
    if (static_cast<std::int64_t>(bytes.size()) != bundle.media.size ||
        importers::sha256(bytes) != bundle.media.sha256) {
        throw Error(ErrorKind::kCorrupt, where,
                    fmt::format("media {} differs from what the corpus recorded (size or SHA-256)",
                                source.empty() ? std::string("(embedded)") : source.string()));
    }
    if (isWav(bundle.media)) {
        writeBytes(wav, bytes);
        return;
    }
    // emuDB tools read WAV only: convert through libsndfile, from a temporary copy when embedded.
    fs::path readable = source;
    if (bundle.media.embedded) {
        readable = wav.parent_path() / (bundle.name + ".media");
        writeBytes(readable, bytes);
    }
    importers::writeWav(wav, importers::readAudio(readable));
    if (bundle.media.embedded) fs::remove(readable);
}

// Writes the bundle's tracks, one SSFF file per file extension; adds their definitions.
std::size_t exportTracks(db::Corpus& corpus,
                         const schema::Bundle& bundle,
                         const fs::path& dir,
                         std::vector<importers::EmuSsffTrackDef>& definitions,
                         std::set<std::string>& defined) {
    std::vector<schema::Track> tracks;
    for (const db::TrackSummary& s : corpus.tracks().list(bundle.id)) {
        if (auto t = corpus.tracks().find(bundle.id, s.name)) tracks.push_back(std::move(*t));
    }
    std::map<std::string, std::vector<const schema::Track*>> byFile;
    for (const schema::Track& t : tracks) {
        const importers::SsffPlace place = importers::ssffPlace(t);
        byFile[place.fileExtension].push_back(&t);
        // Extra columns imported under "<ext>.<column>" come back by that name without a
        // definition.
        const bool extraColumn = t.name == place.fileExtension + "." + place.column;
        if (!extraColumn && defined.insert(t.name).second)
            definitions.push_back({t.name, place.column, place.fileExtension});
    }
    for (const auto& [extension, group] : byFile) {
        const fs::path file = dir / (bundle.name + "." + extension);
        try {
            importers::writeSsff(file, importers::ssffFromTracks(group));
        } catch (const Error& e) {
            throw e.within(fmt::format("bundle {}/{}", bundle.sessionName, bundle.name));
        }
    }
    return byFile.size();
}

}  // namespace

EmuDbExportSummary exportEmuDb(db::Corpus& corpus,
                               const fs::path& target,
                               const EmuDbExportOptions& options) {
    const db::CorpusMeta meta = corpus.meta();
    const std::string targetName = target.filename().string();
    EmuDbExportSummary summary;
    importers::EmuDbConfig config;
    const std::string suffix = "_emuDB";
    if (targetName.size() > suffix.size() &&
        targetName.compare(targetName.size() - suffix.size(), suffix.size(), suffix) == 0) {
        summary.folder = target;
        config.name = targetName.substr(0, targetName.size() - suffix.size());
    } else {
        config.name = meta.name;
        summary.folder = target / (meta.name + suffix);
    }
    std::error_code ec;
    if (fs::exists(summary.folder, ec) && !fs::is_empty(summary.folder, ec)) {
        throw Error(ErrorKind::kConflict, summary.folder.string(),
                    "exists and is not empty; choose a new folder");
    }
    fs::create_directories(summary.folder, ec);
    if (ec)
        throw Error(ErrorKind::kIo, summary.folder.string(),
                    "cannot create folder: " + ec.message());
    config.uuid = meta.uuid;
    config.hierarchy = corpus.hierarchy().definitions();

    std::set<std::string> defined;
    for (const schema::Bundle& bundle : corpus.sessions().bundles()) {
        const fs::path dir =
            summary.folder / (bundle.sessionName + "_ses") / (bundle.name + "_bndl");
        fs::create_directories(dir, ec);
        if (ec) throw Error(ErrorKind::kIo, dir.string(), "cannot create folder: " + ec.message());
        exportMedia(corpus, bundle, dir / (bundle.name + ".wav"));
        importers::EmuBundleAnnotation annot;
        annot.name = bundle.name;
        annot.annotates = bundle.name + ".wav";
        annot.sampleRate = bundle.sampleRate;
        annot.annotation = corpus.hierarchy().readAnnotation(bundle.id);
        importers::writeTextFile(dir / (bundle.name + "_annot.json"),
                                 importers::emuAnnotationJson(annot, config.hierarchy));
        if (options.tracks)
            summary.trackFiles += exportTracks(corpus, bundle, dir, config.ssffTracks, defined);
        summary.items += annot.annotation.items.size();
        summary.links += annot.annotation.links.size();
        ++summary.bundles;
    }
    for (const std::string& annotator : annotators(corpus)) {
        const fs::path lists = summary.folder / "bundleLists";
        fs::create_directories(lists);
        importers::writeTextFile(lists / importers::bundleListFileName(annotator),
                                 importers::emurBundleListJson(bundleListOf(corpus, annotator)));
        ++summary.bundleLists;
    }
    importers::writeTextFile(summary.folder / (config.name + "_DBconfig.json"),
                             importers::emuDbConfigJson(config));
    return summary;
}

}  // namespace prosodb::pipeline
