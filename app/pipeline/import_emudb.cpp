// app/pipeline/import_emudb.cpp: emuDB config, bundles, media and SSFF tracks into the stores.
#include "app/pipeline/import_emudb.h"

#include <map>
#include <system_error>

#include <fmt/format.h>

#include "app/pipeline/media_check.h"
#include "db/hierarchy_store.h"
#include "db/session_store.h"
#include "db/track_store.h"
#include "db/transaction.h"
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

bool sameAttributes(const schema::LevelDef& a, const schema::LevelDef& b) {
    if (a.attributes.size() != b.attributes.size()) return false;
    for (std::size_t i = 0; i < a.attributes.size(); ++i) {
        if (a.attributes[i].name != b.attributes[i].name) return false;
    }
    return true;
}

void checkCompatible(const schema::HierarchyDef& corpus, const schema::HierarchyDef& emu, const std::string& where) {
    for (const schema::LevelDef& level : emu.levels) {
        const schema::LevelDef* have = corpus.findLevel(level.name);
        if (!have) {
            throw Error(ErrorKind::kConflict, where,
                        fmt::format("level {} is not defined in the corpus, which already holds items of another hierarchy", level.name));
        }
        if (have->type != level.type || !sameAttributes(*have, level)) {
            throw Error(ErrorKind::kConflict, where,
                        fmt::format("level {} differs from the corpus's (type or attributes), which already holds items", level.name));
        }
    }
}

}  // namespace

EmuDbImportSummary importEmuDb(db::Corpus& corpus, const fs::path& folder, const EmuDbImportOptions& options,
                               const EmuDbProgress& progress) {
    const importers::EmuDbLayout layout = importers::scanEmuDb(folder);
    const importers::EmuDbConfig config = importers::readEmuDbConfig(layout.configFile);
    EmuDbImportSummary summary;

    db::Transaction transaction = corpus.transaction();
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

    std::map<std::string, schema::RowId> sessionIds;
    for (std::size_t i = 0; i < layout.bundles.size(); ++i) {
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
        const fs::path annotFile = layout.annotFile(dir);
        const importers::EmuBundleAnnotation annot = importers::readEmuAnnotation(annotFile, config.hierarchy);
        if (annot.name != dir.name) {
            throw Error(ErrorKind::kParse, annotFile.string(),
                        fmt::format("\"name\" is {}, but the folder is for bundle {}", annot.name, dir.name));
        }
        const fs::path media = dir.dir / (annot.annotates.empty() ? dir.name + "." + config.mediaExtension : annot.annotates);
        std::vector<std::uint8_t> bytes;
        schema::Bundle bundle = bundleFromMedia(media, corpus.mediaRoot(), options.embed, bytes);
        if (bundle.sampleRate != annot.sampleRate) {
            throw Error(ErrorKind::kParse, annotFile.string(),
                        fmt::format("sampleRate {} Hz differs from the {} Hz of {}", annot.sampleRate, bundle.sampleRate,
                                    media.filename().string()));
        }
        bundle.name = dir.name;
        bundle.sessionId = it->second;
        const std::string where = fmt::format("bundle {}/{}", dir.session, dir.name);
        try {
            bundle.id = corpus.sessions().addBundle(bundle, bytes);
            hierarchy.writeAnnotation(bundle.id, annot.annotation);
        } catch (const Error& e) {
            throw e.within(annotFile.string());
        }
        summary.items += annot.annotation.items.size();
        summary.links += annot.annotation.links.size();

        if (options.tracks) {
            std::map<std::string, bool> done;
            for (const importers::EmuSsffTrackDef& def : config.ssffTracks) {
                if (done[def.fileExtension]) continue;
                done[def.fileExtension] = true;
                const fs::path file = dir.dir / (dir.name + "." + def.fileExtension);
                std::error_code ec;
                if (!fs::exists(file, ec)) continue;
                const importers::SsffFile ssff = importers::readSsff(file);
                if (!ssff.findColumn(def.columnName)) {
                    throw Error(ErrorKind::kParse, file.string(),
                                fmt::format("has no column {} that track definition {} names", def.columnName, def.name));
                }
                for (schema::Track& track : importers::tracksFromSsff(ssff, def.fileExtension, config.ssffTracks)) {
                    track.bundleId = bundle.id;
                    try {
                        corpus.tracks().put(track);
                    } catch (const Error& e) {
                        throw e.within(file.string());
                    }
                    ++summary.tracks;
                }
            }
        }
        ++summary.bundles;
        if (progress) progress(i + 1, layout.bundles.size(), where);
    }
    summary.sessions = sessionIds.size();
    transaction.commit();
    return summary;
}

}  // namespace prosodb::pipeline
