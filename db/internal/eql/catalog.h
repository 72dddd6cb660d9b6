// db/internal/eql/catalog.h: the corpus's levels, attributes, label groups and links, as EQL sees
// them.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "schema/hierarchy.h"

namespace prosodb::db::internal {
class Database;
}

namespace prosodb::db::eql {

struct CatalogLevel {
    std::int64_t id = 0;
    std::string name;
    schema::LevelType type = schema::LevelType::kItem;
};

struct CatalogAttribute {
    std::int64_t id = 0;
    std::string name;
    std::size_t level = 0;  // Index into Catalog::levels.
    std::vector<schema::LabelGroup> groups;
};

// Read once per engine and again when another connection changed the corpus.
struct Catalog {
    std::vector<CatalogLevel> levels;
    std::vector<CatalogAttribute> attributes;  // In level, then attribute order.
    std::vector<schema::LabelGroup> databaseGroups;
    std::vector<std::pair<std::size_t, std::size_t>> links;  // (super, sub) level indexes.

    static Catalog load(internal::Database& db);

    // nullptr when no level has an attribute of that name (the first one wins otherwise).
    const CatalogAttribute* findAttribute(const std::string& name) const;
    const CatalogLevel* findLevel(const std::string& name) const;
    std::size_t levelIndex(const CatalogLevel& level) const {
        return static_cast<std::size_t>(&level - levels.data());
    }
    // Every attribute name, comma-separated, for error messages.
    std::string attributeNames() const;
    // True when `upper` reaches `lower` going down the link definitions (not when equal).
    bool dominates(std::size_t upper, std::size_t lower) const;
    bool directlyLinked(std::size_t upper, std::size_t lower) const;
    // The SEGMENT levels that `level` dominates, in level order.
    std::vector<std::size_t> segmentLevelsBelow(std::size_t level) const;
    // Items on a level, all levels counted on first use (a catalog is reloaded when the
    // corpus changes, so the counts stay current). For the compiler's cost estimates.
    std::int64_t levelItems(internal::Database& db, std::size_t level) const;
    // How many levels dominate `level`: about the ancestors each of its items has in the closure.
    std::size_t levelsAbove(std::size_t level) const;
    // Items on the levels below `level` per item of it: about the descendants each one has.
    double descendantsPerItem(internal::Database& db, std::size_t level) const;

private:
    mutable std::vector<std::int64_t> m_levelItems;
};

}  // namespace prosodb::db::eql
