// app/pipeline/import_legacy_emu.cpp: legacy bundles, their label files and media into the stores.
#include "app/pipeline/import_legacy_emu.h"

#include <map>

#include <fmt/format.h>

#include "app/pipeline/import_emudb.h"
#include "app/pipeline/media_check.h"
#include "db/hierarchy_store.h"
#include "db/session_store.h"
#include "db/transaction.h"
#include "importers/audio_file.h"
#include "importers/file_hash.h"
#include "importers/legacy_emu.h"
#include "importers/ssff_tracks.h"
#include "schema/error.h"

namespace prosodb::pipeline {

namespace fs = std::filesystem;
using schema::Error;
using schema::ErrorKind;

namespace {

void checkTemplateCompatible(const schema::HierarchyDef& corpus,
                             const schema::HierarchyDef& tpl,
                             const std::string& where) {
    for (const schema::LevelDef& level : tpl.levels) {
        const schema::LevelDef* have = corpus.findLevel(level.name);
        bool same =
            have && have->type == level.type && have->attributes.size() == level.attributes.size();
        for (std::size_t i = 0; same && i < level.attributes.size(); ++i)
            same = have->attributes[i].name == level.attributes[i].name;
        if (!same) {
            throw Error(ErrorKind::kConflict, where,
                        fmt::format("level {} is missing from the corpus or differs in type or "
                                    "attributes, and the corpus already holds items",
                                    level.name));
        }
    }
}

std::string searched(const importers::LegacyDatabaseLayout& layout,
                     const LegacyEmuImportOptions& options) {
    std::string out;
    for (const fs::path& d : options.mediaDirs) out += d.string() + ", ";
    const std::string* path = layout.tpl.pathFor(layout.tpl.mediaExtension());
    out += path ? "template path " + *path : "the template's folder";
    return out;
}

}  // namespace

LegacyEmuImportSummary importLegacyEmu(db::Corpus& corpus,
                                       const fs::path& templateFile,
                                       const LegacyEmuImportOptions& options,
                                       const LegacyEmuProgress& progress) {
    const importers::LegacyDatabaseLayout layout =
        importers::scanLegacyDatabase(templateFile, options.mediaDirs, options.session);
    const importers::LegacyTemplate& tpl = layout.tpl;
    const std::vector<importers::EmuSsffTrackDef> ssffDefs = tpl.ssffTracks();
    LegacyEmuImportSummary summary;
    db::Transaction transaction = corpus.transaction();
    db::HierarchyStore& hierarchy = corpus.hierarchy();
    std::int64_t existing = 0;
    for (const db::LevelCount& c : hierarchy.itemCounts()) existing += c.items;
    if (existing == 0) {
        try {
            hierarchy.setDefinitions(tpl.hierarchy);
        } catch (const Error& e) {
            throw e.within(templateFile.string());
        }
        summary.hierarchyReplaced = true;
    } else {
        checkTemplateCompatible(hierarchy.definitions(), tpl.hierarchy, templateFile.string());
    }
    std::map<std::string, schema::RowId> sessionIds;
    for (std::size_t i = 0; i < layout.bundles.size(); ++i) {
        const importers::LegacyBundleFiles& files = layout.bundles[i];
        const std::string where = fmt::format("bundle {}/{}", files.session, files.name);
        auto [it, isNew] = sessionIds.try_emplace(files.session, 0);
        if (isNew) {
            if (auto found = corpus.sessions().findSession(files.session)) {
                it->second = found->id;
            } else {
                schema::Session s;
                s.name = files.session;
                it->second = corpus.sessions().addSession(s);
            }
        }
        if (files.media.empty()) {
            throw Error(ErrorKind::kNotFound, where,
                        fmt::format("no media file {}.{} in {} (give its folder with --media-dir)",
                                    files.name, tpl.mediaExtension(), searched(layout, options)));
        }
        std::vector<std::uint8_t> bytes;
        schema::Bundle bundle =
            bundleFromMedia(files.media, corpus.mediaRoot(), options.embed, bytes);
        bundle.name = files.name;
        bundle.sessionId = it->second;

        std::vector<importers::LegacyLabSource> labs;
        for (const auto& [def, path] : files.labs)
            labs.push_back({def, importers::readLabFile(path), path.string()});
        importers::HlbFile hlb;
        if (!files.hlb.empty()) {
            hlb = importers::readHlbFile(files.hlb);
        } else {
            summary.bundlesWithoutHlb.push_back(files.session + "/" + files.name);
        }
        importers::LegacyAnnotationStats stats;
        const schema::Annotation annotation =
            importers::legacyAnnotation(tpl, files.hlb.empty() ? nullptr : &hlb, files.hlb.string(),
                                        labs, bundle.sampleRate, &stats);
        try {
            bundle.id = corpus.sessions().addBundle(bundle, bytes);
            hierarchy.writeAnnotation(bundle.id, annotation);
        } catch (const Error& e) {
            throw e.within(files.hlb.empty() ? where : files.hlb.string());
        }
        if (options.tracks) {
            SsffFileTracks tracks;
            for (const auto& [def, file] : files.tracks) {
                tracks.emplace_back(
                    file, importers::readSsffTracks(file, {def->name, def->name, def->extension},
                                                    ssffDefs));
            }
            summary.tracks += putSsffTracks(corpus, bundle.id, tracks);
        }
        summary.items += annotation.items.size();
        summary.links += stats.keptLinks;
        summary.droppedLinks += stats.droppedLinks;
        ++summary.bundles;
        if (progress) progress(i + 1, layout.bundles.size(), files.session + "/" + files.name);
    }
    summary.sessions = sessionIds.size();
    transaction.commit();
    return summary;
}

}  // namespace prosodb::pipeline
