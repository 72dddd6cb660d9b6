// db/schema_editor.cpp: schema commands as before/after definitions plus the data one side
// holds, replayed in place.
#include "db/schema_editor.h"

#include <algorithm>
#include <array>
#include <map>
#include <optional>
#include <set>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "db/corpus.h"
#include "db/edit_log.h"
#include "db/hierarchy_store.h"
#include "db/internal/schema_state.h"
#include "db/session_store.h"
#include "db/transaction.h"
#include "schema/error.h"

namespace prosodb::db {

using internal::BundleData;
using nlohmann::json;
using schema::Error;
using schema::ErrorKind;
using schema::RowId;

namespace {

constexpr std::array<const char*, 12> kSchemaOperations = {
    "add-level",        "rename-level",     "remove-level",       "add-attribute",
    "rename-attribute", "remove-attribute", "add-link",           "remove-link",
    "set-legal-labels", "add-label-group",  "remove-label-group", "autobuild-links"};

// Characters EQL or LEVEL:ATTRIBUTE arguments give a meaning of their own.
constexpr const char* kReservedCharacters = "=!~&^#->|[](),:\"' \t\n";

schema::LevelDef* levelIn(schema::HierarchyDef& def, const std::string& name) {
    auto it = std::find_if(def.levels.begin(), def.levels.end(),
                           [&](const auto& l) { return l.name == name; });
    return it == def.levels.end() ? nullptr : &*it;
}

schema::LevelDef& requireLevel(schema::HierarchyDef& def,
                               const std::string& name,
                               const std::string& where) {
    schema::LevelDef* level = levelIn(def, name);
    if (!level) {
        std::string names;
        for (const auto& l : def.levels) names += (names.empty() ? "" : ", ") + l.name;
        throw Error(ErrorKind::kNotFound, where,
                    fmt::format("no level {} (the levels are: {})", name, names));
    }
    return *level;
}

schema::AttributeDef& requireAttribute(schema::LevelDef& level,
                                       const std::string& name,
                                       const std::string& where) {
    const std::string wanted = name.empty() ? level.name : name;
    auto it = std::find_if(level.attributes.begin(), level.attributes.end(),
                           [&](const auto& a) { return a.name == wanted; });
    if (it == level.attributes.end()) {
        throw Error(ErrorKind::kNotFound, where,
                    fmt::format("level {} has no attribute {}", level.name, wanted));
    }
    return *it;
}

// Level and attribute names share one space: EQL names an attribute without its level.
void requireNewName(const schema::HierarchyDef& def,
                    const std::string& name,
                    const std::string& where) {
    if (name.empty()) throw Error(ErrorKind::kInvalidArgument, where, "a name must not be empty");
    if (name.find_first_of(kReservedCharacters) != std::string::npos) {
        throw Error(ErrorKind::kInvalidArgument, where,
                    fmt::format("name '{}' holds a space, quote or one of =!~&^#->|[](),: which "
                                "EQL queries could not name",
                                name));
    }
    for (const auto& l : def.levels) {
        if (l.name == name)
            throw Error(ErrorKind::kConflict, where,
                        fmt::format("a level {} exists already", name));
        for (const auto& a : l.attributes) {
            if (a.name == name) {
                throw Error(ErrorKind::kConflict, where,
                            fmt::format("{} is an attribute of level {} already (EQL names "
                                        "attributes without their level, so names are unique)",
                                        name, l.name));
            }
        }
    }
}

std::optional<std::pair<std::int64_t, std::int64_t>> schemaSpan(const schema::Item& i) {
    if (i.sampleStart && i.sampleDur)
        return std::pair(*i.sampleStart, *i.sampleStart + *i.sampleDur);
    if (i.samplePoint) return std::pair(*i.samplePoint, *i.samplePoint);
    if (i.derivedStart && i.derivedEnd) return std::pair(*i.derivedStart, *i.derivedEnd);
    return std::nullopt;
}

std::string itemLevelOf(const schema::Annotation& a, std::int64_t localId) {
    for (const auto& i : a.items) {
        if (i.localId == localId) return i.level;
    }
    return {};
}

json stateOf(const schema::HierarchyDef& def, const std::vector<BundleData>& data = {}) {
    json state = {{"definitions", internal::definitionsJson(def)}};
    if (!data.empty()) state["data"] = internal::bundleDataJson(data);
    return state;
}

std::string plural(std::size_t n, const char* one, const char* many) {
    return fmt::format("{} {}", n, n == 1 ? one : many);
}

}  // namespace

SchemaEditor::SchemaEditor(Corpus& corpus, std::string user)
    : m_corpus(corpus), m_user(std::move(user)) {
    if (m_user.empty())
        throw Error(ErrorKind::kInvalidArgument, "schema", "a schema edit needs a user name");
}

bool SchemaEditor::isSchemaOperation(const std::string& operation) {
    return std::find(kSchemaOperations.begin(), kSchemaOperations.end(), operation) !=
           kSchemaOperations.end();
}

namespace {

// Makes `target` hold where `expected` holds now: the data only expected has goes, renames
// happen, the definitions become target's, and the data only target has comes.
void replaySchemaStates(Corpus& corpus,
                        const json& expected,
                        const json& target,
                        const std::string& where) {
    HierarchyStore& store = corpus.hierarchy();
    if (internal::definitionsJson(store.definitions()) != expected.at("definitions")) {
        throw Error(ErrorKind::kConflict, where,
                    "the corpus's definitions have changed since this edit; undo the later "
                    "schema edits first");
    }
    const auto bundleWhere = [&](std::int64_t id) {
        const schema::Bundle b = corpus.sessions().bundle(id);
        return fmt::format("{}: bundle {}/{}", where, b.sessionName, b.name);
    };
    for (const BundleData& d :
         internal::bundleDataFromJson(expected.value("data", json()), where)) {
        schema::Annotation a = store.readAnnotation(d.bundleId);
        internal::removeBundleData(a, d, bundleWhere(d.bundleId));
        store.writeAnnotation(d.bundleId, a);
    }
    if (expected.contains("name") && target.contains("name")) {
        const json& from = expected["name"];
        const json& to = target["name"];
        if (from.contains("attribute")) {
            store.renameAttribute(from.at("level").get<std::string>(),
                                  from.at("attribute").get<std::string>(),
                                  to.at("attribute").get<std::string>());
        } else {
            store.renameLevel(from.at("level").get<std::string>(),
                              to.at("level").get<std::string>());
        }
    }
    store.reconcileDefinitions(internal::definitionsFromJson(target.at("definitions"), where));
    for (const BundleData& d : internal::bundleDataFromJson(target.value("data", json()), where)) {
        schema::Annotation a = store.readAnnotation(d.bundleId);
        internal::addBundleData(a, d, bundleWhere(d.bundleId));
        store.writeAnnotation(d.bundleId, a);
    }
}

SchemaChange commitChange(Corpus& corpus,
                          Transaction& transaction,
                          const std::string& user,
                          const std::string& operation,
                          const json& before,
                          json after,
                          const std::string& summary,
                          const std::string& where) {
    after["summary"] = summary;
    try {
        replaySchemaStates(corpus, before, after, where);
    } catch (const Error& e) {
        throw e.within(where);
    }
    corpus.editLog().discardUndone();
    schema::EditRecord r;
    r.user = user;
    r.operation = operation;
    r.before = before.dump();
    r.after = after.dump();
    const RowId id = corpus.editLog().append(r);
    transaction.commit();
    return {id, summary, 0};
}

}  // namespace

void SchemaEditor::replay(const schema::EditRecord& record, bool undo) {
    const std::string where = fmt::format("edit {} ({})", record.id, record.operation);
    json before, after;
    try {
        before = json::parse(record.before);
        after = json::parse(record.after);
    } catch (const json::exception&) {
        throw Error(ErrorKind::kCorrupt, where, "its before or after is not JSON");
    }
    replaySchemaStates(m_corpus, undo ? after : before, undo ? before : after, where);
}

SchemaChange SchemaEditor::addLevel(const std::string& name, schema::LevelType type) {
    const std::string where = "schema add-level " + name;
    Transaction t = m_corpus.transaction();
    const schema::HierarchyDef def = m_corpus.hierarchy().definitions();
    requireNewName(def, name, where);
    schema::HierarchyDef after = def;
    after.levels.push_back({name, type, {{name, {}, {}}}});
    return commitChange(m_corpus, t, m_user, "add-level", stateOf(def), stateOf(after),
                        fmt::format("added {} level {}", schema::levelTypeName(type), name), where);
}

SchemaChange SchemaEditor::renameLevel(const std::string& from, const std::string& to) {
    const std::string where = fmt::format("schema rename-level {} {}", from, to);
    Transaction t = m_corpus.transaction();
    const schema::HierarchyDef def = m_corpus.hierarchy().definitions();
    schema::HierarchyDef after = def;
    schema::LevelDef& level = requireLevel(after, from, where);
    requireNewName(def, to, where);
    level.name = to;
    level.attributes[0].name = to;
    for (schema::LinkDef& link : after.links) {
        if (link.superLevel == from) link.superLevel = to;
        if (link.subLevel == from) link.subLevel = to;
    }
    json before = stateOf(def);
    before["name"] = {{"level", from}};
    json next = stateOf(after);
    next["name"] = {{"level", to}};
    return commitChange(m_corpus, t, m_user, "rename-level", before, next,
                        fmt::format("renamed level {} to {}", from, to), where);
}

SchemaChange SchemaEditor::removeLevel(const std::string& name, bool force) {
    const std::string where = "schema remove-level " + name;
    Transaction t = m_corpus.transaction();
    const schema::HierarchyDef def = m_corpus.hierarchy().definitions();
    schema::HierarchyDef after = def;
    requireLevel(after, name, where);
    std::vector<BundleData> data;
    std::size_t items = 0, links = 0;
    for (const schema::Bundle& b : m_corpus.sessions().bundles()) {
        if (m_corpus.hierarchy().items(b.id, name).empty()) continue;
        const schema::Annotation a = m_corpus.hierarchy().readAnnotation(b.id);
        BundleData d;
        d.bundleId = b.id;
        for (const schema::Item& i : a.items) {
            if (i.level == name) d.items.push_back(i);
        }
        for (const schema::Link& l : a.links) {
            if (itemLevelOf(a, l.fromId) == name || itemLevelOf(a, l.toId) == name)
                d.links.push_back(l);
        }
        items += d.items.size();
        links += d.links.size();
        data.push_back(std::move(d));
    }
    if (items > 0 && !force) {
        throw Error(
            ErrorKind::kConflict, where,
            fmt::format("level {} holds {} and {} in {}; remove-level --force deletes "
                        "them with the level",
                        name, plural(items, "item", "items"), plural(links, "link", "links"),
                        plural(data.size(), "bundle", "bundles")));
    }
    std::erase_if(after.levels, [&](const auto& l) { return l.name == name; });
    const std::size_t definitions = std::erase_if(
        after.links, [&](const auto& l) { return l.superLevel == name || l.subLevel == name; });
    return commitChange(m_corpus, t, m_user, "remove-level", stateOf(def, data), stateOf(after),
                        fmt::format("removed level {} with {}, {} and {}", name,
                                    plural(items, "item", "items"), plural(links, "link", "links"),
                                    plural(definitions, "link definition", "link definitions")),
                        where);
}

SchemaChange SchemaEditor::addAttribute(const std::string& levelName, const std::string& name) {
    const std::string where = fmt::format("schema add-attribute {} {}", levelName, name);
    Transaction t = m_corpus.transaction();
    const schema::HierarchyDef def = m_corpus.hierarchy().definitions();
    schema::HierarchyDef after = def;
    schema::LevelDef& level = requireLevel(after, levelName, where);
    requireNewName(def, name, where);
    level.attributes.push_back({name, {}, {}});
    return commitChange(m_corpus, t, m_user, "add-attribute", stateOf(def), stateOf(after),
                        fmt::format("added attribute {} to level {}", name, levelName), where);
}

SchemaChange SchemaEditor::renameAttribute(const std::string& levelName,
                                           const std::string& from,
                                           const std::string& to) {
    const std::string where = fmt::format("schema rename-attribute {} {} {}", levelName, from, to);
    Transaction t = m_corpus.transaction();
    const schema::HierarchyDef def = m_corpus.hierarchy().definitions();
    schema::HierarchyDef after = def;
    schema::LevelDef& level = requireLevel(after, levelName, where);
    schema::AttributeDef& attribute = requireAttribute(level, from, where);
    if (&attribute == &level.attributes[0]) {
        throw Error(ErrorKind::kInvalidArgument, where,
                    fmt::format("{} is the level's own attribute and bears its name; use "
                                "rename-level",
                                from));
    }
    requireNewName(def, to, where);
    attribute.name = to;
    json before = stateOf(def);
    before["name"] = {{"level", levelName}, {"attribute", from}};
    json next = stateOf(after);
    next["name"] = {{"level", levelName}, {"attribute", to}};
    return commitChange(m_corpus, t, m_user, "rename-attribute", before, next,
                        fmt::format("renamed attribute {} of level {} to {}", from, levelName, to),
                        where);
}

SchemaChange SchemaEditor::removeAttribute(const std::string& levelName,
                                           const std::string& name,
                                           bool force) {
    const std::string where = fmt::format("schema remove-attribute {} {}", levelName, name);
    Transaction t = m_corpus.transaction();
    const schema::HierarchyDef def = m_corpus.hierarchy().definitions();
    schema::HierarchyDef after = def;
    schema::LevelDef& level = requireLevel(after, levelName, where);
    const schema::AttributeDef& attribute = requireAttribute(level, name, where);
    if (&attribute == &level.attributes[0]) {
        throw Error(ErrorKind::kInvalidArgument, where,
                    fmt::format("{} is the level's own attribute; remove-level removes it", name));
    }
    std::vector<BundleData> data;
    std::size_t labels = 0;
    for (const schema::Bundle& b : m_corpus.sessions().bundles()) {
        BundleData d;
        d.bundleId = b.id;
        for (const schema::Item& i : m_corpus.hierarchy().items(b.id, levelName)) {
            if (const std::string* v = i.label(name)) d.labels.push_back({i.localId, {name, *v}});
        }
        labels += d.labels.size();
        if (!d.empty()) data.push_back(std::move(d));
    }
    if (labels > 0 && !force) {
        throw Error(ErrorKind::kConflict, where,
                    fmt::format("attribute {} holds {} in {}; remove-attribute --force deletes "
                                "them with it",
                                name, plural(labels, "label", "labels"),
                                plural(data.size(), "bundle", "bundles")));
    }
    std::erase_if(level.attributes, [&](const auto& a) { return a.name == name; });
    return commitChange(m_corpus, t, m_user, "remove-attribute", stateOf(def, data), stateOf(after),
                        fmt::format("removed attribute {} of level {} with {}", name, levelName,
                                    plural(labels, "label", "labels")),
                        where);
}

SchemaChange SchemaEditor::addLink(const std::string& superLevel,
                                   const std::string& subLevel,
                                   schema::LinkType type) {
    const std::string where = fmt::format("schema add-link {} {}", superLevel, subLevel);
    Transaction t = m_corpus.transaction();
    const schema::HierarchyDef def = m_corpus.hierarchy().definitions();
    schema::HierarchyDef after = def;
    requireLevel(after, superLevel, where);
    requireLevel(after, subLevel, where);
    after.links.push_back({superLevel, subLevel, type});
    HierarchyStore::validate(after, where);
    return commitChange(
        m_corpus, t, m_user, "add-link", stateOf(def), stateOf(after),
        fmt::format("added {} link {} -> {}", schema::linkTypeName(type), superLevel, subLevel),
        where);
}

SchemaChange SchemaEditor::removeLink(const std::string& superLevel,
                                      const std::string& subLevel,
                                      bool force) {
    const std::string where = fmt::format("schema remove-link {} {}", superLevel, subLevel);
    Transaction t = m_corpus.transaction();
    const schema::HierarchyDef def = m_corpus.hierarchy().definitions();
    schema::HierarchyDef after = def;
    const std::size_t removed = std::erase_if(after.links, [&](const auto& l) {
        return l.superLevel == superLevel && l.subLevel == subLevel;
    });
    if (removed == 0) {
        throw Error(ErrorKind::kNotFound, where,
                    fmt::format("no link definition {} -> {}", superLevel, subLevel));
    }
    std::vector<BundleData> data;
    std::size_t links = 0;
    for (const schema::Bundle& b : m_corpus.sessions().bundles()) {
        if (m_corpus.hierarchy().items(b.id, subLevel).empty()) continue;
        const schema::Annotation a = m_corpus.hierarchy().readAnnotation(b.id);
        BundleData d;
        d.bundleId = b.id;
        for (const schema::Link& l : a.links) {
            if (itemLevelOf(a, l.fromId) == superLevel && itemLevelOf(a, l.toId) == subLevel)
                d.links.push_back(l);
        }
        links += d.links.size();
        if (!d.empty()) data.push_back(std::move(d));
    }
    if (links > 0 && !force) {
        throw Error(ErrorKind::kConflict, where,
                    fmt::format("{} -> {} holds {} in {}; remove-link --force deletes them",
                                superLevel, subLevel, plural(links, "link", "links"),
                                plural(data.size(), "bundle", "bundles")));
    }
    return commitChange(m_corpus, t, m_user, "remove-link", stateOf(def, data), stateOf(after),
                        fmt::format("removed link {} -> {} with {}", superLevel, subLevel,
                                    plural(links, "link", "links")),
                        where);
}

SchemaChange SchemaEditor::setLegalLabels(const std::string& levelName,
                                          const std::string& attributeName,
                                          const std::vector<std::string>& labels) {
    const std::string where = fmt::format("schema set-legal-labels {}:{}", levelName,
                                          attributeName.empty() ? levelName : attributeName);
    Transaction t = m_corpus.transaction();
    const schema::HierarchyDef def = m_corpus.hierarchy().definitions();
    schema::HierarchyDef after = def;
    schema::AttributeDef& attribute =
        requireAttribute(requireLevel(after, levelName, where), attributeName, where);
    std::vector<std::string> legal;
    for (const std::string& l : labels) {
        if (l.empty())
            throw Error(ErrorKind::kInvalidArgument, where, "an empty label is always legal");
        if (std::find(legal.begin(), legal.end(), l) == legal.end()) legal.push_back(l);
    }
    if (!legal.empty()) {
        std::size_t violations = 0;
        std::string example;
        for (const schema::Bundle& b : m_corpus.sessions().bundles()) {
            for (const schema::Item& i : m_corpus.hierarchy().items(b.id, levelName)) {
                const std::string* v = i.label(attribute.name);
                if (!v || v->empty() || std::find(legal.begin(), legal.end(), *v) != legal.end())
                    continue;
                if (violations++ == 0) {
                    example = fmt::format("'{}' on item {} of {}/{}", *v, i.localId, b.sessionName,
                                          b.name);
                }
            }
        }
        if (violations > 0) {
            throw Error(
                ErrorKind::kInvalidArgument, where,
                fmt::format("{} of {} would not be legal (the first: {}); relabel them "
                            "or add their labels to the set",
                            plural(violations, "label", "labels"), attribute.name, example));
        }
    }
    attribute.legalLabels = legal;
    const std::string summary =
        legal.empty() ? fmt::format("cleared the legal labels of {}", attribute.name)
                      : fmt::format("set {} legal labels of {}", legal.size(), attribute.name);
    return commitChange(m_corpus, t, m_user, "set-legal-labels", stateOf(def), stateOf(after),
                        summary, where);
}

namespace {

std::vector<schema::LabelGroup>& groupsOf(schema::HierarchyDef& def,
                                          const std::string& level,
                                          const std::string& attribute,
                                          const std::string& where) {
    if (level.empty()) return def.labelGroups;
    return requireAttribute(requireLevel(def, level, where), attribute, where).labelGroups;
}

std::string groupScope(const std::string& level, const std::string& attribute) {
    if (level.empty()) return "the corpus (global)";
    return fmt::format("{}:{}", level, attribute.empty() ? level : attribute);
}

}  // namespace

SchemaChange SchemaEditor::addLabelGroup(const std::string& level,
                                         const std::string& attribute,
                                         const std::string& name,
                                         const std::vector<std::string>& values) {
    const std::string where =
        fmt::format("schema add-label-group {} {}", groupScope(level, attribute), name);
    Transaction t = m_corpus.transaction();
    const schema::HierarchyDef def = m_corpus.hierarchy().definitions();
    schema::HierarchyDef after = def;
    std::vector<schema::LabelGroup>& groups = groupsOf(after, level, attribute, where);
    if (name.empty() || name.find_first_of(kReservedCharacters) != std::string::npos) {
        throw Error(ErrorKind::kInvalidArgument, where,
                    "a group needs a name without spaces, quotes or EQL operators");
    }
    if (values.empty())
        throw Error(ErrorKind::kInvalidArgument, where, "a group needs at least one label");
    if (std::any_of(groups.begin(), groups.end(), [&](const auto& g) { return g.name == name; })) {
        throw Error(
            ErrorKind::kConflict, where,
            fmt::format("{} has a label group {} already", groupScope(level, attribute), name));
    }
    std::vector<std::string> unique;
    for (const std::string& v : values) {
        if (std::find(unique.begin(), unique.end(), v) == unique.end()) unique.push_back(v);
    }
    groups.push_back({name, unique});
    return commitChange(
        m_corpus, t, m_user, "add-label-group", stateOf(def), stateOf(after),
        fmt::format("added label group {} of {} ({})", name, groupScope(level, attribute),
                    plural(unique.size(), "label", "labels")),
        where);
}

SchemaChange SchemaEditor::removeLabelGroup(const std::string& level,
                                            const std::string& attribute,
                                            const std::string& name) {
    const std::string where =
        fmt::format("schema remove-label-group {} {}", groupScope(level, attribute), name);
    Transaction t = m_corpus.transaction();
    const schema::HierarchyDef def = m_corpus.hierarchy().definitions();
    schema::HierarchyDef after = def;
    std::vector<schema::LabelGroup>& groups = groupsOf(after, level, attribute, where);
    if (std::erase_if(groups, [&](const auto& g) { return g.name == name; }) == 0) {
        throw Error(ErrorKind::kNotFound, where,
                    fmt::format("{} has no label group {}", groupScope(level, attribute), name));
    }
    return commitChange(
        m_corpus, t, m_user, "remove-label-group", stateOf(def), stateOf(after),
        fmt::format("removed label group {} of {}", name, groupScope(level, attribute)), where);
}

SchemaChange SchemaEditor::autobuildLinks(const std::string& superLevel,
                                          const std::string& subLevel) {
    const std::string where = fmt::format("schema autobuild-links {} {}", superLevel, subLevel);
    Transaction t = m_corpus.transaction();
    const schema::HierarchyDef def = m_corpus.hierarchy().definitions();
    schema::HierarchyDef copy = def;
    const schema::LevelDef& super = requireLevel(copy, superLevel, where);
    requireLevel(copy, subLevel, where);
    const auto link = std::find_if(def.links.begin(), def.links.end(), [&](const auto& l) {
        return l.superLevel == superLevel && l.subLevel == subLevel;
    });
    if (link == def.links.end()) {
        throw Error(ErrorKind::kNotFound, where,
                    fmt::format("no link definition {} -> {}; add it first with add-link",
                                superLevel, subLevel));
    }
    if (super.type == schema::LevelType::kEvent) {
        throw Error(ErrorKind::kInvalidArgument, where,
                    fmt::format("{} is an EVENT level, whose items span no time to hold others",
                                superLevel));
    }
    std::vector<BundleData> data;
    std::size_t made = 0;
    for (const schema::Bundle& b : m_corpus.sessions().bundles()) {
        const std::vector<schema::Item> supers = m_corpus.hierarchy().items(b.id, superLevel);
        const std::vector<schema::Item> subs = m_corpus.hierarchy().items(b.id, subLevel);
        if (supers.empty() || subs.empty()) continue;
        const schema::Annotation a = m_corpus.hierarchy().readAnnotation(b.id);
        std::map<std::int64_t, std::size_t> parents, children;  // on this link only
        std::set<std::pair<std::int64_t, std::int64_t>> have;
        for (const schema::Link& l : a.links) {
            if (itemLevelOf(a, l.fromId) != superLevel || itemLevelOf(a, l.toId) != subLevel)
                continue;
            ++parents[l.toId];
            ++children[l.fromId];
            have.insert({l.fromId, l.toId});
        }
        BundleData d;
        d.bundleId = b.id;
        for (const schema::Item& sub : subs) {
            const auto span = schemaSpan(sub);
            if (!span) continue;
            if (link->type != schema::LinkType::kManyToMany && parents[sub.localId] > 0) continue;
            for (const schema::Item& parent : supers) {
                const auto holds = schemaSpan(parent);
                if (!holds || holds->first > span->first || span->second > holds->second) continue;
                if (have.count({parent.localId, sub.localId})) continue;
                if (link->type == schema::LinkType::kOneToOne && children[parent.localId] > 0)
                    break;
                d.links.push_back({parent.localId, sub.localId, ""});
                ++children[parent.localId];
                ++parents[sub.localId];
                if (link->type != schema::LinkType::kManyToMany) break;
            }
        }
        made += d.links.size();
        if (!d.empty()) data.push_back(std::move(d));
    }
    if (made == 0) return {0, fmt::format("{} to {}: no links to make", subLevel, superLevel), 0};
    SchemaChange change = commitChange(
        m_corpus, t, m_user, "autobuild-links", stateOf(def), stateOf(def, data),
        fmt::format("linked {} to {} by time: {} in {}", subLevel, superLevel,
                    plural(made, "link", "links"), plural(data.size(), "bundle", "bundles")),
        where);
    change.links = made;
    return change;
}

}  // namespace prosodb::db
