// db/rig_store.h: face rigs stored in a corpus.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "schema/fit.h"

namespace prosodb::db {

namespace internal {
class Database;
}

// Reached through Corpus::rigs(). The caller computes rig.sha256 over rig.json (db/ has no
// hashing); the store checks it is 64 lower-case hex digits.
class RigStore {
public:
    explicit RigStore(internal::Database& db) : m_db(db) {}

    // kConflict when the name is taken; kInvalidArgument for an empty name or JSON, or a
    // malformed hash.
    schema::RowId add(const schema::Rig& rig);
    std::optional<schema::Rig> find(const std::string& name) const;
    schema::Rig get(schema::RowId id) const;  // kNotFound when there is none.
    std::vector<schema::Rig> list() const;    // Without their JSON, ordered by name.

private:
    internal::Database& m_db;
};

}  // namespace prosodb::db
