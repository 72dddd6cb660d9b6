// importers/legacy_emu.cpp: hlb items and label-file times merged per level; legacy folders and
// wildcards.
#include "importers/legacy_emu.h"

#include <algorithm>
#include <map>
#include <set>
#include <system_error>
#include <unordered_map>

#include <fmt/format.h>

#include "schema/error.h"

namespace prosodb::importers {

namespace fs = std::filesystem;
using schema::Error;
using schema::ErrorKind;

namespace {

std::string legacyPlace(const std::string& where, int line) {
    return fmt::format("{}:{}", where, line);
}

bool hasAttribute(const schema::LevelDef& level, const std::string& name) {
    return std::any_of(level.attributes.begin(), level.attributes.end(),
                       [&](const auto& a) { return a.name == name; });
}

// hlb items of one level, with times from the label file when the level has one.
std::vector<schema::Item> hlbItems(const HlbLevel& block,
                                   const schema::LevelDef& def,
                                   const LegacyLabSource* lab,
                                   double rateHz,
                                   const std::string& hlbWhere) {
    for (const std::string& h : block.header) {
        if (!hasAttribute(def, h)) {
            throw Error(ErrorKind::kParse, legacyPlace(hlbWhere, block.lineNumber),
                        fmt::format("level {} has no attribute {} in the template", def.name, h));
        }
    }
    std::vector<schema::Item> timed;
    if (def.type != schema::LevelType::kItem) {
        if (!lab) {
            if (block.items.empty()) return {};
            throw Error(
                ErrorKind::kParse, legacyPlace(hlbWhere, block.lineNumber),
                fmt::format("{} level {} has {} items but the bundle has no label file for it",
                            schema::levelTypeName(def.type), def.name, block.items.size()));
        }
        timed = labItems(lab->file, def, {rateHz, lab->def->timeFactor}, 0, lab->where);
        if (timed.size() != block.items.size()) {
            throw Error(
                ErrorKind::kParse, legacyPlace(hlbWhere, block.lineNumber),
                fmt::format("level {} has {} items here but {} has {} {}", def.name,
                            block.items.size(), lab->where, timed.size(),
                            def.type == schema::LevelType::kSegment ? "segments" : "events"));
        }
    }
    std::vector<schema::Item> items;
    for (std::size_t k = 0; k < block.items.size(); ++k) {
        const HlbItem& h = block.items[k];
        schema::Item item;
        item.level = def.name;
        item.localId = h.id;
        item.seqIdx = static_cast<std::int64_t>(k);
        for (std::size_t j = 0; j < h.labels.size(); ++j) {
            const std::string attribute = block.attributeOf(j);
            if (attribute.empty()) {
                throw Error(
                    ErrorKind::kParse, legacyPlace(hlbWhere, h.lineNumber),
                    fmt::format("item {} has {} labels but the {} block names only {} attributes",
                                h.id, h.labels.size(), def.name, j));
            }
            item.labels.push_back({attribute, h.labels[j]});
        }
        if (item.labels.empty()) item.labels.push_back({def.name, ""});
        if (!timed.empty()) {
            const schema::Item& t = timed[k];
            if (t.labels[0].value != item.labels[0].value) {
                throw Error(
                    ErrorKind::kParse, legacyPlace(hlbWhere, h.lineNumber),
                    fmt::format("item {} is labelled '{}' but mark {} of {} is '{}'", h.id,
                                item.labels[0].value, k + 1, lab->where, t.labels[0].value));
            }
            item.sampleStart = t.sampleStart;
            item.sampleDur = t.sampleDur;
            item.samplePoint = t.samplePoint;
        }
        items.push_back(std::move(item));
    }
    return items;
}

// "*" matches any run of characters; greedy with one backtrack point, so linear for real names.
bool globMatch(std::string_view pattern, std::string_view name) {
    std::size_t p = 0, n = 0, star = std::string_view::npos, resume = 0;
    while (n < name.size()) {
        if (p < pattern.size() && pattern[p] == '*') {
            star = p++;
            resume = n;
        } else if (p < pattern.size() && pattern[p] == name[n]) {
            ++p;
            ++n;
        } else if (star != std::string_view::npos) {
            p = star + 1;
            n = ++resume;
        } else {
            return false;
        }
    }
    while (p < pattern.size() && pattern[p] == '*') ++p;
    return p == pattern.size();
}

struct Folder {
    fs::path dir;
    std::vector<std::string> captures;  // The folder names that "*" components matched.
};

std::vector<Folder> foldersFor(const fs::path& tplDir, const std::string* pattern) {
    std::error_code ec;
    if (pattern && !pattern->empty()) {
        fs::path p(*pattern);
        if (p.is_relative()) p = tplDir / p;
        p = p.lexically_normal();  // "path hlb ." names the template's folder, not "<folder>/.".
        std::vector<Folder> current{{fs::path(), {}}};
        for (const fs::path& component : p) {
            const std::string c = component.string();
            std::vector<Folder> next;
            for (const Folder& f : current) {
                if (c.find('*') == std::string::npos) {
                    next.push_back({f.dir / component, f.captures});
                    continue;
                }
                std::vector<std::string> names;
                for (fs::directory_iterator it(f.dir.empty() ? fs::path(".") : f.dir, ec), end;
                     !ec && it != end; it.increment(ec)) {
                    const std::string name = it->path().filename().string();
                    if (it->is_directory(ec) && globMatch(c, name)) names.push_back(name);
                }
                std::sort(names.begin(), names.end());
                for (const std::string& name : names) {
                    Folder g{f.dir / name, f.captures};
                    g.captures.push_back(name);
                    next.push_back(std::move(g));
                }
            }
            current = std::move(next);
        }
        std::vector<Folder> existing;
        for (Folder& f : current) {
            if (fs::is_directory(f.dir, ec)) existing.push_back(std::move(f));
        }
        if (!existing.empty()) return existing;
    }
    return {{tplDir, {}}};
}

std::vector<std::string> stemsWith(const fs::path& dir, const std::string& extension) {
    std::vector<std::string> out;
    std::error_code ec;
    for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
        if (it->is_regular_file(ec) && it->path().extension() == "." + extension)
            out.push_back(it->path().stem().string());
    }
    std::sort(out.begin(), out.end());
    return out;
}

fs::path findFile(const fs::path& tplDir,
                  const LegacyTemplate& tpl,
                  const std::string& extension,
                  const std::vector<std::string>& captures,
                  const std::string& name) {
    std::error_code ec;
    for (const Folder& f : foldersFor(tplDir, tpl.pathFor(extension))) {
        if (!f.captures.empty() && f.captures != captures) continue;
        const fs::path file = f.dir / (name + "." + extension);
        if (fs::is_regular_file(file, ec)) return file;
    }
    return {};
}

std::map<std::string, fs::path> mediaIndex(const std::vector<fs::path>& dirs,
                                           const std::string& extension) {
    std::map<std::string, fs::path> out;
    std::error_code ec;
    for (const fs::path& dir : dirs) {
        if (!fs::is_directory(dir, ec))
            throw Error(ErrorKind::kNotFound, dir.string(), "media folder is not a folder");
        std::vector<fs::path> found;
        fs::recursive_directory_iterator it(dir, fs::directory_options::skip_permission_denied, ec),
            end;
        for (; !ec && it != end; it.increment(ec)) {
            if (it.depth() >= 4) it.disable_recursion_pending();
            if (it->is_regular_file(ec) && it->path().extension() == "." + extension)
                found.push_back(it->path());
        }
        std::sort(found.begin(), found.end());
        for (const fs::path& f : found) out.try_emplace(f.stem().string(), f);
    }
    return out;
}

}  // namespace

