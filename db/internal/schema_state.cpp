// db/internal/schema_state.cpp: schema-edit states as JSON, and their data in annotations.
#include "db/internal/schema_state.h"

#include <algorithm>
#include <map>

#include <fmt/format.h>

#include "schema/error.h"

namespace prosodb::db::internal {

using nlohmann::json;
using schema::Error;
using schema::ErrorKind;

namespace {

json schemaGroupsJson(const std::vector<schema::LabelGroup>& groups) {
    json out = json::array();
    for (const auto& g : groups) out.push_back({{"name", g.name}, {"values", g.values}});
    return out;
}

std::vector<schema::LabelGroup> schemaGroupsFrom(const json& j) {
    std::vector<schema::LabelGroup> out;
    if (!j.is_array()) return out;
    for (const json& g : j)
        out.push_back(
            {g.at("name").get<std::string>(), g.at("values").get<std::vector<std::string>>()});
    return out;
}

[[noreturn]] void schemaConflict(const std::string& where, const std::string& message) {
    throw Error(ErrorKind::kConflict, where,
                message + "; the bundle has changed since the schema edit");
}

bool sameLink(const schema::Link& a, const schema::Link& b) {
    return a.fromId == b.fromId && a.toId == b.toId;
}

}  // namespace

json definitionsJson(const schema::HierarchyDef& def) {
    json levels = json::array();
    for (const schema::LevelDef& l : def.levels) {
        json attributes = json::array();
        for (const schema::AttributeDef& a : l.attributes) {
            json attribute = {{"name", a.name}, {"type", "STRING"}};
            if (!a.legalLabels.empty()) attribute["legalLabels"] = a.legalLabels;
            if (!a.labelGroups.empty()) attribute["labelGroups"] = schemaGroupsJson(a.labelGroups);
            attributes.push_back(std::move(attribute));
        }
        levels.push_back({{"name", l.name},
                          {"type", schema::levelTypeName(l.type)},
                          {"attributeDefinitions", std::move(attributes)}});
    }
    json links = json::array();
    for (const schema::LinkDef& k : def.links) {
        links.push_back({{"type", schema::linkTypeName(k.type)},
                         {"superlevelName", k.superLevel},
                         {"sublevelName", k.subLevel}});
    }
    return {{"levelDefinitions", std::move(levels)},
            {"linkDefinitions", std::move(links)},
            {"labelGroups", schemaGroupsJson(def.labelGroups)}};
}

schema::HierarchyDef definitionsFromJson(const json& j, const std::string& where) {
    try {
        schema::HierarchyDef def;
        for (const json& l : j.at("levelDefinitions")) {
            schema::LevelDef level;
            level.name = l.at("name").get<std::string>();
            const auto type = schema::levelTypeFromName(l.at("type").get<std::string>());
            if (!type) throw Error(ErrorKind::kCorrupt, where, "an unknown level type");
            level.type = *type;
            for (const json& a : l.at("attributeDefinitions")) {
                schema::AttributeDef attribute;
                attribute.name = a.at("name").get<std::string>();
                if (a.contains("legalLabels"))
                    attribute.legalLabels = a["legalLabels"].get<std::vector<std::string>>();
                if (a.contains("labelGroups"))
                    attribute.labelGroups = schemaGroupsFrom(a["labelGroups"]);
                level.attributes.push_back(std::move(attribute));
            }
            def.levels.push_back(std::move(level));
        }
        for (const json& k : j.at("linkDefinitions")) {
            const auto type = schema::linkTypeFromName(k.at("type").get<std::string>());
            if (!type) throw Error(ErrorKind::kCorrupt, where, "an unknown link type");
            def.links.push_back({k.at("superlevelName").get<std::string>(),
                                 k.at("sublevelName").get<std::string>(), *type});
        }
        def.labelGroups = schemaGroupsFrom(j.value("labelGroups", json::array()));
        return def;
    } catch (const json::exception& e) {
        throw Error(ErrorKind::kCorrupt, where,
                    fmt::format("the logged definitions are malformed: {}", e.what()));
    }
}

json bundleDataJson(const std::vector<BundleData>& data) {
    json out = json::array();
    for (const BundleData& d : data) {
        json items = json::array();
        for (const schema::Item& i : d.items) {
            json item = {{"level", i.level}, {"id", i.localId}, {"seq", i.seqIdx}};
            if (i.sampleStart) item["start"] = *i.sampleStart;
            if (i.sampleDur) item["dur"] = *i.sampleDur;
            if (i.samplePoint) item["point"] = *i.samplePoint;
            if (i.confidence) item["confidence"] = *i.confidence;
            json labels = json::object();
            for (const schema::Label& l : i.labels) labels[l.attribute] = l.value;
            item["labels"] = std::move(labels);
            items.push_back(std::move(item));
        }
        json labels = json::array();
        for (const auto& [id, l] : d.labels) labels.push_back({id, l.attribute, l.value});
        json links = json::array();
        for (const schema::Link& l : d.links) links.push_back({l.fromId, l.toId, l.label});
        out.push_back({{"bundle", d.bundleId},
                       {"items", std::move(items)},
                       {"labels", std::move(labels)},
                       {"links", std::move(links)}});
    }
    return out;
}

std::vector<BundleData> bundleDataFromJson(const json& j, const std::string& where) {
    std::vector<BundleData> out;
    if (j.is_null()) return out;
    try {
        for (const json& d : j) {
            BundleData data;
            data.bundleId = d.at("bundle").get<std::int64_t>();
            for (const json& i : d.at("items")) {
                schema::Item item;
                item.level = i.at("level").get<std::string>();
                item.localId = i.at("id").get<std::int64_t>();
                item.seqIdx = i.at("seq").get<std::int64_t>();
                if (i.contains("start")) item.sampleStart = i["start"].get<std::int64_t>();
                if (i.contains("dur")) item.sampleDur = i["dur"].get<std::int64_t>();
                if (i.contains("point")) item.samplePoint = i["point"].get<std::int64_t>();
                if (i.contains("confidence")) item.confidence = i["confidence"].get<double>();
                for (auto it = i.at("labels").begin(); it != i.at("labels").end(); ++it)
                    item.labels.push_back({it.key(), it.value().get<std::string>()});
                data.items.push_back(std::move(item));
            }
            for (const json& l : d.at("labels")) {
                data.labels.push_back({l.at(0).get<std::int64_t>(),
                                       {l.at(1).get<std::string>(), l.at(2).get<std::string>()}});
            }
            for (const json& l : d.at("links")) {
                data.links.push_back({l.at(0).get<std::int64_t>(), l.at(1).get<std::int64_t>(),
                                      l.at(2).get<std::string>()});
            }
            out.push_back(std::move(data));
        }
    } catch (const json::exception& e) {
        throw Error(ErrorKind::kCorrupt, where,
                    fmt::format("the logged annotation data is malformed: {}", e.what()));
    }
    return out;
}

void removeBundleData(schema::Annotation& a, const BundleData& d, const std::string& where) {
    for (const schema::Item& gone : d.items) {
        const auto it = std::find_if(a.items.begin(), a.items.end(), [&](const schema::Item& i) {
            return i.localId == gone.localId && i.level == gone.level;
        });
        if (it == a.items.end())
            schemaConflict(where, fmt::format("{} item {} is missing", gone.level, gone.localId));
        a.items.erase(it);
        std::erase_if(a.links, [&](const schema::Link& l) {
            return l.fromId == gone.localId || l.toId == gone.localId;
        });
    }
    for (const auto& entry : d.labels) {
        // Named copies, since clang before 16 cannot capture structured bindings.
        const auto id = entry.first;
        const schema::Label& label = entry.second;
        const auto item = std::find_if(a.items.begin(), a.items.end(),
                                       [&](const schema::Item& i) { return i.localId == id; });
        const auto removed =
            item == a.items.end() ? 0 : std::erase_if(item->labels, [&](const schema::Label& l) {
                return l.attribute == label.attribute && l.value == label.value;
            });
        if (removed == 0)
            schemaConflict(where, fmt::format("item {} has no label {} '{}'", id, label.attribute,
                                              label.value));
    }
    for (const schema::Link& link : d.links) {
        // Links of removed items went with them.
        const bool ofItem = std::any_of(d.items.begin(), d.items.end(), [&](const auto& i) {
            return i.localId == link.fromId || i.localId == link.toId;
        });
        if (ofItem) continue;
        if (std::erase_if(a.links, [&](const auto& l) { return sameLink(l, link); }) == 0)
            schemaConflict(where,
                           fmt::format("the link {} -> {} is missing", link.fromId, link.toId));
    }
}

void addBundleData(schema::Annotation& a, const BundleData& d, const std::string& where) {
    std::map<std::string, std::vector<schema::Item>> byLevel;
    std::vector<std::string> order;
    for (schema::Item& i : a.items) {
        if (!byLevel.count(i.level)) order.push_back(i.level);
        byLevel[i.level].push_back(std::move(i));
    }
    std::vector<schema::Item> added = d.items;
    std::sort(added.begin(), added.end(),
              [](const auto& x, const auto& y) { return x.seqIdx < y.seqIdx; });
    for (schema::Item& item : added) {
        for (const auto& [level, items] : byLevel) {
            for (const schema::Item& i : items) {
                if (i.localId == item.localId)
                    schemaConflict(where, fmt::format("an item {} exists already", item.localId));
            }
        }
        if (!byLevel.count(item.level)) order.push_back(item.level);
        std::vector<schema::Item>& items = byLevel[item.level];
        const auto at = std::min<std::size_t>(static_cast<std::size_t>(item.seqIdx), items.size());
        items.insert(items.begin() + static_cast<std::ptrdiff_t>(at), std::move(item));
    }
    a.items.clear();
    for (const std::string& level : order) {
        for (schema::Item& i : byLevel[level]) a.items.push_back(std::move(i));
    }
    for (const auto& entry : d.labels) {
        const auto id = entry.first;
        const schema::Label& label = entry.second;
        const auto item = std::find_if(a.items.begin(), a.items.end(),
                                       [&](const schema::Item& i) { return i.localId == id; });
        if (item == a.items.end()) schemaConflict(where, fmt::format("item {} is missing", id));
        if (item->label(label.attribute))
            schemaConflict(where,
                           fmt::format("item {} has a label {} already", id, label.attribute));
        item->labels.push_back(label);
    }
    for (const schema::Link& link : d.links) {
        if (std::any_of(a.links.begin(), a.links.end(),
                        [&](const auto& l) { return sameLink(l, link); }))
            schemaConflict(where,
                           fmt::format("the link {} -> {} exists already", link.fromId, link.toId));
        a.links.push_back(link);
    }
}

}  // namespace prosodb::db::internal
