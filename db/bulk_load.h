// db/bulk_load.h: the one transaction of a large import, with foreign-key checks and secondary
// indexes deferred.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace prosodb::db {

namespace internal {
class Database;
}

// Reached through Corpus::bulkLoad(). Like a Transaction (all or nothing: destruction
// without commit() rolls everything back, the dropped indexes included), but when it is the
// outermost level it also, for its duration:
// - turns foreign-key enforcement off: the importers' writes refer only to rows they have
//   just written (a bundle to its session, items to their bundle and level definitions,
//   labels, links and the closure to items of the same write); HierarchyStore::writePrepared
//   refuses (kConflict) to replace a bundle's items, since ON DELETE CASCADE is off too;
// - raises the page cache to kCacheMiB, so that a corpus of a few hundred MB is written once;
// - when the corpus holds no items yet, drops the non-unique indexes of the item, label,
//   link and dominance tables (found in sqlite_master, so indexes added later are covered)
//   and creates them again in commit(), one sort each instead of a million random inserts.
// Nested inside another transaction it is a plain savepoint (SQLite cannot change those
// settings inside a transaction). kBusy as Transaction when another process writes.
class BulkLoad {
public:
    static constexpr int kCacheMiB = 512;

    explicit BulkLoad(internal::Database& db);
    ~BulkLoad();
    BulkLoad(const BulkLoad&) = delete;
    BulkLoad& operator=(const BulkLoad&) = delete;
    BulkLoad(BulkLoad&& other) noexcept;
    BulkLoad& operator=(BulkLoad&&) = delete;

    // Creates the dropped indexes again and commits (kConflict should a unique index refuse).
    void commit();

private:
    void restore() noexcept;

    internal::Database* m_db;
    bool m_open = true;
    bool m_outermost = false;
    long long m_cacheSize = 0;  // PRAGMA cache_size before, restored after.
    std::vector<std::pair<std::string, std::string>> m_dropped;  // (name, CREATE INDEX sql).
};

}  // namespace prosodb::db
