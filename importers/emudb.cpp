// importers/emudb.cpp: emuDB's JSON files through nlohmann-json, checked with named places.
#include "importers/emudb.h"

#include <algorithm>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <unordered_set>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "schema/error.h"

namespace prosodb::importers {

namespace fs = std::filesystem;
using json = nlohmann::json;
using ordered_json = nlohmann::ordered_json;
using schema::Error;
using schema::ErrorKind;

namespace {

bool endsWith(const std::string& s, std::string_view suffix) {
    return s.size() >= suffix.size() &&
           s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

json parseJson(std::string_view text, const std::string& where) {
    try {
        return json::parse(text.begin(), text.end());
    } catch (const json::parse_error& e) {
        const std::size_t end = std::min<std::size_t>(e.byte == 0 ? 0 : e.byte - 1, text.size());
        const auto line =
            1 + std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(end), '\n');
        std::string message = e.what();
        const std::size_t colon = message.find(": ");
        if (colon != std::string::npos) message = message.substr(colon + 2);
        throw Error(ErrorKind::kParse, fmt::format("{}:{}", where, line),
                    "invalid JSON: " + message);
    } catch (const json::exception& e) {
        // Numbers out of range ("77e7777") are not syntax errors and carry no position.
        std::string message = e.what();
        const std::size_t bracket = message.find("] ");
        if (bracket != std::string::npos) message = message.substr(bracket + 2);
        throw Error(ErrorKind::kParse, where, "invalid JSON: " + message);
    }
}

const json& field(const json& obj, const char* key, const std::string& where) {
    if (!obj.is_object()) throw Error(ErrorKind::kParse, where, "is not a JSON object");
    auto it = obj.find(key);
    if (it == obj.end()) throw Error(ErrorKind::kParse, where, fmt::format("has no \"{}\"", key));
    return *it;
}

std::string stringField(const json& obj, const char* key, const std::string& where) {
    const json& v = field(obj, key, where);
    if (v.is_null()) return {};
    if (!v.is_string())
        throw Error(ErrorKind::kParse, where, fmt::format("\"{}\" is not a string", key));
    return v.get<std::string>();
}

std::string optionalString(const json& obj,
                           const char* key,
                           const std::string& where,
                           std::string fallback = {}) {
    return obj.contains(key) ? stringField(obj, key, where) : fallback;
}

std::int64_t intField(const json& obj, const char* key, const std::string& where) {
    const json& v = field(obj, key, where);
    if (v.is_number_integer()) return v.get<std::int64_t>();
    if (v.is_number_float()) {
        const double d = v.get<double>();
        if (d == static_cast<double>(static_cast<std::int64_t>(d)))
            return static_cast<std::int64_t>(d);
    }
    throw Error(ErrorKind::kParse, where, fmt::format("\"{}\" is not a whole number", key));
}

const json& arrayField(const json& obj,
                       const char* key,
                       const std::string& where,
                       bool required = true) {
    static const json kEmpty = json::array();
    if (!required && !obj.contains(key)) return kEmpty;
    const json& v = field(obj, key, where);
    if (!v.is_array())
        throw Error(ErrorKind::kParse, where, fmt::format("\"{}\" is not an array", key));
    return v;
}

std::vector<std::string> stringArray(const json& arr, const std::string& where) {
    std::vector<std::string> out;
    for (const json& v : arr) {
        if (!v.is_string())
            throw Error(ErrorKind::kParse, where, "holds a value that is not a string");
        out.push_back(v.get<std::string>());
    }
    return out;
}

std::vector<schema::LabelGroup> labelGroups(const json& arr, const std::string& where) {
    std::vector<schema::LabelGroup> out;
    for (std::size_t i = 0; i < arr.size(); ++i) {
        const std::string at = fmt::format("{}.labelGroups[{}]", where, i);
        out.push_back({stringField(arr[i], "name", at),
                       stringArray(arrayField(arr[i], "values", at), at + ".values")});
    }
    return out;
}

ordered_json labelGroupsJson(const std::vector<schema::LabelGroup>& groups) {
    ordered_json out = ordered_json::array();
    for (const auto& g : groups) out.push_back({{"name", g.name}, {"values", g.values}});
    return out;
}

ordered_json defaultWebAppConfig(const schema::HierarchyDef& def) {
    ordered_json levels = ordered_json::array();
    for (const auto& l : def.levels) {
        if (l.type != schema::LevelType::kItem) levels.push_back(l.name);
    }
    ordered_json perspective = {{"name", "default"},
                                {"signalCanvases",
                                 {{"order", {"OSCI", "SPEC"}},
                                  {"assign", ordered_json::array()},
                                  {"contourLims", ordered_json::array()}}},
                                {"levelCanvases", {{"order", levels}}},
                                {"twoDimCanvases", {{"order", ordered_json::array()}}}};
    return {{"perspectives", ordered_json::array({perspective})},
            {"restrictions", {{"showPerspectivesSidebar", true}}},
            {"activeButtons", {{"saveBundle", true}, {"showHierarchy", true}}}};
}

}  // namespace

std::string readTextFile(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error(ErrorKind::kIo, path.string(), "cannot open for reading");
    std::ostringstream s;
    s << in.rdbuf();
    if (in.bad()) throw Error(ErrorKind::kIo, path.string(), "read failed");
    return std::move(s).str();
}

void writeTextFile(const fs::path& path, std::string_view text) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    if (!out) throw Error(ErrorKind::kIo, path.string(), "cannot open for writing");
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
    if (!out) throw Error(ErrorKind::kIo, path.string(), "write failed");
}

