// db/internal/sqlite.h: a thin RAII layer over the SQLite C API, private to db/.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <sqlite3.h>

namespace prosodb::db::internal {

// Owns one connection. Every failure becomes a schema::Error whose place is `label` (the
// corpus file's name) and whose kind follows SQLite's code: BUSY/LOCKED -> kBusy,
// CORRUPT/NOTADB -> kCorrupt, CONSTRAINT -> kConflict, CANTOPEN/IOERR/FULL/READONLY -> kIo.
// Not thread-safe: one Database per thread.
class Database {
public:
    Database(const std::string& path, int openFlags, std::string label);
    ~Database();
    Database(const Database&) = delete;
    Database& operator=(const Database&) = delete;

    sqlite3* handle() const { return m_db; }
    const std::string& label() const { return m_label; }

    // Runs one or more statements without results.
    void exec(std::string_view sql);
    // Throws the Error for a non-OK SQLite code rc, with `what` naming the operation.
    [[noreturn]] void fail(int rc, std::string_view what) const;
    void check(int rc, std::string_view what) const {
        if (rc != SQLITE_OK) fail(rc, what);
    }

    // Transaction nesting: the outermost level is BEGIN IMMEDIATE (so a second writer waits
    // for the busy timeout and then gets kBusy), inner levels are savepoints.
    void beginLevel();
    void commitLevel();
    void rollbackLevel() noexcept;
    int depth() const { return m_depth; }

    // Set by BulkLoad while foreign keys (and so ON DELETE CASCADE) are off.
    void setBulk(bool bulk) { m_bulk = bulk; }
    bool bulk() const { return m_bulk; }

private:
    sqlite3* m_db = nullptr;
    std::string m_label;
    int m_depth = 0;
    bool m_bulk = false;
};

// A prepared statement. Bind indexes are 1-based as in SQLite; column indexes 0-based.
class Statement {
public:
    Statement(Database& db, std::string_view sql);
    ~Statement();
    Statement(const Statement&) = delete;
    Statement& operator=(const Statement&) = delete;

    Statement& bind(int index, std::int64_t value);
    Statement& bind(int index, int value) { return bind(index, static_cast<std::int64_t>(value)); }
    Statement& bind(int index, double value);
    Statement& bind(int index, std::string_view value);
    Statement& bind(int index, const char* value) { return bind(index, std::string_view(value)); }
    Statement& bind(int index, const std::string& value) {
        return bind(index, std::string_view(value));
    }
    Statement& bindBlob(int index, std::span<const std::uint8_t> bytes);
    Statement& bindNull(int index);
    template <typename T>
    Statement& bind(int index, const std::optional<T>& value) {
        return value ? bind(index, *value) : bindNull(index);
    }

    // Advances; returns true when a row is ready, false when done.
    bool step();
    // Runs a statement that returns no rows, then resets it for reuse.
    void run();
    void reset();

    bool isNull(int column) const;
    std::int64_t int64(int column) const;
    double real(int column) const;
    std::string text(int column) const;
    std::optional<std::int64_t> optInt64(int column) const;
    std::vector<std::uint8_t> blob(int column) const;

private:
    Database& m_db;
    sqlite3_stmt* m_stmt = nullptr;
};

// Commits on commit(), rolls back on destruction otherwise: one level of Database nesting.
class Scope {
public:
    explicit Scope(Database& db) : m_db(db) { m_db.beginLevel(); }
    ~Scope() {
        if (!m_done) m_db.rollbackLevel();
    }
    Scope(const Scope&) = delete;
    Scope& operator=(const Scope&) = delete;
    void commit() {
        m_db.commitLevel();
        m_done = true;
    }

private:
    Database& m_db;
    bool m_done = false;
};

// Values as little-endian bytes for blobs, and back; fromBytes fails on a size mismatch.
std::vector<std::uint8_t> toBytes(std::span<const double> values);
std::vector<std::uint8_t> toBytes(std::span<const float> values);
std::vector<double> doublesFromBytes(const std::vector<std::uint8_t>& bytes,
                                     const Database& db,
                                     std::string_view what);
std::vector<float> floatsFromBytes(const std::vector<std::uint8_t>& bytes,
                                   const Database& db,
                                   std::string_view what);

// Now as ISO 8601 UTC with seconds ("2026-12-12T18:25:03Z").
std::string nowUtc();

}  // namespace prosodb::db::internal
