// db/track_store.cpp: tracks in SQL; values as little-endian float64 blobs.
#include "db/track_store.h"

#include <algorithm>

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
    // Explicitly, not only by the foreign key's cascade: a bulk load turns foreign keys off, and
    // the new row may reuse the old one's id.
    Statement versions(m_db,
                       "DELETE FROM track_version WHERE track_id IN "
                       "(SELECT id FROM track WHERE bundle_id = ? AND name = ?)");
    versions.bind(1, t.bundleId).bind(2, t.name).run();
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

namespace {

// The version of track `trackId` readers get by default: its newest whose edit is not undone.
constexpr const char* kCurrentVersion =
    "SELECT v.version FROM track_version v JOIN edit_log e ON e.id = v.edit_id "
    "WHERE v.track_id = t.id AND e.undone = 0 ORDER BY v.version DESC LIMIT 1";

// Checks a version's values against the header's frames × columns.
void checkTrackShape(const schema::Track& t,
                     std::int64_t frames,
                     const internal::Database& db,
                     std::int64_t version) {
    if (t.frames() != frames || t.values.size() % static_cast<std::size_t>(t.columns) != 0) {
        throw Error(ErrorKind::kCorrupt,
                    fmt::format("{}: track {} version {}", db.label(), t.name, version),
                    fmt::format("holds {} values, but its header says {} frames of {} columns",
                                t.values.size(), frames, t.columns));
    }
}

}  // namespace

std::optional<schema::Track> TrackStore::find(RowId bundleId, const std::string& name) const {
    Statement q(m_db, std::string("SELECT coalesce((") + kCurrentVersion +
                          "), 0) FROM track t WHERE t.bundle_id = ? AND t.name = ?");
    if (!q.bind(1, bundleId).bind(2, name).step()) return std::nullopt;
    return find(bundleId, name, q.int64(0));
}

std::optional<schema::Track> TrackStore::find(RowId bundleId,
                                              const std::string& name,
                                              std::int64_t version) const {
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
    t.version = version;
    if (version == 0) {
        t.values = internal::doublesFromBytes(q.blob(10), m_db, "track " + name);
    } else {
        Statement v(m_db, "SELECT data FROM track_version WHERE track_id = ? AND version = ?");
        if (!v.bind(1, t.id).bind(2, version).step()) return std::nullopt;
        t.values = internal::doublesFromBytes(v.blob(0), m_db,
                                              fmt::format("track {} version {}", name, version));
    }
    checkTrackShape(t, q.int64(3), m_db, version);
    return t;
}

std::vector<TrackVersionInfo> TrackStore::versions(RowId bundleId, const std::string& name) const {
    Statement q(m_db,
                "SELECT v.version, v.edit_id, e.undone, v.created FROM track_version v "
                "JOIN track t ON t.id = v.track_id JOIN edit_log e ON e.id = v.edit_id "
                "WHERE t.bundle_id = ? AND t.name = ? ORDER BY v.version");
    q.bind(1, bundleId).bind(2, name);
    std::vector<TrackVersionInfo> out;
    while (q.step()) out.push_back({q.int64(0), q.int64(1), q.int64(2) != 0, q.text(3)});
    return out;
}

bool TrackStore::hasCorrections(RowId bundleId, const std::string& name) const {
    const auto all = versions(bundleId, name);
    return std::any_of(all.begin(), all.end(), [](const auto& v) { return !v.undone; });
}

std::int64_t TrackStore::addVersion(RowId trackId,
                                    const std::vector<double>& values,
                                    RowId editId) {
    Statement q(m_db,
                "SELECT name, frames, columns, (SELECT coalesce(max(version), 0) FROM "
                "track_version WHERE track_id = track.id) FROM track WHERE id = ?");
    if (!q.bind(1, trackId).step()) {
        throw Error(ErrorKind::kNotFound, m_db.label(),
                    fmt::format("no track with id {}", trackId));
    }
    const std::string where = fmt::format("{}: track {}", m_db.label(), q.text(0));
    if (values.size() != static_cast<std::size_t>(q.int64(1) * q.int64(2))) {
        throw Error(ErrorKind::kInvalidArgument, where,
                    fmt::format("{} values are not its {} frames of {} columns", values.size(),
                                q.int64(1), q.int64(2)));
    }
    const std::int64_t version = q.int64(3) + 1;
    Statement insert(m_db,
                     "INSERT INTO track_version (track_id, version, edit_id, data, created) "
                     "VALUES (?, ?, ?, ?, ?)");
    insert.bind(1, trackId)
        .bind(2, version)
        .bind(3, editId)
        .bindBlob(4, internal::toBytes(std::span<const double>(values)))
        .bind(5, internal::nowUtc())
        .run();
    return version;
}

std::vector<TrackSummary> TrackStore::list(std::optional<RowId> bundleId) const {
    Statement q(
        m_db,
        std::string("SELECT id, bundle_id, name, frame_rate, frames, columns, unit, algorithm, "
                    "coalesce((") +
            kCurrentVersion +
            "), 0) FROM track t WHERE ?1 IS NULL OR bundle_id = ?1 ORDER BY bundle_id, name");
    q.bind(1, bundleId);
    std::vector<TrackSummary> out;
    while (q.step()) {
        out.push_back({q.int64(0), q.int64(1), q.text(2), q.real(3), q.int64(4),
                       static_cast<int>(q.int64(5)), q.text(6), q.text(7), q.int64(8)});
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