EmuDbLayout scanEmuDb(const fs::path& root) {
    std::error_code ec;
    if (!fs::is_directory(root, ec))
        throw Error(ErrorKind::kNotFound, root.string(), "is not a folder");
    EmuDbLayout layout;
    layout.root = root;
    for (const auto& entry : fs::directory_iterator(root)) {
        const std::string name = entry.path().filename().string();
        if (entry.is_regular_file() && endsWith(name, "_DBconfig.json")) {
            if (!layout.configFile.empty()) {
                throw Error(ErrorKind::kParse, root.string(),
                            fmt::format("holds two config files, {} and {}",
                                        layout.configFile.filename().string(), name));
            }
            layout.configFile = entry.path();
        } else if (entry.is_directory() && endsWith(name, "_ses")) {
            const std::string session = name.substr(0, name.size() - 4);
            for (const auto& b : fs::directory_iterator(entry.path())) {
                const std::string bname = b.path().filename().string();
                if (b.is_directory() && endsWith(bname, "_bndl")) {
                    layout.bundles.push_back(
                        {session, bname.substr(0, bname.size() - 5), b.path()});
                }
            }
        }
    }
    if (layout.configFile.empty())
        throw Error(ErrorKind::kNotFound, root.string(), "holds no *_DBconfig.json: not an emuDB");
    std::sort(layout.bundles.begin(), layout.bundles.end(),
              [](const EmuBundleDir& a, const EmuBundleDir& b) {
                  return std::tie(a.session, a.name) < std::tie(b.session, b.name);
              });
    return layout;
}

