// db/edit_log.cpp: the edit log in SQL.
#include "db/edit_log.h"

#include <fmt/format.h>

#include "db/internal/sqlite.h"
#include "schema/error.h"

namespace prosodb::db {

using internal::Statement;
using schema::Error;
using schema::ErrorKind;
using schema::RowId;

RowId EditLog::append(const schema::EditRecord& r) {
    if (r.operation.empty() || r.user.empty()) {
        throw Error(ErrorKind::kInvalidArgument, m_db.label(), "an edit needs an operation and a user");
    }
    Statement insert(m_db,
                     "INSERT INTO edit_log (time, user, bundle_id, operation, before, after, undone) "
                     "VALUES (?, ?, ?, ?, ?, ?, ?)");
    insert.bind(1, internal::nowUtc())
        .bind(2, r.user)
        .bind(3, r.bundleId)
        .bind(4, r.operation)
        .bind(5, r.before)
        .bind(6, r.after)
        .bind(7, r.undone ? 1 : 0)
        .run();
    return sqlite3_last_insert_rowid(m_db.handle());
}

std::vector<schema::EditRecord> EditLog::entries(std::optional<RowId> bundleId, std::size_t limit) const {
    Statement q(m_db,
                "SELECT * FROM (SELECT id, time, user, bundle_id, operation, before, after, undone "
                "FROM edit_log WHERE ?1 IS NULL OR bundle_id = ?1 ORDER BY id DESC LIMIT ?2) ORDER BY id");
    q.bind(1, bundleId).bind(2, static_cast<std::int64_t>(limit));
    std::vector<schema::EditRecord> out;
    while (q.step()) {
        out.push_back({q.int64(0), q.text(1), q.text(2), q.optInt64(3), q.text(4), q.text(5),
                       q.text(6), q.int64(7) != 0});
    }
    return out;
}

void EditLog::setUndone(RowId id, bool undone) {
    Statement update(m_db, "UPDATE edit_log SET undone = ? WHERE id = ?");
    update.bind(1, undone ? 1 : 0).bind(2, id).run();
    if (sqlite3_changes(m_db.handle()) == 0) {
        throw Error(ErrorKind::kNotFound, m_db.label(), fmt::format("no edit with id {}", id));
    }
}

void EditLog::discardUndone() { m_db.exec("DELETE FROM edit_log WHERE undone = 1"); }

}  // namespace prosodb::db
