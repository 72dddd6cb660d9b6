// app/pipeline/import_lab.cpp: one level of a bundle from a label file, keeping ids when it can.
#include "app/pipeline/import_lab.h"

#include <algorithm>
#include <set>
#include <system_error>

#include <fmt/format.h>

#include "app/pipeline/media_check.h"
#include "db/hierarchy_store.h"
#include "db/session_store.h"
#include "db/transaction.h"
#include "importers/audio_file.h"
#include "importers/file_hash.h"
#include "importers/lab_file.h"
#include "schema/error.h"

namespace prosodb::pipeline {

namespace fs = std::filesystem;
using schema::Error;
using schema::ErrorKind;

namespace {

const schema::LevelDef& targetLevel(const schema::HierarchyDef& def,
                                    const LabImportOptions& options,
                                    const fs::path& file) {
    if (!options.level.empty()) {
        const schema::LevelDef* level = def.findLevel(options.level);
        if (!level)
            throw Error(ErrorKind::kNotFound, "--level " + options.level,
                        "the corpus has no such level");
        if (level->type == schema::LevelType::kItem) {
            throw Error(ErrorKind::kInvalidArgument, "--level " + options.level,
                        "is an ITEM level; a label file needs a SEGMENT or EVENT level");
        }
        return *level;
    }
    const schema::LevelType wanted =
        file.extension() == ".tone" ? schema::LevelType::kEvent : schema::LevelType::kSegment;
    for (const schema::LevelDef& level : def.levels) {
        if (level.type == wanted) return level;
    }
    throw Error(ErrorKind::kNotFound, file.string(),
                fmt::format("the corpus has no {} level for it (name one with --level)",
                            schema::levelTypeName(wanted)));
}

schema::Bundle bundleFor(db::Corpus& corpus,
                         schema::RowId session,
                         const std::string& sessionName,
                         const std::string& name,
                         const fs::path& file,
                         bool& created) {
    if (auto b = corpus.sessions().findBundle(sessionName, name)) {
        created = false;
        return *b;
    }
    const fs::path media = file.parent_path() / (name + ".wav");
    std::error_code ec;
    if (!fs::exists(media, ec)) {
        throw Error(ErrorKind::kNotFound, file.string(),
                    fmt::format("session {} has no bundle {} and there is no audio {} to make one",
                                sessionName, name, media.string()));
    }
    std::vector<std::uint8_t> unused;
    schema::Bundle b = bundleFromMedia(media, corpus.mediaRoot(), false, unused);
    b.sessionId = session;
    b.name = name;
    b.id = corpus.sessions().addBundle(b);
    created = true;
    return b;
}

}  // namespace

LabImportSummary importLabFiles(db::Corpus& corpus,
                                const std::vector<fs::path>& files,
                                const LabImportOptions& options) {
    if (files.empty()) throw Error(ErrorKind::kInvalidArgument, "import lab", "no files given");
    if (!options.bundle.empty() && files.size() > 1) {
        throw Error(ErrorKind::kInvalidArgument, "--bundle " + options.bundle,
                    fmt::format("names one bundle but {} files are given", files.size()));
    }
    const schema::HierarchyDef def = corpus.hierarchy().definitions();
    LabImportSummary summary;
    db::Transaction transaction = corpus.transaction();
    schema::RowId session = 0;
    if (auto found = corpus.sessions().findSession(options.session)) {
        session = found->id;
    } else {
        schema::Session s;
        s.name = options.session;
        session = corpus.sessions().addSession(s);
    }
    std::set<std::pair<std::string, std::string>> done;
    for (const fs::path& file : files) {
        const schema::LevelDef& level = targetLevel(def, options, file);
        const std::string name = options.bundle.empty() ? file.stem().string() : options.bundle;
        if (!done.insert({name, level.name}).second) {
            throw Error(
                ErrorKind::kInvalidArgument, file.string(),
                fmt::format("is the second file for level {} of bundle {}", level.name, name));
        }
        const importers::LabFile lab = importers::readLabFile(file);
        bool created = false;
        const schema::Bundle bundle =
            bundleFor(corpus, session, options.session, name, file, created);
        schema::Annotation annotation = corpus.hierarchy().readAnnotation(bundle.id);
        std::int64_t nextId = 1;
        std::vector<schema::Item*> old;
        for (schema::Item& item : annotation.items) {
            nextId = std::max(nextId, item.localId + 1);
            if (item.level == level.name) old.push_back(&item);
        }
        std::vector<schema::Item> fresh = importers::labItems(
            lab, level, {bundle.sampleRate, options.timeFactor}, nextId, file.string());
        if (!old.empty() && old.size() == fresh.size()) {
            for (std::size_t k = 0; k < fresh.size(); ++k) {
                old[k]->sampleStart = fresh[k].sampleStart;
                old[k]->sampleDur = fresh[k].sampleDur;
                old[k]->samplePoint = fresh[k].samplePoint;
                bool set = false;
                for (schema::Label& l : old[k]->labels) {
                    if (l.attribute == level.name) {
                        l.value = fresh[k].labels[0].value;
                        set = true;
                    }
                }
                if (!set) old[k]->labels.push_back(fresh[k].labels[0]);
            }
            ++summary.keptIds;
        } else {
            std::set<std::int64_t> removed;
            for (const schema::Item* item : old) removed.insert(item->localId);
            std::erase_if(annotation.items,
                          [&](const schema::Item& item) { return item.level == level.name; });
            const std::size_t before = annotation.links.size();
            std::erase_if(annotation.links, [&](const schema::Link& l) {
                return removed.count(l.fromId) || removed.count(l.toId);
            });
            summary.droppedLinks += before - annotation.links.size();
            for (schema::Item& item : fresh) annotation.items.push_back(std::move(item));
        }
        for (schema::Item& item : annotation.items) {
            item.derivedStart.reset();
            item.derivedEnd.reset();
        }
        try {
            corpus.hierarchy().writeAnnotation(bundle.id, annotation);
        } catch (const Error& e) {
            throw e.within(file.string());
        }
        summary.items += fresh.size();
        summary.newBundles += created;
        ++summary.files;
    }
    transaction.commit();
    return summary;
}

}  // namespace prosodb::pipeline