EmuDbConfig parseEmuDbConfig(std::string_view text, const std::string& where) {
    const json doc = parseJson(text, where);
    EmuDbConfig config;
    config.name = stringField(doc, "name", where);
    config.uuid = optionalString(doc, "UUID", where);
    config.mediaExtension = optionalString(doc, "mediafileExtension", where, "wav");
    const json& tracks = arrayField(doc, "ssffTrackDefinitions", where, false);
    for (std::size_t i = 0; i < tracks.size(); ++i) {
        const std::string at = fmt::format("{}: ssffTrackDefinitions[{}]", where, i);
        EmuSsffTrackDef t;
        t.name = stringField(tracks[i], "name", at);
        t.columnName = stringField(tracks[i], "columnName", at);
        // The manual spells it fileExtention; real files use fileExtension.
        t.fileExtension = tracks[i].contains("fileExtension")
                              ? stringField(tracks[i], "fileExtension", at)
                              : stringField(tracks[i], "fileExtention", at);
        config.ssffTracks.push_back(std::move(t));
    }
    std::set<std::string> levelNames;
    const json& levels = arrayField(doc, "levelDefinitions", where);
    for (std::size_t i = 0; i < levels.size(); ++i) {
        const std::string at = fmt::format("{}: levelDefinitions[{}]", where, i);
        schema::LevelDef level;
        level.name = stringField(levels[i], "name", at);
        const std::string type = stringField(levels[i], "type", at);
        const auto levelType = schema::levelTypeFromName(type);
        if (!levelType)
            throw Error(ErrorKind::kParse, at,
                        fmt::format("unknown level type '{}' (ITEM, SEGMENT or EVENT)", type));
        level.type = *levelType;
        if (level.name.empty() || !levelNames.insert(level.name).second) {
            throw Error(ErrorKind::kInvalidArgument, at,
                        fmt::format("level name '{}' is empty or repeats", level.name));
        }
        const json& attrs = arrayField(levels[i], "attributeDefinitions", at);
        for (std::size_t k = 0; k < attrs.size(); ++k) {
            const std::string aat = fmt::format("{}.attributeDefinitions[{}]", at, k);
            schema::AttributeDef attr;
            attr.name = stringField(attrs[k], "name", aat);
            attr.legalLabels =
                stringArray(arrayField(attrs[k], "legalLabels", aat, false), aat + ".legalLabels");
            attr.labelGroups = labelGroups(arrayField(attrs[k], "labelGroups", aat, false), aat);
            level.attributes.push_back(std::move(attr));
        }
        if (level.attributes.empty() || level.attributes[0].name != level.name) {
            throw Error(ErrorKind::kInvalidArgument, at,
                        fmt::format("the first attributeDefinition of level {} must be named {}",
                                    level.name, level.name));
        }
        config.hierarchy.levels.push_back(std::move(level));
    }
    const json& links = arrayField(doc, "linkDefinitions", where, false);
    for (std::size_t i = 0; i < links.size(); ++i) {
        const std::string at = fmt::format("{}: linkDefinitions[{}]", where, i);
        schema::LinkDef link;
        const std::string type = stringField(links[i], "type", at);
        const auto linkType = schema::linkTypeFromName(type);
        if (!linkType)
            throw Error(ErrorKind::kParse, at, fmt::format("unknown link type '{}'", type));
        link.type = *linkType;
        link.superLevel = stringField(links[i], "superlevelName", at);
        link.subLevel = stringField(links[i], "sublevelName", at);
        for (const std::string* l : {&link.superLevel, &link.subLevel}) {
            if (!levelNames.count(*l))
                throw Error(ErrorKind::kInvalidArgument, at,
                            fmt::format("links undefined level '{}'", *l));
        }
        config.hierarchy.links.push_back(std::move(link));
    }
    config.hierarchy.labelGroups =
        labelGroups(arrayField(doc, "labelGroups", where, false), where + ": ");
    if (auto it = doc.find("EMUwebAppConfig"); it != doc.end()) config.webAppConfig = it->dump();
    return config;
}

EmuDbConfig readEmuDbConfig(const fs::path& path) {
    return parseEmuDbConfig(readTextFile(path), path.string());
}