schema::Annotation legacyAnnotation(const LegacyTemplate& tpl,
                                    const HlbFile* hlb,
                                    const std::string& hlbWhere,
                                    const std::vector<LegacyLabSource>& labs,
                                    double rateHz,
                                    LegacyAnnotationStats* stats) {
    const schema::HierarchyDef& def = tpl.hierarchy;
    std::map<std::string, const LegacyLabSource*> labByLevel;
    for (const LegacyLabSource& lab : labs) labByLevel[lab.def->level] = &lab;
    std::int64_t nextId = 0;
    if (hlb) {
        nextId = hlb->maxId + 1;
        for (const HlbLevel& block : hlb->levels) {
            if (!def.findLevel(block.name)) {
                throw Error(ErrorKind::kParse, legacyPlace(hlbWhere, block.lineNumber),
                            fmt::format("level {} is not in the template", block.name));
            }
            for (const HlbItem& item : block.items) nextId = std::max(nextId, item.id + 1);
        }
    }
    schema::Annotation out;
    std::unordered_map<std::int64_t, std::string> levelOf;
    for (const schema::LevelDef& level : def.levels) {
        const auto lab = labByLevel.find(level.name);
        const LegacyLabSource* source = lab == labByLevel.end() ? nullptr : lab->second;
        std::vector<schema::Item> items;
        if (const HlbLevel* block = hlb ? hlb->findLevel(level.name) : nullptr) {
            items = hlbItems(*block, level, source, rateHz, hlbWhere);
        } else if (source) {
            items = labItems(source->file, level, {rateHz, source->def->timeFactor}, nextId,
                             source->where);
            nextId += static_cast<std::int64_t>(items.size());
        }
        for (schema::Item& item : items) {
            levelOf[item.localId] = level.name;
            out.items.push_back(std::move(item));
        }
    }
    LegacyAnnotationStats counts;
    if (hlb) {
        std::set<std::pair<std::string, std::string>> linked;
        for (const schema::LinkDef& l : def.links) linked.insert({l.superLevel, l.subLevel});
        std::set<std::pair<std::int64_t, std::int64_t>> seen;
        for (const HlbLinkLine& line : hlb->links) {
            for (std::int64_t to : line.to) {
                if (!linked.count({levelOf[line.from], levelOf[to]})) {
                    ++counts.droppedLinks;
                } else if (seen.insert({line.from, to}).second) {
                    out.links.push_back({line.from, to, {}});
                }
            }
        }
    }
    counts.keptLinks = out.links.size();
    if (stats) *stats = counts;
    return out;
}

