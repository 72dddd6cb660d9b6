// app/pipeline/export_lab.cpp: levels to label files, named as EMU's templates name them.
#include "app/pipeline/export_lab.h"

#include <map>
#include <regex>
#include <system_error>

#include <fmt/format.h>

#include "db/hierarchy_store.h"
#include "db/session_store.h"
#include "importers/lab_file.h"
#include "schema/error.h"

namespace prosodb::pipeline {

namespace fs = std::filesystem;
using schema::Error;
using schema::ErrorKind;

std::size_t exportLabFiles(db::Corpus& corpus,
                           const fs::path& dir,
                           const LabExportOptions& options) {
    const schema::HierarchyDef def = corpus.hierarchy().definitions();
    std::vector<const schema::LevelDef*> levels;
    if (!options.level.empty()) {
        const schema::LevelDef* level = def.findLevel(options.level);
        if (!level)
            throw Error(ErrorKind::kNotFound, "--level " + options.level,
                        "the corpus has no such level");
        if (level->type == schema::LevelType::kItem) {
            throw Error(ErrorKind::kInvalidArgument, "--level " + options.level,
                        "is an ITEM level, which a label file cannot hold");
        }
        levels.push_back(level);
    } else {
        for (const schema::LevelDef& level : def.levels) {
            if (level.type != schema::LevelType::kItem) levels.push_back(&level);
        }
    }
    std::map<std::string, int> perExtension;
    for (const schema::LevelDef* level : levels)
        ++perExtension[level->type == schema::LevelType::kEvent ? "tone" : "lab"];
    std::map<std::string, std::string> suffix;
    for (const schema::LevelDef* level : levels) {
        const std::string ext = level->type == schema::LevelType::kEvent ? "tone" : "lab";
        suffix[level->name] = perExtension[ext] > 1 ? level->name + "." + ext : ext;
    }
    std::optional<std::regex> pattern;
    if (!options.bundleRegex.empty()) {
        try {
            pattern.emplace(options.bundleRegex);
        } catch (const std::regex_error& e) {
            throw Error(ErrorKind::kInvalidArgument, "--bundle " + options.bundleRegex,
                        std::string("is not a regular expression: ") + e.what());
        }
    }
    const bool perSession = corpus.sessions().sessions().size() > 1;
    std::size_t files = 0;
    for (const schema::Bundle& bundle : corpus.sessions().bundles()) {
        if (pattern && !std::regex_search(bundle.name, *pattern)) continue;
        const fs::path folder = perSession ? dir / bundle.sessionName : dir;
        std::error_code ec;
        fs::create_directories(folder, ec);
        if (ec)
            throw Error(ErrorKind::kIo, folder.string(), "cannot create folder: " + ec.message());
        for (const schema::LevelDef* level : levels) {
            const std::vector<schema::Item> items =
                corpus.hierarchy().items(bundle.id, level->name);
            if (items.empty()) continue;
            importers::LabFile lab;
            try {
                lab = importers::labFromItems(items, *level, level->name, bundle.sampleRate,
                                              bundle.name);
            } catch (const Error& e) {
                throw e.within(fmt::format("bundle {}/{}", bundle.sessionName, bundle.name));
            }
            importers::writeLabFile(folder / (bundle.name + "." + suffix[level->name]), lab);
            ++files;
        }
    }
    return files;
}

}  // namespace prosodb::pipeline