EmuBundleAnnotation parseEmuAnnotation(std::string_view text,
                                       const std::string& where,
                                       const schema::HierarchyDef& hierarchy) {
    const json doc = parseJson(text, where);
    EmuBundleAnnotation out;
    out.name = stringField(doc, "name", where);
    out.annotates = optionalString(doc, "annotates", where);
    const json& rate = field(doc, "sampleRate", where);
    if (!rate.is_number() || !(rate.get<double>() > 0))
        throw Error(ErrorKind::kParse, where, "\"sampleRate\" is not a positive number");
    out.sampleRate = rate.get<double>();
    std::unordered_set<std::int64_t> ids;
    std::vector<schema::Item>& items = out.annotation.items;
    const json& levels = arrayField(doc, "levels", where);
    for (std::size_t i = 0; i < levels.size(); ++i) {
        const std::string lat = fmt::format("{}: levels[{}]", where, i);
        const std::string name = stringField(levels[i], "name", lat);
        const schema::LevelDef* def = hierarchy.findLevel(name);
        if (!def)
            throw Error(ErrorKind::kParse, lat,
                        fmt::format("level {} is not defined in the DBconfig", name));
        const std::string type = stringField(levels[i], "type", lat);
        if (type != schema::levelTypeName(def->type)) {
            throw Error(ErrorKind::kParse, lat,
                        fmt::format("level {} has type {}, but the DBconfig says {}", name, type,
                                    schema::levelTypeName(def->type)));
        }
        const json& jitems = arrayField(levels[i], "items", lat);
        std::int64_t seq = 0;
        for (std::size_t k = 0; k < jitems.size(); ++k) {
            const json& j = jitems[k];
            std::string at = fmt::format("{}.items[{}]", lat, k);
            schema::Item item;
            item.level = name;
            item.seqIdx = seq++;
            item.localId = intField(j, "id", at);
            at += fmt::format(" (id {})", item.localId);
            if (!ids.insert(item.localId).second)
                throw Error(ErrorKind::kParse, at, "item id repeats");
            if (def->type == schema::LevelType::kSegment) {
                item.sampleStart = intField(j, "sampleStart", at);
                item.sampleDur = intField(j, "sampleDur", at);
                if (*item.sampleStart < 0 || *item.sampleDur < 0) {
                    throw Error(ErrorKind::kParse, at,
                                fmt::format("negative sampleStart {} or sampleDur {}",
                                            *item.sampleStart, *item.sampleDur));
                }
            } else if (def->type == schema::LevelType::kEvent) {
                item.samplePoint = intField(j, "samplePoint", at);
                if (*item.samplePoint < 0)
                    throw Error(ErrorKind::kParse, at,
                                fmt::format("negative samplePoint {}", *item.samplePoint));
            }
            const json& labels = arrayField(j, "labels", at);
            for (std::size_t m = 0; m < labels.size(); ++m) {
                const std::string bat = fmt::format("{}.labels[{}]", at, m);
                schema::Label label{stringField(labels[m], "name", bat),
                                    stringField(labels[m], "value", bat)};
                const bool known = std::any_of(
                    def->attributes.begin(), def->attributes.end(),
                    [&](const schema::AttributeDef& a) { return a.name == label.attribute; });
                if (!known)
                    throw Error(ErrorKind::kParse, bat,
                                fmt::format("attribute {} is not defined for level {}",
                                            label.attribute, name));
                item.labels.push_back(std::move(label));
            }
            items.push_back(std::move(item));
        }
    }
    const json& links = arrayField(doc, "links", where, false);
    for (std::size_t i = 0; i < links.size(); ++i) {
        const std::string at = fmt::format("{}: links[{}]", where, i);
        schema::Link link{intField(links[i], "fromID", at), intField(links[i], "toID", at),
                          optionalString(links[i], "label", at)};
        for (std::int64_t id : {link.fromId, link.toId}) {
            if (!ids.count(id))
                throw Error(ErrorKind::kParse, at,
                            fmt::format("links to id {}, which no item has", id));
        }
        out.annotation.links.push_back(std::move(link));
    }
    return out;
}

EmuBundleAnnotation readEmuAnnotation(const fs::path& path, const schema::HierarchyDef& hierarchy) {
    return parseEmuAnnotation(readTextFile(path), path.string(), hierarchy);
}