LegacyDatabaseLayout scanLegacyDatabase(const fs::path& templateFile,
                                        const std::vector<fs::path>& mediaDirs,
                                        const std::string& session) {
    std::error_code ec;
    if (!fs::is_regular_file(templateFile, ec))
        throw Error(ErrorKind::kNotFound, templateFile.string(), "template file not found");
    LegacyDatabaseLayout layout;
    layout.templateFile = templateFile;
    layout.tpl = readLegacyTemplate(templateFile);
    const LegacyTemplate& tpl = layout.tpl;
    const fs::path tplDir =
        templateFile.parent_path().empty() ? fs::path(".") : templateFile.parent_path();
    const std::string mediaExt = tpl.mediaExtension();

    std::vector<std::string> keys{"hlb", mediaExt};
    if (!tpl.labFiles.empty()) keys.push_back(tpl.labFiles.front().extension);
    struct Found {
        std::vector<std::string> captures;
        std::string name;
    };
    std::vector<Found> found;
    for (const std::string& key : keys) {
        for (const Folder& f : foldersFor(tplDir, tpl.pathFor(key))) {
            for (std::string& stem : stemsWith(f.dir, key))
                found.push_back({f.captures, std::move(stem)});
        }
        if (!found.empty()) break;
    }
    if (found.empty()) {
        throw Error(
            ErrorKind::kNotFound, templateFile.string(),
            fmt::format(
                "no bundle found: no .hlb, .{} or label files in the folders the template names",
                mediaExt));
    }
    const std::map<std::string, fs::path> media = mediaIndex(mediaDirs, mediaExt);
    std::vector<std::pair<const LegacyTrackDef*, std::map<std::string, fs::path>>> trackFiles;
    for (const LegacyTrackDef& t : tpl.tracks) {
        if (t.name != "samples") trackFiles.emplace_back(&t, mediaIndex(mediaDirs, t.extension));
    }
    for (const Found& f : found) {
        LegacyBundleFiles b;
        b.name = f.name;
        if (f.captures.empty()) {
            b.session = session;
        } else {
            for (const std::string& c : f.captures) b.session += (b.session.empty() ? "" : "_") + c;
        }
        b.hlb = findFile(tplDir, tpl, "hlb", f.captures, f.name);
        for (const LegacyLabFileDef& lab : tpl.labFiles) {
            fs::path file = findFile(tplDir, tpl, lab.extension, f.captures, f.name);
            if (!file.empty()) b.labs.emplace_back(&lab, std::move(file));
        }
        if (auto it = media.find(f.name); it != media.end()) {
            b.media = it->second;
        } else {
            b.media = findFile(tplDir, tpl, mediaExt, f.captures, f.name);
        }
        for (const auto& [track, index] : trackFiles) {
            const auto it = index.find(f.name);
            fs::path file = it != index.end()
                                ? it->second
                                : findFile(tplDir, tpl, track->extension, f.captures, f.name);
            if (!file.empty()) b.tracks.emplace_back(track, std::move(file));
        }
        layout.bundles.push_back(std::move(b));
    }
    std::sort(layout.bundles.begin(), layout.bundles.end(), [](const auto& a, const auto& b) {
        return std::tie(a.session, a.name) < std::tie(b.session, b.name);
    });
    return layout;
}

}  // namespace prosodb::importers
