// db/track_store.cpp: tracks in SQL; values as little-endian float64 blobs.
#include "db/track_store.h"

#include <fmt/format.h>

#include "db/internal/sqlite.h"
#include "schema/error.h"

namespace prosodb::db {

using internal::Statement;
using schema::Error;
using schema::ErrorKind;
using schema::RowId;

RowId TrackStore::put(const schema::Track& t) {
    const std::string where = fmt::format("{}: track {}", m_db.label(), t.name);
    if (t.name.empty())
        throw Error(ErrorKind::kInvalidArgument, m_db.label(), "track name is empty");
    if (!(t.frameRate > 0)) {
        throw Error(ErrorKind::kInvalidArgument, where,
                    fmt::format("frame rate {} Hz is not positive", t.frameRate));
    }
    if (t.columns < 1 || t.values.size() % static_cast<std::size_t>(t.columns) != 0) {
        throw Error(ErrorKind::kInvalidArgument, where,
                    fmt::format("{} values do not make whole frames of {} columns", t.values.size(),
                                t.columns));
    }
    Statement bundle(m_db, "SELECT 1 FROM bundle WHERE id = ?");
    if (!bundle.bind(1, t.bundleId).step()) {
        throw Error(ErrorKind::kNotFound, where, fmt::format("no bundle with id {}", t.bundleId));
    }
    internal::Scope scope(m_db);
    Statement del(m_db, "DELETE FROM track WHERE bundle_id = ? AND name = ?");
    del.bind(1, t.bundleId).bind(2, t.name).run();
    Statement insert(m_db,
                     "INSERT INTO track (bundle_id, name, start_time, frame_rate, frames, columns, "
                     "value_type, unit, algorithm, settings, data, created) "
                     "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
    insert.bind(1, t.bundleId)
        .bind(2, t.name)
        .bind(3, t.startTime)
        .bind(4, t.frameRate)
        .bind(5, t.frames())
        .bind(6, t.columns)
        .bind(7, t.valueType)
        .bind(8, t.unit)
        .bind(9, t.algorithm)
        .bind(10, t.settings)
        .bindBlob(11, internal::toBytes(std::span<const double>(t.values)))
        .bind(12, internal::nowUtc())
        .run();
    const RowId id = sqlite3_last_insert_rowid(m_db.handle());
    scope.commit();
    return id;
}

std::optional<schema::Track> TrackStore::find(RowId bundleId, const std::string& name) const {
    Statement q(m_db,
                "SELECT id, start_time, frame_rate, frames, columns, value_type, unit, algorithm, "
                "settings, created, data FROM track WHERE bundle_id = ? AND name = ?");
    if (!q.bind(1, bundleId).bind(2, name).step()) return std::nullopt;
    schema::Track t;
    t.id = q.int64(0);
    t.bundleId = bundleId;
    t.name = name;
    t.startTime = q.real(1);
    t.frameRate = q.real(2);
    t.columns = static_cast<int>(q.int64(4));
    t.valueType = q.text(5);
    t.unit = q.text(6);
    t.algorithm = q.text(7);
    t.settings = q.text(8);
    t.created = q.text(9);
    t.values = internal::doublesFromBytes(q.blob(10), m_db, "track " + name);
    if (t.frames() != q.int64(3) || t.values.size() % static_cast<std::size_t>(t.columns) != 0) {
        throw Error(ErrorKind::kCorrupt, fmt::format("{}: track {}", m_db.label(), name),
                    fmt::format("holds {} values, but its header says {} frames of {} columns",
                                t.values.size(), q.int64(3), t.columns));
    }
    return t;
}

std::vector<TrackSummary> TrackStore::list(std::optional<RowId> bundleId) const {
    Statement q(
        m_db,
        "SELECT id, bundle_id, name, frame_rate, frames, columns, unit, algorithm FROM track "
        "WHERE ?1 IS NULL OR bundle_id = ?1 ORDER BY bundle_id, name");
    q.bind(1, bundleId);
    std::vector<TrackSummary> out;
    while (q.step()) {
        out.push_back({q.int64(0), q.int64(1), q.text(2), q.real(3), q.int64(4),
                       static_cast<int>(q.int64(5)), q.text(6), q.text(7)});
    }
    return out;
}

void TrackStore::remove(RowId bundleId, const std::string& name) {
    Statement del(m_db, "DELETE FROM track WHERE bundle_id = ? AND name = ?");
    del.bind(1, bundleId).bind(2, name).run();
    if (sqlite3_changes(m_db.handle()) == 0) {
        throw Error(ErrorKind::kNotFound, m_db.label(),
                    fmt::format("bundle {} has no track {}", bundleId, name));
    }
}

}  // namespace prosodb::db
