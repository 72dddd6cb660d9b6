// importers/legacy_template.cpp: the .tpl directives emuR's converter understands, checked line by
// line.
#include "importers/legacy_template.h"

#include <algorithm>

#include <fmt/format.h>

#include "importers/internal/label_text.h"
#include "schema/error.h"

namespace prosodb::importers {

using schema::Error;
using schema::ErrorKind;

namespace {

constexpr std::uintmax_t kMaxTemplateBytes = 16u << 20;

schema::LevelDef* findLevel(schema::HierarchyDef& def, const std::string& name) {
    for (schema::LevelDef& level : def.levels) {
        if (level.name == name) return &level;
    }
    return nullptr;
}

schema::LevelDef& ensureLevel(schema::HierarchyDef& def, const std::string& name) {
    if (schema::LevelDef* level = findLevel(def, name)) return *level;
    def.levels.push_back({name, schema::LevelType::kItem, {schema::AttributeDef{name, {}, {}}}});
    return def.levels.back();
}

std::string fieldsAfter(std::string_view line, std::size_t fields) {
    for (std::size_t i = 0; i < fields; ++i) {
        line = trimmed(line);
        const std::size_t end = line.find_first_of(" \t");
        line = end == std::string_view::npos ? std::string_view() : line.substr(end);
    }
    return std::string(trimmed(line));
}

}  // namespace

const std::string* LegacyTemplate::pathFor(const std::string& extension) const {
    for (const auto& [key, folder] : paths) {
        if (key == extension) return &folder;
    }
    return nullptr;
}

std::string LegacyTemplate::setting(const std::string& key) const {
    for (const auto& [k, v] : settings) {
        if (k == key) return v;
    }
    return {};
}

std::string LegacyTemplate::mediaExtension() const {
    for (const LegacyTrackDef& t : tracks) {
        if (t.name == "samples") return t.extension;
    }
    const std::string primary = setting("PrimaryExtension");
    return primary.empty() ? "wav" : primary;
}

std::vector<EmuSsffTrackDef> LegacyTemplate::ssffTracks() const {
    std::vector<EmuSsffTrackDef> out;
    for (const LegacyTrackDef& t : tracks) {
        if (t.name != "samples") out.push_back({t.name, t.name, t.extension});
    }
    return out;
}

const LegacyLabFileDef* LegacyTemplate::labFileFor(const std::string& level) const {
    for (const LegacyLabFileDef& l : labFiles) {
        if (l.level == level) return &l;
    }
    return nullptr;
}

LegacyTemplate parseLegacyTemplate(std::string_view text,
                                   const std::string& where,
                                   const std::string& name) {
    LegacyTemplate tpl;
    tpl.name = name;
    schema::HierarchyDef& def = tpl.hierarchy;
    std::vector<int> linkLines;
    const std::vector<std::string_view> lines = textLines(text);
    for (std::size_t i = 0; i < lines.size(); ++i) {
        const int number = static_cast<int>(i + 1);
        const std::string here = fmt::format("{}:{}", where, number);
        const std::string_view line = trimmed(lines[i]);
        if (line.empty() || line.front() == '!') continue;
        const std::vector<std::string_view> f = whitespaceFields(line);
        const std::string command(f[0]);
        auto need = [&](std::size_t n, const char* form) {
            if (f.size() < n)
                throw Error(ErrorKind::kParse, here,
                            fmt::format("{} has too few fields (expected \"{}\")", command, form));
        };
        if (command == "level") {
            need(2, "level NAME [PARENT [many-to-many]]");
            const std::string level(f[1]);
            ensureLevel(def, level);
            if (f.size() >= 3) {
                schema::LinkDef link{std::string(f[2]), level, schema::LinkType::kOneToMany};
                if (f.size() >= 4) {
                    const std::string kind(f[3]);
                    if (kind == "many-to-many")
                        link.type = schema::LinkType::kManyToMany;
                    else if (kind == "one-to-one")
                        link.type = schema::LinkType::kOneToOne;
                    else if (kind != "one-to-many") {
                        throw Error(
                            ErrorKind::kParse, here,
                            fmt::format(
                                "unknown link kind '{}' (one-to-many, many-to-many or one-to-one)",
                                kind));
                    }
                }
                if (link.superLevel == link.subLevel)
                    throw Error(ErrorKind::kParse, here,
                                fmt::format("level {} is its own parent", level));
                for (const schema::LinkDef& l : def.links) {
                    if (l.superLevel == link.superLevel && l.subLevel == link.subLevel) {
                        throw Error(
                            ErrorKind::kParse, here,
                            fmt::format("link {} -> {} is declared twice", link.superLevel, level));
                    }
                }
                def.links.push_back(std::move(link));
                linkLines.push_back(number);
            }
        } else if (command == "labfile") {
            need(2, "labfile NAME :type SEGMENT :extension EXT");
            LegacyLabFileDef lab;
            lab.level = std::string(f[1]);
            lab.lineNumber = number;
            for (std::size_t k = 2; k < f.size(); k += 2) {
                if (f[k].front() != ':')
                    throw Error(ErrorKind::kParse, here, fmt::format("'{}' is not a :key", f[k]));
                if (k + 1 >= f.size())
                    throw Error(ErrorKind::kParse, here, fmt::format("{} has no value", f[k]));
                const std::string_view key = f[k].substr(1);
                const std::string value(f[k + 1]);
                if (key == "type") {
                    const auto type = schema::levelTypeFromName(value);
                    if (!type || *type == schema::LevelType::kItem) {
                        throw Error(
                            ErrorKind::kParse, here,
                            fmt::format("label file type '{}' is not SEGMENT or EVENT", value));
                    }
                    lab.type = *type;
                } else if (key == "extension") {
                    lab.extension = value;
                } else if (key == "time-factor") {
                    if (!parseFiniteDouble(value, lab.timeFactor) || !(lab.timeFactor > 0)) {
                        throw Error(
                            ErrorKind::kParse, here,
                            fmt::format(":time-factor '{}' is not a positive number", value));
                    }
                }
            }
            if (lab.extension.empty())
                throw Error(ErrorKind::kParse, here,
                            fmt::format("labfile {} has no :extension", lab.level));
            if (tpl.labFileFor(lab.level))
                throw Error(ErrorKind::kParse, here,
                            fmt::format("level {} has a second labfile line", lab.level));
            ensureLevel(def, lab.level).type = lab.type;
            tpl.labFiles.push_back(std::move(lab));
        } else if (command == "label") {
            if (f.size() != 3)
                throw Error(ErrorKind::kParse, here, "expected \"label LEVEL ATTRIBUTE\"");
            schema::LevelDef* level = findLevel(def, std::string(f[1]));
            if (!level)
                throw Error(ErrorKind::kParse, here,
                            fmt::format("level {} is not declared (yet)", f[1]));
            const std::string attribute(f[2]);
            for (const schema::AttributeDef& a : level->attributes) {
                if (a.name == attribute)
                    throw Error(
                        ErrorKind::kParse, here,
                        fmt::format("level {} already has attribute {}", level->name, attribute));
            }
            level->attributes.push_back({attribute, {}, {}});
        } else if (command == "legal") {
            need(4, "legal ATTRIBUTE GROUP LABEL...");
            schema::AttributeDef* target = nullptr;
            for (schema::LevelDef& level : def.levels) {
                for (schema::AttributeDef& a : level.attributes) {
                    if (!target && a.name == f[1]) target = &a;
                }
            }
            if (!target)
                throw Error(ErrorKind::kParse, here,
                            fmt::format("no level has an attribute {}", f[1]));
            schema::LabelGroup group{std::string(f[2]), {}};
            for (std::size_t k = 3; k < f.size(); ++k) group.values.emplace_back(f[k]);
            target->labelGroups.push_back(std::move(group));
        } else if (command == "path") {
            need(3, "path EXTENSION FOLDER");
            tpl.paths.emplace_back(std::string(f[1]), fieldsAfter(line, 2));
        } else if (command == "track") {
            need(3, "track NAME EXTENSION");
            tpl.tracks.push_back({std::string(f[1]), std::string(f[2])});
        } else if (command == "set") {
            need(2, "set KEY VALUE");
            tpl.settings.emplace_back(std::string(f[1]), fieldsAfter(line, 2));
        }
    }
    for (std::size_t k = 0; k < def.links.size(); ++k) {
        if (!findLevel(def, def.links[k].superLevel)) {
            throw Error(ErrorKind::kParse, fmt::format("{}:{}", where, linkLines[k]),
                        fmt::format("parent level {} of {} is never declared",
                                    def.links[k].superLevel, def.links[k].subLevel));
        }
    }
    if (def.levels.empty())
        throw Error(ErrorKind::kParse, where, "declares no level: not an EMU template");
    return tpl;
}

LegacyTemplate readLegacyTemplate(const std::filesystem::path& path) {
    return parseLegacyTemplate(readBoundedText(path, kMaxTemplateBytes), path.string(),
                               path.stem().string());
}

}  // namespace prosodb::importers
