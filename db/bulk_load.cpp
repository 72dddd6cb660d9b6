// db/bulk_load.cpp: pragmas and index rebuilding around one large transaction.
#include "db/bulk_load.h"

#include <fmt/format.h>

#include "db/internal/sqlite.h"

namespace prosodb::db {

using internal::Statement;

BulkLoad::BulkLoad(internal::Database& db) : m_db(&db), m_outermost(db.depth() == 0) {
    if (m_outermost) {
        {
            Statement cache(db, "PRAGMA cache_size");
            cache.step();
            m_cacheSize = cache.int64(0);
        }  // Finalized first: an open statement is a read transaction, in which the pragma does
           // nothing.
        db.exec(
            fmt::format("PRAGMA foreign_keys = OFF; PRAGMA cache_size = {}", -1024LL * kCacheMiB));
        db.setBulk(true);
    }
    try {
        db.beginLevel();
        if (!m_outermost) return;
        {
            // Scoped: a statement still open would make DROP INDEX fail with SQLITE_LOCKED.
            Statement items(db, "SELECT EXISTS (SELECT 1 FROM item)");
            items.step();
            if (items.int64(0) != 0) return;
        }
        {
            Statement indexes(
                db,
                "SELECT name, sql FROM sqlite_master WHERE type = 'index' AND sql IS NOT NULL "
                "AND tbl_name IN ('item', 'label', 'link', 'dominance') AND sql NOT LIKE 'CREATE "
                "UNIQUE%' "
                "ORDER BY name");
            while (indexes.step()) m_dropped.emplace_back(indexes.text(0), indexes.text(1));
        }
        for (const auto& [name, sql] : m_dropped) db.exec(fmt::format("DROP INDEX \"{}\"", name));
    } catch (...) {
        if (db.depth() > 0 && m_outermost) db.rollbackLevel();
        restore();
        throw;
    }
}

BulkLoad::~BulkLoad() {
    if (!m_open || !m_db) return;
    m_db->rollbackLevel();
    restore();
}

BulkLoad::BulkLoad(BulkLoad&& other) noexcept
    : m_db(other.m_db),
      m_open(other.m_open),
      m_outermost(other.m_outermost),
      m_cacheSize(other.m_cacheSize),
      m_dropped(std::move(other.m_dropped)) {
    other.m_db = nullptr;
    other.m_open = false;
}

void BulkLoad::commit() {
    for (const auto& [name, sql] : m_dropped) m_db->exec(sql);
    m_db->commitLevel();
    m_open = false;
    restore();
}

void BulkLoad::restore() noexcept {
    if (!m_outermost) return;
    m_db->setBulk(false);
    const std::string sql =
        fmt::format("PRAGMA foreign_keys = ON; PRAGMA cache_size = {}", m_cacheSize);
    sqlite3_exec(m_db->handle(), sql.c_str(), nullptr, nullptr, nullptr);
}

}  // namespace prosodb::db