std::string emuDbConfigJson(const EmuDbConfig& config) {
    ordered_json doc;
    doc["name"] = config.name;
    doc["UUID"] = config.uuid;
    doc["mediafileExtension"] = config.mediaExtension;
    ordered_json tracks = ordered_json::array();
    for (const auto& t : config.ssffTracks) {
        tracks.push_back(
            {{"name", t.name}, {"columnName", t.columnName}, {"fileExtension", t.fileExtension}});
    }
    doc["ssffTrackDefinitions"] = tracks;
    ordered_json levels = ordered_json::array();
    for (const auto& l : config.hierarchy.levels) {
        ordered_json attrs = ordered_json::array();
        for (const auto& a : l.attributes) {
            ordered_json attr = {{"name", a.name}, {"type", "STRING"}};
            if (!a.labelGroups.empty()) attr["labelGroups"] = labelGroupsJson(a.labelGroups);
            if (!a.legalLabels.empty()) attr["legalLabels"] = a.legalLabels;
            attrs.push_back(attr);
        }
        levels.push_back({{"name", l.name},
                          {"type", schema::levelTypeName(l.type)},
                          {"attributeDefinitions", attrs}});
    }
    doc["levelDefinitions"] = levels;
    ordered_json links = ordered_json::array();
    for (const auto& k : config.hierarchy.links) {
        links.push_back({{"type", schema::linkTypeName(k.type)},
                         {"superlevelName", k.superLevel},
                         {"sublevelName", k.subLevel}});
    }
    doc["linkDefinitions"] = links;
    if (!config.hierarchy.labelGroups.empty())
        doc["labelGroups"] = labelGroupsJson(config.hierarchy.labelGroups);
    doc["EMUwebAppConfig"] = config.webAppConfig.empty() ? defaultWebAppConfig(config.hierarchy)
                                                         : ordered_json::parse(config.webAppConfig);
    return doc.dump(2) + "\n";
}

std::string emuAnnotationJson(const EmuBundleAnnotation& bundle,
                              const schema::HierarchyDef& hierarchy) {
    std::map<std::string, std::vector<const schema::Item*>> byLevel;
    for (const schema::Item& item : bundle.annotation.items) byLevel[item.level].push_back(&item);
    ordered_json levels = ordered_json::array();
    for (const schema::LevelDef& def : hierarchy.levels) {
        std::vector<const schema::Item*>& items = byLevel[def.name];
        std::stable_sort(items.begin(), items.end(),
                         [](auto* a, auto* b) { return a->seqIdx < b->seqIdx; });
        ordered_json jitems = ordered_json::array();
        for (const schema::Item* item : items) {
            ordered_json j;
            j["id"] = item->localId;
            if (def.type == schema::LevelType::kSegment) {
                j["sampleStart"] = item->sampleStart.value_or(0);
                j["sampleDur"] = item->sampleDur.value_or(0);
            } else if (def.type == schema::LevelType::kEvent) {
                j["samplePoint"] = item->samplePoint.value_or(0);
            }
            ordered_json labels = ordered_json::array();
            for (const schema::AttributeDef& a : def.attributes) {
                const std::string* value = item->label(a.name);
                labels.push_back({{"name", a.name}, {"value", value ? *value : std::string()}});
            }
            j["labels"] = labels;
            jitems.push_back(std::move(j));
        }
        levels.push_back(
            {{"name", def.name}, {"type", schema::levelTypeName(def.type)}, {"items", jitems}});
    }
    ordered_json links = ordered_json::array();
    for (const schema::Link& l : bundle.annotation.links) {
        ordered_json j = {{"fromID", l.fromId}, {"toID", l.toId}};
        if (!l.label.empty()) j["label"] = l.label;
        links.push_back(j);
    }
    ordered_json doc;
    doc["name"] = bundle.name;
    doc["annotates"] = bundle.annotates;
    // emuR writes whole rates as integers (20000, not 20000.0).
    if (bundle.sampleRate == static_cast<double>(static_cast<std::int64_t>(bundle.sampleRate))) {
        doc["sampleRate"] = static_cast<std::int64_t>(bundle.sampleRate);
    } else {
        doc["sampleRate"] = bundle.sampleRate;
    }
    doc["levels"] = levels;
    doc["links"] = links;
    return doc.dump(2) + "\n";
}

}  // namespace prosodb::importers
