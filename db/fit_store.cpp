// db/fit_store.cpp: fits in SQL; parameters and errors as float64 blobs.
#include "db/fit_store.h"

#include <fmt/format.h>

#include "db/internal/sqlite.h"
#include "schema/error.h"

namespace prosodb::db {

using internal::Statement;
using schema::Error;
using schema::ErrorKind;
using schema::RowId;

namespace {

void checkFitShape(const schema::Fit& f, const std::string& where, ErrorKind kind) {
    const auto frames = static_cast<std::size_t>(f.frames);
    auto require = [&](std::size_t actual, std::size_t expected, const char* what) {
        if (actual != expected) {
            throw Error(kind, where,
                        fmt::format("{} holds {} values where {} frames need {}", what, actual,
                                    f.frames, expected));
        }
    };
    if (f.parameters < 1 || f.stages < 1 || f.frames < 0) {
        throw Error(kind, where,
                    fmt::format("{} frames, {} parameters and {} stages is not a shape", f.frames,
                                f.parameters, f.stages));
    }
    require(f.values.size(), frames * static_cast<std::size_t>(f.parameters), "parameters");
    require(f.errors.size(), frames * static_cast<std::size_t>(f.stages), "errors");
    require(f.outcomes.size(), frames, "outcomes");
}

}  // namespace

RowId FitStore::add(const schema::Fit& f) {
    const std::string where = fmt::format("{}: fit of take {}", m_db.label(), f.takeId);
    if (f.method.empty()) throw Error(ErrorKind::kInvalidArgument, where, "fit method is empty");
    checkFitShape(f, where, ErrorKind::kInvalidArgument);
    Statement take(m_db, "SELECT 1 FROM mocap_take WHERE id = ?");
    if (!take.bind(1, f.takeId).step()) {
        throw Error(ErrorKind::kNotFound, where, fmt::format("no take with id {}", f.takeId));
    }
    Statement rig(m_db, "SELECT 1 FROM rig WHERE id = ?");
    if (!rig.bind(1, f.rigId).step()) {
        throw Error(ErrorKind::kNotFound, where, fmt::format("no rig with id {}", f.rigId));
    }
    Statement insert(
        m_db,
        "INSERT INTO fit (take_id, rig_id, method, settings, frames, parameters, stages, "
        "values_blob, errors_blob, outcomes, noise_floor, created) "
        "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
    insert.bind(1, f.takeId)
        .bind(2, f.rigId)
        .bind(3, f.method)
        .bind(4, f.settings)
        .bind(5, f.frames)
        .bind(6, f.parameters)
        .bind(7, f.stages)
        .bindBlob(8, internal::toBytes(std::span<const double>(f.values)))
        .bindBlob(9, internal::toBytes(std::span<const double>(f.errors)))
        .bindBlob(10, f.outcomes)
        .bind(11, f.noiseFloor)
        .bind(12, internal::nowUtc())
        .run();
    return sqlite3_last_insert_rowid(m_db.handle());
}

schema::Fit FitStore::get(RowId id) const {
    Statement q(
        m_db,
        "SELECT take_id, rig_id, method, settings, frames, parameters, stages, values_blob, "
        "errors_blob, outcomes, noise_floor, created FROM fit WHERE id = ?");
    if (!q.bind(1, id).step()) {
        throw Error(ErrorKind::kNotFound, m_db.label(), fmt::format("no fit with id {}", id));
    }
    schema::Fit f;
    f.id = id;
    f.takeId = q.int64(0);
    f.rigId = q.int64(1);
    f.method = q.text(2);
    f.settings = q.text(3);
    f.frames = q.int64(4);
    f.parameters = static_cast<int>(q.int64(5));
    f.stages = static_cast<int>(q.int64(6));
    const std::string where = fmt::format("{}: fit {}", m_db.label(), id);
    f.values = internal::doublesFromBytes(q.blob(7), m_db, where);
    f.errors = internal::doublesFromBytes(q.blob(8), m_db, where);
    f.outcomes = q.blob(9);
    if (!q.isNull(10)) f.noiseFloor = q.real(10);
    f.created = q.text(11);
    checkFitShape(f, where, ErrorKind::kCorrupt);
    return f;
}

std::vector<FitSummary> FitStore::list(std::optional<RowId> takeId) const {
    Statement q(m_db,
                "SELECT id, take_id, rig_id, method, frames, noise_floor, created FROM fit "
                "WHERE ?1 IS NULL OR take_id = ?1 ORDER BY id");
    q.bind(1, takeId);
    std::vector<FitSummary> out;
    while (q.step()) {
        FitSummary s{q.int64(0), q.int64(1),   q.int64(2), q.text(3),
                     q.int64(4), std::nullopt, q.text(6)};
        if (!q.isNull(5)) s.noiseFloor = q.real(5);
        out.push_back(std::move(s));
    }
    return out;
}

void FitStore::remove(RowId id) {
    Statement del(m_db, "DELETE FROM fit WHERE id = ?");
    del.bind(1, id).run();
    if (sqlite3_changes(m_db.handle()) == 0) {
        throw Error(ErrorKind::kNotFound, m_db.label(), fmt::format("no fit with id {}", id));
    }
}

}  // namespace prosodb::db
