// db/internal/eql/catalog.cpp: reading the hierarchy definitions for the EQL compiler.
#include "db/internal/eql/catalog.h"

#include <algorithm>
#include <map>
#include <optional>

#include "db/internal/sqlite.h"

namespace prosodb::db::eql {

Catalog Catalog::load(internal::Database& db) {
    Catalog c;
    std::map<std::int64_t, std::size_t> levelById;
    internal::Statement levels(db, "SELECT id, name, type FROM level_def ORDER BY position");
    while (levels.step()) {
        levelById[levels.int64(0)] = c.levels.size();
        c.levels.push_back(
            {levels.int64(0), levels.text(1),
             schema::levelTypeFromName(levels.text(2)).value_or(schema::LevelType::kItem)});
    }
    std::map<std::int64_t, std::size_t> attributeById;
    internal::Statement attributes(db,
                                   "SELECT a.id, a.name, a.level_id FROM attribute_def a JOIN "
                                   "level_def l ON l.id = a.level_id "
                                   "ORDER BY l.position, a.position");
    while (attributes.step()) {
        attributeById[attributes.int64(0)] = c.attributes.size();
        c.attributes.push_back(
            {attributes.int64(0), attributes.text(1), levelById.at(attributes.int64(2)), {}});
    }
    internal::Statement groups(db,
                               "SELECT g.id, g.attribute_id, g.name, v.value FROM label_group g "
                               "JOIN label_group_value v ON v.group_id = g.id "
                               "ORDER BY g.id, v.rowid");
    std::int64_t lastGroup = -1;
    while (groups.step()) {
        const std::optional<std::int64_t> attribute = groups.optInt64(1);
        std::vector<schema::LabelGroup>& target =
            attribute ? c.attributes.at(attributeById.at(*attribute)).groups : c.databaseGroups;
        if (groups.int64(0) != lastGroup) {
            target.push_back({groups.text(2), {}});
            lastGroup = groups.int64(0);
        }
        target.back().values.push_back(groups.text(3));
    }
    internal::Statement links(db, "SELECT super_level_id, sub_level_id FROM link_def ORDER BY id");
    while (links.step())
        c.links.emplace_back(levelById.at(links.int64(0)), levelById.at(links.int64(1)));
    return c;
}

const CatalogAttribute* Catalog::findAttribute(const std::string& name) const {
    for (const CatalogAttribute& a : attributes) {
        if (a.name == name) return &a;
    }
    return nullptr;
}

const CatalogLevel* Catalog::findLevel(const std::string& name) const {
    for (const CatalogLevel& l : levels) {
        if (l.name == name) return &l;
    }
    return nullptr;
}

std::string Catalog::attributeNames() const {
    std::string names;
    for (const CatalogAttribute& a : attributes) names += (names.empty() ? "" : ", ") + a.name;
    return names;
}

bool Catalog::dominates(std::size_t upper, std::size_t lower) const {
    std::vector<bool> seen(levels.size(), false);
    std::vector<std::size_t> stack{upper};
    while (!stack.empty()) {
        const std::size_t at = stack.back();
        stack.pop_back();
        for (const auto& [super, sub] : links) {
            if (super != at || seen[sub]) continue;
            if (sub == lower) return true;
            seen[sub] = true;
            stack.push_back(sub);
        }
    }
    return false;
}

bool Catalog::directlyLinked(std::size_t upper, std::size_t lower) const {
    for (const auto& [super, sub] : links) {
        if (super == upper && sub == lower) return true;
    }
    return false;
}

std::vector<std::size_t> Catalog::segmentLevelsBelow(std::size_t level) const {
    std::vector<std::size_t> out;
    for (std::size_t i = 0; i < levels.size(); ++i) {
        if (levels[i].type == schema::LevelType::kSegment && dominates(level, i)) out.push_back(i);
    }
    return out;
}

std::int64_t Catalog::levelItems(internal::Database& db, std::size_t level) const {
    if (m_levelItems.empty()) {
        m_levelItems.assign(levels.size(), 0);
        internal::Statement q(db, "SELECT count(*) FROM item WHERE level_id = ?1");
        for (std::size_t i = 0; i < levels.size(); ++i) {
            q.reset();
            q.bind(1, levels[i].id);
            if (q.step()) m_levelItems[i] = q.int64(0);
        }
    }
    return m_levelItems.at(level);
}

std::size_t Catalog::levelsAbove(std::size_t level) const {
    std::size_t n = 0;
    for (std::size_t i = 0; i < levels.size(); ++i) n += dominates(i, level) ? 1 : 0;
    return n;
}

double Catalog::descendantsPerItem(internal::Database& db, std::size_t level) const {
    const double own = static_cast<double>(std::max<std::int64_t>(levelItems(db, level), 1));
    double below = 0;
    for (std::size_t i = 0; i < levels.size(); ++i) {
        if (dominates(level, i)) below += static_cast<double>(levelItems(db, i));
    }
    return below / own;
}

}  // namespace prosodb::db::eql
