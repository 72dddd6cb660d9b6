// db/rig_store.cpp: rigs in SQL.
#include "db/rig_store.h"

#include <algorithm>

#include <fmt/format.h>

#include "db/internal/sqlite.h"
#include "schema/error.h"

namespace prosodb::db {

using internal::Statement;
using schema::Error;
using schema::ErrorKind;
using schema::RowId;

namespace {

bool isSha256(const std::string& s) {
    return s.size() == 64 && std::all_of(s.begin(), s.end(), [](char c) {
               return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f');
           });
}

constexpr const char* kColumns = "SELECT id, name, json, sha256, created FROM rig ";

schema::Rig readRig(const Statement& q) {
    return {q.int64(0), q.text(1), q.text(2), q.text(3), q.text(4)};
}

}  // namespace

RowId RigStore::add(const schema::Rig& rig) {
    const std::string where = fmt::format("{}: rig {}", m_db.label(), rig.name);
    if (rig.name.empty())
        throw Error(ErrorKind::kInvalidArgument, m_db.label(), "rig name is empty");
    if (rig.json.empty()) throw Error(ErrorKind::kInvalidArgument, where, "rig JSON is empty");
    if (!isSha256(rig.sha256)) {
        throw Error(ErrorKind::kInvalidArgument, where,
                    fmt::format("'{}' is not a SHA-256 in lower-case hex", rig.sha256));
    }
    if (find(rig.name))
        throw Error(ErrorKind::kConflict, where, "a rig of that name exists already");
    Statement insert(m_db, "INSERT INTO rig (name, json, sha256, created) VALUES (?, ?, ?, ?)");
    insert.bind(1, rig.name)
        .bind(2, rig.json)
        .bind(3, rig.sha256)
        .bind(4, internal::nowUtc())
        .run();
    return sqlite3_last_insert_rowid(m_db.handle());
}

std::optional<schema::Rig> RigStore::find(const std::string& name) const {
    Statement q(m_db, std::string(kColumns) + "WHERE name = ?");
    if (!q.bind(1, name).step()) return std::nullopt;
    return readRig(q);
}

schema::Rig RigStore::get(RowId id) const {
    Statement q(m_db, std::string(kColumns) + "WHERE id = ?");
    if (!q.bind(1, id).step()) {
        throw Error(ErrorKind::kNotFound, m_db.label(), fmt::format("no rig with id {}", id));
    }
    return readRig(q);
}

std::vector<schema::Rig> RigStore::list() const {
    Statement q(m_db, "SELECT id, name, '', sha256, created FROM rig ORDER BY name");
    std::vector<schema::Rig> out;
    while (q.step()) out.push_back(readRig(q));
    return out;
}

}  // namespace prosodb::db
