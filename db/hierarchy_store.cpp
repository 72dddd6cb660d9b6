// db/hierarchy_store.cpp: the hierarchy in SQL, with its closure and derived times.
#include "db/hierarchy_store.h"

#include <algorithm>
#include <functional>
#include <map>
#include <set>
#include <unordered_map>

#include <fmt/format.h>

#include "db/internal/annotation_validator.h"
#include "db/internal/sqlite.h"
#include "schema/error.h"

namespace prosodb::db {

using internal::Statement;
using schema::Error;
using schema::ErrorKind;
using schema::RowId;

namespace {

[[noreturn]] void invalid(const std::string& where, const std::string& message) {
    throw Error(ErrorKind::kInvalidArgument, where, message);
}

std::vector<std::string> groupValues(internal::Database& db, RowId groupId) {
    Statement q(db, "SELECT value FROM label_group_value WHERE group_id = ? ORDER BY rowid");
    q.bind(1, groupId);
    std::vector<std::string> values;
    while (q.step()) values.push_back(q.text(0));
    return values;
}

std::vector<schema::LabelGroup> labelGroups(internal::Database& db,
                                            std::optional<RowId> attributeId) {
    Statement q(db, "SELECT id, name FROM label_group WHERE attribute_id IS ?1 ORDER BY id");
    q.bind(1, attributeId);
    std::vector<std::pair<RowId, std::string>> rows;
    while (q.step()) rows.emplace_back(q.int64(0), q.text(1));
    std::vector<schema::LabelGroup> groups;
    for (auto& [id, name] : rows) groups.push_back({name, groupValues(db, id)});
    return groups;
}

void insertGroups(internal::Database& db,
                  std::optional<RowId> attributeId,
                  const std::vector<schema::LabelGroup>& groups) {
    Statement group(db, "INSERT INTO label_group (attribute_id, name) VALUES (?, ?)");
    Statement value(db, "INSERT OR IGNORE INTO label_group_value (group_id, value) VALUES (?, ?)");
    for (const schema::LabelGroup& g : groups) {
        group.bind(1, attributeId).bind(2, g.name).run();
        const RowId id = sqlite3_last_insert_rowid(db.handle());
        for (const std::string& v : g.values) value.bind(1, id).bind(2, v).run();
    }
}

// Depth-first search for a cycle through the link definitions.
bool hasCycle(const schema::HierarchyDef& def) {
    std::map<std::string, std::vector<std::string>> next;
    for (const auto& l : def.links) next[l.superLevel].push_back(l.subLevel);
    std::map<std::string, int> state;  // 0 unseen, 1 on the path, 2 done.
    std::function<bool(const std::string&)> visit = [&](const std::string& n) {
        if (state[n] == 1) return true;
        if (state[n] == 2) return false;
        state[n] = 1;
        for (const auto& m : next[n]) {
            if (visit(m)) return true;
        }
        state[n] = 2;
        return false;
    };
    for (const auto& level : def.levels) {
        if (visit(level.name)) return true;
    }
    return false;
}

}  // namespace

void HierarchyStore::validate(const schema::HierarchyDef& def, const std::string& where) {
    std::set<std::string> names;
    for (const schema::LevelDef& level : def.levels) {
        if (level.name.empty()) invalid(where, "a level has an empty name");
        if (!names.insert(level.name).second)
            invalid(where, fmt::format("level {} is defined twice", level.name));
        if (level.attributes.empty() || level.attributes[0].name != level.name) {
            invalid(where, fmt::format("level {}: its first attribute must be named {}", level.name,
                                       level.name));
        }
        std::set<std::string> attributes;
        for (const auto& a : level.attributes) {
            if (!attributes.insert(a.name).second) {
                invalid(where,
                        fmt::format("level {}: attribute {} is defined twice", level.name, a.name));
            }
        }
    }
    std::set<std::pair<std::string, std::string>> links;
    for (const schema::LinkDef& link : def.links) {
        for (const std::string* name : {&link.superLevel, &link.subLevel}) {
            if (!names.count(*name)) {
                invalid(where, fmt::format("link {} -> {}: no level {}", link.superLevel,
                                           link.subLevel, *name));
            }
        }
        if (link.superLevel == link.subLevel) {
            invalid(where, fmt::format("link {} -> {} joins a level to itself", link.superLevel,
                                       link.subLevel));
        }
        if (!links.insert({link.superLevel, link.subLevel}).second) {
            invalid(where,
                    fmt::format("link {} -> {} is defined twice", link.superLevel, link.subLevel));
        }
    }
    if (hasCycle(def)) invalid(where, "the link definitions form a cycle");
}

schema::HierarchyDef HierarchyStore::definitions() const {
    schema::HierarchyDef def;
    Statement levels(m_db, "SELECT id, name, type FROM level_def ORDER BY position");
    std::vector<RowId> levelIds;
    while (levels.step()) {
        levelIds.push_back(levels.int64(0));
        def.levels.push_back({levels.text(1), *schema::levelTypeFromName(levels.text(2)), {}});
    }
    Statement attributes(m_db,
                         "SELECT id, name FROM attribute_def WHERE level_id = ? ORDER BY position");
    Statement legal(m_db, "SELECT value FROM legal_label WHERE attribute_id = ? ORDER BY rowid");
    for (std::size_t i = 0; i < levelIds.size(); ++i) {
        attributes.bind(1, levelIds[i]);
        std::vector<std::pair<RowId, std::string>> rows;
        while (attributes.step()) rows.emplace_back(attributes.int64(0), attributes.text(1));
        attributes.reset();
        for (auto& [id, name] : rows) {
            schema::AttributeDef a{name, {}, labelGroups(m_db, id)};
            legal.bind(1, id);
            while (legal.step()) a.legalLabels.push_back(legal.text(0));
            legal.reset();
            def.levels[i].attributes.push_back(std::move(a));
        }
    }
    Statement links(m_db,
                    "SELECT sup.name, sub.name, l.type FROM link_def l "
                    "JOIN level_def sup ON sup.id = l.super_level_id "
                    "JOIN level_def sub ON sub.id = l.sub_level_id ORDER BY l.id");
    while (links.step()) {
        def.links.push_back(
            {links.text(0), links.text(1), *schema::linkTypeFromName(links.text(2))});
    }
    def.labelGroups = labelGroups(m_db, std::nullopt);
    return def;
}

void HierarchyStore::insertDefinitions(const schema::HierarchyDef& def,
                                       std::int64_t firstPosition) {
    Statement level(m_db, "INSERT INTO level_def (name, type, position) VALUES (?, ?, ?)");
    Statement attribute(m_db,
                        "INSERT INTO attribute_def (level_id, name, position) VALUES (?, ?, ?)");
    Statement legal(m_db, "INSERT OR IGNORE INTO legal_label (attribute_id, value) VALUES (?, ?)");
    for (std::size_t i = 0; i < def.levels.size(); ++i) {
        const schema::LevelDef& l = def.levels[i];
        level.bind(1, l.name)
            .bind(2, schema::levelTypeName(l.type))
            .bind(3, firstPosition + static_cast<std::int64_t>(i))
            .run();
        const RowId levelId = sqlite3_last_insert_rowid(m_db.handle());
        for (std::size_t j = 0; j < l.attributes.size(); ++j) {
            const schema::AttributeDef& a = l.attributes[j];
            attribute.bind(1, levelId).bind(2, a.name).bind(3, static_cast<std::int64_t>(j)).run();
            const RowId attributeId = sqlite3_last_insert_rowid(m_db.handle());
            for (const std::string& v : a.legalLabels) legal.bind(1, attributeId).bind(2, v).run();
            insertGroups(m_db, attributeId, a.labelGroups);
        }
    }
    Statement link(m_db,
                   "INSERT INTO link_def (super_level_id, sub_level_id, type) VALUES "
                   "((SELECT id FROM level_def WHERE name = ?), (SELECT id FROM level_def WHERE "
                   "name = ?), ?)");
    for (const schema::LinkDef& l : def.links) {
        link.bind(1, l.superLevel).bind(2, l.subLevel).bind(3, schema::linkTypeName(l.type)).run();
    }
    insertGroups(m_db, std::nullopt, def.labelGroups);
}

const schema::HierarchyDef& HierarchyStore::cachedDefinitions() const {
    Statement q(m_db, "PRAGMA data_version");
    q.step();
    const std::int64_t version = q.int64(0);
    if (!m_cache || version != m_cacheVersion) {
        m_cache = definitions();
        m_cacheVersion = version;
        ++m_cacheGeneration;
    }
    return *m_cache;
}

void HierarchyStore::setDefinitions(const schema::HierarchyDef& def) {
    m_cache.reset();
    validate(def, m_db.label());
    internal::Scope scope(m_db);
    Statement items(m_db, "SELECT count(*) FROM item");
    items.step();
    if (items.int64(0) > 0) {
        throw Error(ErrorKind::kConflict, m_db.label(),
                    fmt::format("the corpus holds {} items; its hierarchy can only be extended",
                                items.int64(0)));
    }
    // Children first, so that nothing depends on ON DELETE CASCADE (off during a bulk load).
    m_db.exec(
        "DELETE FROM label_group_value; DELETE FROM label_group; DELETE FROM legal_label; "
        "DELETE FROM attribute_def; DELETE FROM link_def; DELETE FROM level_def;");
    insertDefinitions(def, 0);
    scope.commit();
}

void HierarchyStore::addLevel(const schema::LevelDef& level) {
    m_cache.reset();
    schema::HierarchyDef def = definitions();
    def.levels.push_back(level);
    validate(def, m_db.label());
    internal::Scope scope(m_db);
    schema::HierarchyDef only;
    only.levels = {level};
    Statement top(m_db, "SELECT ifnull(max(position), -1) + 1 FROM level_def");
    top.step();
    const std::int64_t position = top.int64(0);
    insertDefinitions(only, position);
    scope.commit();
}

void HierarchyStore::addLinkDef(const schema::LinkDef& link) {
    m_cache.reset();
    schema::HierarchyDef def = definitions();
    def.links.push_back(link);
    validate(def, m_db.label());
    Statement insert(m_db,
                     "INSERT INTO link_def (super_level_id, sub_level_id, type) VALUES "
                     "((SELECT id FROM level_def WHERE name = ?), (SELECT id FROM level_def WHERE "
                     "name = ?), ?)");
    insert.bind(1, link.superLevel)
        .bind(2, link.subLevel)
        .bind(3, schema::linkTypeName(link.type))
        .run();
}

namespace {

std::int64_t hierarchyCount(internal::Database& db, const char* sql, RowId id) {
    Statement q(db, sql);
    q.bind(1, id);
    q.step();
    return q.int64(0);
}

}  // namespace

void HierarchyStore::reconcileDefinitions(const schema::HierarchyDef& def) {
    validate(def, m_db.label());
    m_cache.reset();
    internal::Scope scope(m_db);
    std::map<std::string, std::pair<RowId, std::string>> current;  // name -> (id, type)
    {
        Statement q(m_db, "SELECT id, name, type FROM level_def");
        while (q.step()) current[q.text(1)] = {q.int64(0), q.text(2)};
    }
    // Children first, so that nothing depends on ON DELETE CASCADE (off during a bulk load).
    m_db.exec(
        "DELETE FROM label_group_value; DELETE FROM label_group; DELETE FROM legal_label; "
        "DELETE FROM link_def;");
    Statement dropAttributes(m_db, "DELETE FROM attribute_def WHERE level_id = ?");
    Statement dropLevel(m_db, "DELETE FROM level_def WHERE id = ?");
    for (const auto& [name, row] : current) {
        if (def.findLevel(name)) continue;
        const std::int64_t items =
            hierarchyCount(m_db, "SELECT count(*) FROM item WHERE level_id = ?", row.first);
        if (items > 0) {
            throw Error(ErrorKind::kConflict, m_db.label(),
                        fmt::format("level {} holds {} items and cannot be dropped", name, items));
        }
        dropAttributes.bind(1, row.first).run();
        dropLevel.bind(1, row.first).run();
    }
    // Positions are unique: move the kept ones out of the way before numbering them anew.
    m_db.exec("UPDATE level_def SET position = -1 - position");
    Statement level(m_db, "INSERT INTO level_def (name, type, position) VALUES (?, ?, ?)");
    Statement move(m_db, "UPDATE level_def SET position = ? WHERE id = ?");
    Statement attributes(m_db, "SELECT id, name FROM attribute_def WHERE level_id = ?");
    Statement dropAttribute(m_db, "DELETE FROM attribute_def WHERE id = ?");
    Statement shiftAttributes(
        m_db, "UPDATE attribute_def SET position = -1 - position WHERE level_id = ?");
    Statement attribute(m_db,
                        "INSERT INTO attribute_def (level_id, name, position) VALUES (?, ?, ?)");
    Statement moveAttribute(m_db, "UPDATE attribute_def SET position = ? WHERE id = ?");
    Statement legal(m_db, "INSERT OR IGNORE INTO legal_label (attribute_id, value) VALUES (?, ?)");
    for (std::size_t i = 0; i < def.levels.size(); ++i) {
        const schema::LevelDef& l = def.levels[i];
        const auto position = static_cast<std::int64_t>(i);
        RowId levelId = 0;
        if (auto it = current.find(l.name); it != current.end()) {
            levelId = it->second.first;
            if (it->second.second != schema::levelTypeName(l.type)) {
                throw Error(ErrorKind::kConflict, m_db.label(),
                            fmt::format("level {} is {}; a level keeps its type", l.name,
                                        it->second.second));
            }
            move.bind(1, position).bind(2, levelId).run();
        } else {
            level.bind(1, l.name).bind(2, schema::levelTypeName(l.type)).bind(3, position).run();
            levelId = sqlite3_last_insert_rowid(m_db.handle());
        }
        std::map<std::string, RowId> have;
        attributes.bind(1, levelId);
        while (attributes.step()) have[attributes.text(1)] = attributes.int64(0);
        attributes.reset();
        for (const auto& [name, id] : have) {
            // A named copy, since clang before 16 cannot capture structured bindings.
            const std::string& attributeName = name;
            const bool kept = std::any_of(l.attributes.begin(), l.attributes.end(),
                                          [&](const auto& a) { return a.name == attributeName; });
            if (kept) continue;
            const std::int64_t labels =
                hierarchyCount(m_db, "SELECT count(*) FROM label WHERE attribute_id = ?", id);
            if (labels > 0) {
                throw Error(ErrorKind::kConflict, m_db.label(),
                            fmt::format("attribute {} of level {} holds {} labels and cannot be "
                                        "dropped",
                                        name, l.name, labels));
            }
            dropAttribute.bind(1, id).run();
        }
        shiftAttributes.bind(1, levelId).run();
        for (std::size_t j = 0; j < l.attributes.size(); ++j) {
            const schema::AttributeDef& a = l.attributes[j];
            RowId attributeId = 0;
            if (auto it = have.find(a.name); it != have.end()) {
                attributeId = it->second;
                moveAttribute.bind(1, static_cast<std::int64_t>(j)).bind(2, attributeId).run();
            } else {
                attribute.bind(1, levelId)
                    .bind(2, a.name)
                    .bind(3, static_cast<std::int64_t>(j))
                    .run();
                attributeId = sqlite3_last_insert_rowid(m_db.handle());
            }
            for (const std::string& v : a.legalLabels) legal.bind(1, attributeId).bind(2, v).run();
            insertGroups(m_db, attributeId, a.labelGroups);
        }
    }
    Statement link(m_db,
                   "INSERT INTO link_def (super_level_id, sub_level_id, type) VALUES "
                   "((SELECT id FROM level_def WHERE name = ?), (SELECT id FROM level_def WHERE "
                   "name = ?), ?)");
    for (const schema::LinkDef& l : def.links) {
        link.bind(1, l.superLevel).bind(2, l.subLevel).bind(3, schema::linkTypeName(l.type)).run();
    }
    insertGroups(m_db, std::nullopt, def.labelGroups);
    scope.commit();
    m_cache.reset();
}

void HierarchyStore::renameLevel(const std::string& from, const std::string& to) {
    const std::string where = fmt::format("{}: level {}", m_db.label(), from);
    if (to.empty()) invalid(where, "a level needs a non-empty name");
    const schema::HierarchyDef def = definitions();
    const schema::LevelDef* level = def.findLevel(from);
    if (!level) throw Error(ErrorKind::kNotFound, m_db.label(), fmt::format("no level {}", from));
    if (from == to) return;
    if (def.findLevel(to))
        throw Error(ErrorKind::kConflict, where, fmt::format("a level {} exists already", to));
    for (const auto& a : level->attributes) {
        if (a.name == to)
            throw Error(ErrorKind::kConflict, where,
                        fmt::format("the level has an attribute {} already", to));
    }
    m_cache.reset();
    internal::Scope scope(m_db);
    Statement attribute(
        m_db,
        "UPDATE attribute_def SET name = ?1 WHERE level_id = (SELECT id FROM "
        "level_def WHERE name = ?2) AND position = (SELECT min(position) FROM "
        "attribute_def WHERE level_id = (SELECT id FROM level_def WHERE name = ?2))");
    attribute.bind(1, to).bind(2, from).run();
    Statement rename(m_db, "UPDATE level_def SET name = ? WHERE name = ?");
    rename.bind(1, to).bind(2, from).run();
    scope.commit();
    m_cache.reset();
}

void HierarchyStore::renameAttribute(const std::string& levelName,
                                     const std::string& from,
                                     const std::string& to) {
    const std::string where = fmt::format("{}: level {}", m_db.label(), levelName);
    const schema::HierarchyDef def = definitions();
    const schema::LevelDef* level = def.findLevel(levelName);
    if (!level)
        throw Error(ErrorKind::kNotFound, m_db.label(), fmt::format("no level {}", levelName));
    const auto found = std::find_if(level->attributes.begin(), level->attributes.end(),
                                    [&](const auto& a) { return a.name == from; });
    if (found == level->attributes.end())
        throw Error(ErrorKind::kNotFound, where, fmt::format("no attribute {}", from));
    if (found == level->attributes.begin()) {
        invalid(where, fmt::format("attribute {} is the level's own and bears its name; rename "
                                   "the level instead",
                                   from));
    }
    if (to.empty()) invalid(where, "an attribute needs a non-empty name");
    if (from == to) return;
    for (const auto& a : level->attributes) {
        if (a.name == to)
            throw Error(ErrorKind::kConflict, where,
                        fmt::format("the level has an attribute {} already", to));
    }
    m_cache.reset();
    Statement rename(m_db,
                     "UPDATE attribute_def SET name = ? WHERE name = ? AND level_id = (SELECT id "
                     "FROM level_def WHERE name = ?)");
    rename.bind(1, to).bind(2, from).bind(3, levelName).run();
    m_cache.reset();
}

std::vector<LevelCount> HierarchyStore::itemCounts(std::optional<RowId> bundleId) const {
    Statement q(m_db,
                "SELECT l.name, l.type, (SELECT count(*) FROM item i WHERE i.level_id = l.id AND "
                "(?1 IS NULL OR i.bundle_id = ?1)) FROM level_def l ORDER BY l.position");
    q.bind(1, bundleId);
    std::vector<LevelCount> out;
    while (q.step()) out.push_back({q.text(0), *schema::levelTypeFromName(q.text(1)), q.int64(2)});
    return out;
}

std::vector<ReviewBoundary> HierarchyStore::leastConfident(std::optional<RowId> bundleId,
                                                           std::size_t limit) const {
    // The item's own label is the one of its level's first attribute (position 0).
    Statement q(m_db,
                "SELECT b.id, s.name, b.name, l.name, i.local_id, "
                "ifnull((SELECT lb.value FROM label lb JOIN attribute_def a ON a.id = "
                "lb.attribute_id WHERE lb.item_id = i.id AND a.position = 0), ''), "
                "coalesce(i.sample_start, i.sample_point), b.sample_rate, i.confidence "
                "FROM item i JOIN bundle b ON b.id = i.bundle_id "
                "JOIN session s ON s.id = b.session_id JOIN level_def l ON l.id = i.level_id "
                "WHERE i.confidence IS NOT NULL AND (?1 IS NULL OR i.bundle_id = ?1) "
                "AND coalesce(i.sample_start, i.sample_point) IS NOT NULL "
                "ORDER BY i.confidence, s.name, b.name, l.position, "
                "coalesce(i.sample_start, i.sample_point) LIMIT ?2");
    q.bind(1, bundleId).bind(2, limit == 0 ? std::int64_t{-1} : static_cast<std::int64_t>(limit));
    std::vector<ReviewBoundary> out;
    while (q.step()) {
        out.push_back({q.int64(0), q.text(1), q.text(2), q.text(3), q.int64(4), q.text(5),
                       q.int64(6), q.real(7), q.real(8)});
    }
    return out;
}

std::vector<std::int64_t> HierarchyStore::related(RowId bundleId,
                                                  std::int64_t localId,
                                                  const std::string& level,
                                                  bool down) const {
    const std::string sql = fmt::format(
        "SELECT other.local_id FROM item self "
        "JOIN dominance d ON d.{0} = self.id "
        "JOIN item other ON other.id = d.{1} "
        "JOIN level_def l ON l.id = other.level_id "
        "WHERE self.bundle_id = ? AND self.local_id = ? AND l.name = ? ORDER BY other.seq_idx",
        down ? "ancestor_id" : "descendant_id", down ? "descendant_id" : "ancestor_id");
    Statement q(m_db, sql);
    q.bind(1, bundleId).bind(2, localId).bind(3, level);
    std::vector<std::int64_t> out;
    while (q.step()) out.push_back(q.int64(0));
    return out;
}

std::vector<std::int64_t> HierarchyStore::descendants(RowId bundleId,
                                                      std::int64_t localId,
                                                      const std::string& level) const {
    return related(bundleId, localId, level, true);
}

std::vector<std::int64_t> HierarchyStore::ancestors(RowId bundleId,
                                                    std::int64_t localId,
                                                    const std::string& level) const {
    return related(bundleId, localId, level, false);
}

}  // namespace prosodb::db
