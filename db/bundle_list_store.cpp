// db/bundle_list_store.cpp: assignments, status and comments in SQL.
#include "db/bundle_list_store.h"

#include <fmt/format.h>

#include "db/internal/sqlite.h"
#include "schema/error.h"

namespace prosodb::db {

using internal::Statement;
using schema::Error;
using schema::ErrorKind;
using schema::RowId;

namespace {

constexpr const char* kWorkColumns =
    "SELECT b.id, s.name, b.name, ifnull(b.annotator, ''), b.status, "
    "(SELECT count(*) FROM bundle_comment c WHERE c.bundle_id = b.id), "
    "ifnull((SELECT c.text FROM bundle_comment c WHERE c.bundle_id = b.id ORDER BY c.id DESC "
    "LIMIT 1), '') FROM bundle b JOIN session s ON s.id = b.session_id ";

schema::BundleWork readWork(const Statement& q) {
    schema::BundleWork w;
    w.bundleId = q.int64(0);
    w.session = q.text(1);
    w.bundle = q.text(2);
    w.annotator = q.text(3);
    // The table's CHECK admits only the three names.
    w.status = schema::parseBundleStatus(q.text(4)).value_or(schema::BundleStatus::kTodo);
    w.comments = static_cast<int>(q.int64(5));
    w.latestComment = q.text(6);
    return w;
}

void requireBundles(internal::Database& db, std::span<const RowId> ids) {
    Statement find(db, "SELECT 1 FROM bundle WHERE id = ?");
    for (RowId id : ids) {
        find.reset();
        if (!find.bind(1, id).step())
            throw Error(ErrorKind::kNotFound, db.label(), fmt::format("no bundle with id {}", id));
    }
}

}  // namespace

std::vector<schema::BundleWork> BundleListStore::list(const BundleWorkFilter& filter) const {
    std::string sql = kWorkColumns;
    sql +=
        "WHERE (?1 IS NULL OR ifnull(b.annotator, '') = ?1) AND (?2 IS NULL OR b.status = ?2) "
        "ORDER BY s.name, b.name";
    Statement q(m_db, sql);
    q.bind(1, filter.annotator);
    if (filter.status)
        q.bind(2, schema::bundleStatusName(*filter.status));
    else
        q.bindNull(2);
    std::vector<schema::BundleWork> out;
    while (q.step()) out.push_back(readWork(q));
    return out;
}

schema::BundleWork BundleListStore::work(RowId bundleId) const {
    Statement q(m_db, std::string(kWorkColumns) + "WHERE b.id = ?");
    if (!q.bind(1, bundleId).step())
        throw Error(ErrorKind::kNotFound, m_db.label(),
                    fmt::format("no bundle with id {}", bundleId));
    return readWork(q);
}

void BundleListStore::assign(std::span<const RowId> bundleIds, const std::string& annotator) {
    internal::Scope scope(m_db);
    requireBundles(m_db, bundleIds);
    Statement update(m_db, "UPDATE bundle SET annotator = ? WHERE id = ?");
    for (RowId id : bundleIds) {
        if (annotator.empty())
            update.bindNull(1);
        else
            update.bind(1, annotator);
        update.bind(2, id).run();
    }
    scope.commit();
}

void BundleListStore::setStatus(std::span<const RowId> bundleIds, schema::BundleStatus status) {
    internal::Scope scope(m_db);
    requireBundles(m_db, bundleIds);
    Statement update(m_db, "UPDATE bundle SET status = ? WHERE id = ?");
    for (RowId id : bundleIds) update.bind(1, schema::bundleStatusName(status)).bind(2, id).run();
    scope.commit();
}

RowId BundleListStore::addComment(const schema::BundleComment& comment) {
    if (comment.author.empty())
        throw Error(ErrorKind::kInvalidArgument, m_db.label(), "a comment needs an author");
    if (comment.text.empty())
        throw Error(ErrorKind::kInvalidArgument, m_db.label(), "the comment's text is empty");
    Statement bundle(m_db, "SELECT samples / sample_rate FROM bundle WHERE id = ?");
    if (!bundle.bind(1, comment.bundleId).step())
        throw Error(ErrorKind::kNotFound, m_db.label(),
                    fmt::format("no bundle with id {}", comment.bundleId));
    const double duration = bundle.real(0);
    if (comment.positionSeconds &&
        !(*comment.positionSeconds >= 0.0 && *comment.positionSeconds <= duration)) {
        throw Error(ErrorKind::kInvalidArgument, m_db.label(),
                    fmt::format("comment position {} s is outside the bundle (0 to {} s)",
                                *comment.positionSeconds, duration));
    }
    internal::Scope scope(m_db);
    Statement insert(m_db,
                     "INSERT INTO bundle_comment (bundle_id, time, author, text, position_s) "
                     "VALUES (?, ?, ?, ?, ?)");
    insert.bind(1, comment.bundleId)
        .bind(2, internal::nowUtc())
        .bind(3, comment.author)
        .bind(4, comment.text)
        .bind(5, comment.positionSeconds)
        .run();
    const RowId id = sqlite3_last_insert_rowid(m_db.handle());
    scope.commit();
    return id;
}

std::vector<schema::BundleComment> BundleListStore::comments(RowId bundleId) const {
    Statement q(m_db,
                "SELECT id, bundle_id, time, author, text, position_s FROM bundle_comment "
                "WHERE bundle_id = ? ORDER BY id");
    q.bind(1, bundleId);
    std::vector<schema::BundleComment> out;
    while (q.step()) {
        schema::BundleComment c;
        c.id = q.int64(0);
        c.bundleId = q.int64(1);
        c.time = q.text(2);
        c.author = q.text(3);
        c.text = q.text(4);
        if (!q.isNull(5)) c.positionSeconds = q.real(5);
        out.push_back(std::move(c));
    }
    return out;
}

void BundleListStore::removeComment(RowId commentId) {
    internal::Scope scope(m_db);
    Statement remove(m_db, "DELETE FROM bundle_comment WHERE id = ?");
    remove.bind(1, commentId).run();
    if (sqlite3_changes(m_db.handle()) == 0)
        throw Error(ErrorKind::kNotFound, m_db.label(),
                    fmt::format("no comment with id {}", commentId));
    scope.commit();
}

}  // namespace prosodb::db
