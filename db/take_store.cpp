// db/take_store.cpp: takes in SQL; positions as float32 blobs, validity one byte per marker.
#include "db/take_store.h"

#include <fmt/format.h>

#include "db/internal/json_text.h"
#include "db/internal/sqlite.h"
#include "schema/error.h"

namespace prosodb::db {

using internal::Statement;
using schema::Error;
using schema::ErrorKind;
using schema::RowId;

namespace {

void requireSize(std::size_t actual,
                 std::size_t expected,
                 const char* what,
                 const std::string& where,
                 ErrorKind kind) {
    if (actual != expected) {
        throw Error(kind, where,
                    fmt::format("{} holds {} values where {} are needed", what, actual, expected));
    }
}

void checkShape(const schema::MocapTake& t, const std::string& where, ErrorKind kind) {
    const auto frames = static_cast<std::size_t>(t.frames);
    const std::size_t markers = t.markerCount();
    requireSize(t.positions.size(), frames * markers * 3, "positions", where, kind);
    requireSize(t.valid.size(), frames * markers, "validity", where, kind);
    if (!t.transforms.empty())
        requireSize(t.transforms.size(), frames * 12, "transforms", where, kind);
    if (!t.residuals.empty()) requireSize(t.residuals.size(), frames, "residuals", where, kind);
}

}  // namespace

RowId TakeStore::add(const schema::MocapTake& t) {
    const std::string where = fmt::format("{}: take {}", m_db.label(), t.name);
    if (t.name.empty())
        throw Error(ErrorKind::kInvalidArgument, m_db.label(), "take name is empty");
    if (!(t.frameRate > 0)) {
        throw Error(ErrorKind::kInvalidArgument, where,
                    fmt::format("frame rate {} Hz is not positive", t.frameRate));
    }
    if (t.frames < 0) throw Error(ErrorKind::kInvalidArgument, where, "frame count is negative");
    checkShape(t, where, ErrorKind::kInvalidArgument);
    Statement bundle(m_db, "SELECT 1 FROM bundle WHERE id = ?");
    if (!bundle.bind(1, t.bundleId).step()) {
        throw Error(ErrorKind::kNotFound, where, fmt::format("no bundle with id {}", t.bundleId));
    }
    Statement dup(m_db, "SELECT 1 FROM mocap_take WHERE bundle_id = ? AND name = ?");
    if (dup.bind(1, t.bundleId).bind(2, t.name).step()) {
        throw Error(ErrorKind::kConflict, where, "the bundle has a take of that name already");
    }
    if (t.sourceTakeId) {
        Statement source(m_db, "SELECT 1 FROM mocap_take WHERE id = ?");
        if (!source.bind(1, *t.sourceTakeId).step()) {
            throw Error(ErrorKind::kNotFound, where,
                        fmt::format("no source take with id {}", *t.sourceTakeId));
        }
    }
    Statement insert(
        m_db,
        "INSERT INTO mocap_take (bundle_id, name, source_file, source_take_id, derivation, "
        "frame_rate, frames, marker_names, audio_offset, positions, validity, transforms, "
        "residuals, settings, created) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
    insert.bind(1, t.bundleId)
        .bind(2, t.name)
        .bind(3, t.sourceFile)
        .bind(4, t.sourceTakeId)
        .bind(5, t.derivation)
        .bind(6, t.frameRate)
        .bind(7, t.frames)
        .bind(8, internal::jsonStringArray(t.markerNames))
        .bind(9, t.audioOffset)
        .bindBlob(10, internal::toBytes(std::span<const float>(t.positions)))
        .bindBlob(11, t.valid);
    if (t.transforms.empty()) {
        insert.bindNull(12);
    } else {
        insert.bindBlob(12, internal::toBytes(std::span<const double>(t.transforms)));
    }
    if (t.residuals.empty()) {
        insert.bindNull(13);
    } else {
        insert.bindBlob(13, internal::toBytes(std::span<const float>(t.residuals)));
    }
    insert.bind(14, t.settings).bind(15, internal::nowUtc()).run();
    return sqlite3_last_insert_rowid(m_db.handle());
}

schema::MocapTake TakeStore::get(RowId id) const {
    Statement q(
        m_db,
        "SELECT bundle_id, name, source_file, source_take_id, derivation, frame_rate, frames, "
        "audio_offset, positions, validity, transforms, residuals, settings, created "
        "FROM mocap_take WHERE id = ?");
    if (!q.bind(1, id).step()) {
        throw Error(ErrorKind::kNotFound, m_db.label(), fmt::format("no take with id {}", id));
    }
    schema::MocapTake t;
    t.id = id;
    t.bundleId = q.int64(0);
    t.name = q.text(1);
    t.sourceFile = q.text(2);
    t.sourceTakeId = q.optInt64(3);
    t.derivation = q.text(4);
    t.frameRate = q.real(5);
    t.frames = q.int64(6);
    t.audioOffset = q.real(7);
    const std::string where = fmt::format("{}: take {}", m_db.label(), t.name);
    t.positions = internal::floatsFromBytes(q.blob(8), m_db, where);
    t.valid = q.blob(9);
    t.transforms = internal::doublesFromBytes(q.blob(10), m_db, where);
    t.residuals = internal::floatsFromBytes(q.blob(11), m_db, where);
    t.settings = q.text(12);
    t.created = q.text(13);
    Statement names(m_db,
                    "SELECT j.value FROM mocap_take m, json_each(m.marker_names) j WHERE m.id = ? "
                    "ORDER BY j.key");
    names.bind(1, id);
    while (names.step()) t.markerNames.push_back(names.text(0));
    checkShape(t, where, ErrorKind::kCorrupt);
    return t;
}

std::vector<TakeSummary> TakeStore::list(std::optional<RowId> bundleId) const {
    Statement q(
        m_db,
        "SELECT id, bundle_id, name, derivation, frame_rate, frames, "
        "json_array_length(marker_names), audio_offset, source_take_id, settings FROM mocap_take "
        "WHERE ?1 IS NULL OR bundle_id = ?1 ORDER BY bundle_id, id");
    q.bind(1, bundleId);
    std::vector<TakeSummary> out;
    while (q.step()) {
        out.push_back({q.int64(0), q.int64(1), q.text(2), q.text(3), q.real(4), q.int64(5),
                       static_cast<std::size_t>(q.int64(6)), q.real(7), q.optInt64(8), q.text(9)});
    }
    return out;
}

void TakeStore::remove(RowId id) {
    Statement del(m_db, "DELETE FROM mocap_take WHERE id = ?");
    del.bind(1, id).run();
    if (sqlite3_changes(m_db.handle()) == 0) {
        throw Error(ErrorKind::kNotFound, m_db.label(), fmt::format("no take with id {}", id));
    }
}

}  // namespace prosodb::db
