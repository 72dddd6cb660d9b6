// app/pipeline/import_emudb.cpp: emuDB config, bundles, media and SSFF tracks into the stores.
#include "app/pipeline/import_emudb.h"

#include <algorithm>
#include <map>
#include <system_error>

#include <fmt/format.h>

#include "app/pipeline/bundle_lists.h"
#include "app/pipeline/media_check.h"
#include "app/platform/ordered_parallel.h"
#include "db/bulk_load.h"
#include "db/hierarchy_store.h"
#include "db/session_store.h"
#include "db/track_store.h"
#include "importers/audio_file.h"
#include "importers/emudb.h"
#include "importers/emur_bundle_list.h"
#include "importers/file_hash.h"
#include "importers/ssff_tracks.h"
#include "schema/error.h"

namespace prosodb::pipeline {

namespace fs = std::filesystem;
using schema::Error;
using schema::ErrorKind;

namespace {

// Bundles read ahead of the one being stored: enough to keep the workers busy while the
// store waits, few enough (a few MB of items) to keep the memory small.
constexpr std::size_t kPreparedWindow = 64;

bool sameAttributes(const schema::LevelDef& a, const schema::LevelDef& b) {
    if (a.attributes.size() != b.attributes.size()) return false;
    for (std::size_t i = 0; i < a.attributes.size(); ++i) {
        if (a.attributes[i].name != b.attributes[i].name) return false;
    }
    return true;
}

void checkCompatible(const schema::HierarchyDef& corpus,
                     const schema::HierarchyDef& emu,
                     const std::string& where) {
    for (const schema::LevelDef& level : emu.levels) {
        const schema::LevelDef* have = corpus.findLevel(level.name);
        if (!have) {
            throw Error(ErrorKind::kConflict, where,
                        fmt::format("level {} is not defined in the corpus, which already holds "
                                    "items of another hierarchy",
                                    level.name));
        }
        if (have->type != level.type || !sameAttributes(*have, level)) {
            throw Error(ErrorKind::kConflict, where,
                        fmt::format("level {} differs from the corpus's (type or attributes), "
                                    "which already holds items",
                                    level.name));
        }
    }
}

// One bundle read from the emuDB folder and checked, ready for the corpus.
struct PreparedBundle {
    schema::Bundle bundle;
    std::vector<std::uint8_t> bytes;  // The media, when embedded.
    db::PreparedAnnotation annotation;
    SsffFileTracks tracks;
};

// The part of a bundle's import that needs no corpus: it runs on worker threads.
PreparedBundle prepareBundle(const importers::EmuDbLayout& layout,
                             const importers::EmuBundleDir& dir,
                             const importers::EmuDbConfig& config,
                             const schema::HierarchyDef& corpusDef,
                             const db::Corpus& corpus,
                             const EmuDbImportOptions& options) {
    const fs::path annotFile = layout.annotFile(dir);
    importers::EmuBundleAnnotation annot =
        importers::readEmuAnnotation(annotFile, config.hierarchy);
    if (annot.name != dir.name) {
        throw Error(
            ErrorKind::kParse, annotFile.string(),
            fmt::format("\"name\" is {}, but the folder is for bundle {}", annot.name, dir.name));
    }
    const fs::path media =
        dir.dir /
        (annot.annotates.empty() ? dir.name + "." + config.mediaExtension : annot.annotates);
    PreparedBundle out;
    out.bundle = bundleFromMedia(media, corpus.mediaRoot(), options.embed, out.bytes);
    if (out.bundle.sampleRate != annot.sampleRate) {
        throw Error(ErrorKind::kParse, annotFile.string(),
                    fmt::format("sampleRate {} Hz differs from the {} Hz of {}", annot.sampleRate,
                                out.bundle.sampleRate, media.filename().string()));
    }
    out.bundle.name = dir.name;
    const std::string where = fmt::format("corpus {}: bundle {}/{}",
                                          corpus.path().filename().string(), dir.session, dir.name);
    try {
        out.annotation = db::prepareAnnotation(corpusDef, std::move(annot.annotation),
                                               out.bundle.samples, where);
    } catch (const Error& e) {
        throw e.within(annotFile.string());
    }
    if (options.tracks) {
        std::map<std::string, bool> done;
        for (const importers::EmuSsffTrackDef& def : config.ssffTracks) {
            if (done[def.fileExtension]) continue;
            done[def.fileExtension] = true;
            const fs::path file = dir.dir / (dir.name + "." + def.fileExtension);
            std::error_code ec;
            if (!fs::exists(file, ec)) continue;
            out.tracks.emplace_back(file, importers::readSsffTracks(file, def, config.ssffTracks));
        }
    }
    return out;
}

}  // namespace

std::size_t putSsffTracks(db::Corpus& corpus, schema::RowId bundleId, SsffFileTracks& files) {
    std::size_t stored = 0;
    for (auto& [file, tracks] : files) {
        for (schema::Track& track : tracks) {
            track.bundleId = bundleId;
            try {
                corpus.tracks().put(track);
            } catch (const Error& e) {
                throw e.within(file.string());
            }
            ++stored;
        }
    }
    return stored;
}

EmuDbImportSummary importEmuDb(db::Corpus& corpus,
                               const fs::path& folder,
                               const EmuDbImportOptions& options,
                               const EmuDbProgress& progress) {
    const importers::EmuDbLayout layout = importers::scanEmuDb(folder);
    const importers::EmuDbConfig config = importers::readEmuDbConfig(layout.configFile);
    EmuDbImportSummary summary;

    db::BulkLoad transaction = corpus.bulkLoad();
    db::HierarchyStore& hierarchy = corpus.hierarchy();
    std::int64_t existingItems = 0;
    for (const db::LevelCount& c : hierarchy.itemCounts()) existingItems += c.items;
    if (existingItems == 0) {
        try {
            hierarchy.setDefinitions(config.hierarchy);
        } catch (const Error& e) {
            throw e.within(layout.configFile.string());
        }
        summary.hierarchyReplaced = true;
    } else {
        checkCompatible(hierarchy.definitions(), config.hierarchy, layout.configFile.string());
    }
    const schema::HierarchyDef corpusDef = hierarchy.definitions();

    std::map<std::string, schema::RowId> sessionIds;
    const auto prepare = [&](std::size_t i) {
        return prepareBundle(layout, layout.bundles[i], config, corpusDef, corpus, options);
    };
    const auto store = [&](std::size_t i, PreparedBundle&& b) {
        const importers::EmuBundleDir& dir = layout.bundles[i];
        auto [it, isNew] = sessionIds.try_emplace(dir.session, 0);
        if (isNew) {
            if (auto existing = corpus.sessions().findSession(dir.session)) {
                it->second = existing->id;
            } else {
                schema::Session s;
                s.name = dir.session;
                it->second = corpus.sessions().addSession(s);
            }
        }
        b.bundle.sessionId = it->second;
        try {
            b.bundle.id = corpus.sessions().addBundle(b.bundle, b.bytes);
            hierarchy.writePrepared(b.bundle.id, b.annotation);
        } catch (const Error& e) {
            throw e.within(layout.annotFile(dir).string());
        }
        summary.items += b.annotation.annotation.items.size();
        summary.links += b.annotation.annotation.links.size();
        summary.tracks += putSsffTracks(corpus, b.bundle.id, b.tracks);
        ++summary.bundles;
        if (progress)
            progress(i + 1, layout.bundles.size(),
                     fmt::format("bundle {}/{}", dir.session, dir.name));
    };
    platform::orderedParallel<PreparedBundle>(layout.bundles.size(), platform::importThreads(),
                                              kPreparedWindow, prepare, store);
    summary.sessions = sessionIds.size();
    const fs::path lists = folder / "bundleLists";
    if (fs::is_directory(lists)) {
        std::vector<fs::path> files;
        for (const fs::directory_entry& e : fs::directory_iterator(lists))
            if (!importers::bundleListAnnotator(e.path()).empty()) files.push_back(e.path());
        std::sort(files.begin(), files.end());
        for (const fs::path& file : files) {
            importBundleList(corpus, importers::readEmurBundleList(file),
                             importers::bundleListAnnotator(file), file.string());
            ++summary.bundleLists;
        }
    }
    transaction.commit();
    return summary;
}

}  // namespace prosodb::pipeline
