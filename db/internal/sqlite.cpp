// db/internal/sqlite.cpp: SQLite calls and their errors.
#include "db/internal/sqlite.h"

#include <bit>
#include <chrono>
#include <cstring>
#include <ctime>

#include <fmt/format.h>

#include "schema/assert.h"
#include "schema/error.h"

namespace prosodb::db::internal {

using schema::Error;
using schema::ErrorKind;

static_assert(std::endian::native == std::endian::little, "blobs are stored little-endian");

namespace {

ErrorKind kindOf(int rc) {
    switch (rc & 0xff) {
        case SQLITE_BUSY:
        case SQLITE_LOCKED:
            return ErrorKind::kBusy;
        case SQLITE_CORRUPT:
        case SQLITE_NOTADB:
            return ErrorKind::kCorrupt;
        case SQLITE_CONSTRAINT:
            return ErrorKind::kConflict;
        case SQLITE_CANTOPEN:
        case SQLITE_IOERR:
        case SQLITE_FULL:
        case SQLITE_READONLY:
        case SQLITE_PERM:
            return ErrorKind::kIo;
        default:
            return ErrorKind::kIo;
    }
}

template <typename T>
std::vector<std::uint8_t> rawBytes(std::span<const T> values) {
    std::vector<std::uint8_t> bytes(values.size_bytes());
    if (!bytes.empty()) std::memcpy(bytes.data(), values.data(), bytes.size());
    return bytes;
}

template <typename T>
std::vector<T> fromRaw(const std::vector<std::uint8_t>& bytes,
                       const Database& db,
                       std::string_view what) {
    if (bytes.size() % sizeof(T) != 0) {
        throw Error(ErrorKind::kCorrupt, db.label(),
                    fmt::format("{}: {} bytes is not a whole number of {}-byte values", what,
                                bytes.size(), sizeof(T)));
    }
    std::vector<T> values(bytes.size() / sizeof(T));
    if (!values.empty()) std::memcpy(values.data(), bytes.data(), bytes.size());
    return values;
}

}  // namespace

Database::Database(const std::string& path, int openFlags, std::string label)
    : m_label(std::move(label)) {
    const int rc = sqlite3_open_v2(path.c_str(), &m_db, openFlags | SQLITE_OPEN_NOMUTEX, nullptr);
    if (rc != SQLITE_OK) {
        const std::string message = m_db ? sqlite3_errmsg(m_db) : sqlite3_errstr(rc);
        sqlite3_close(m_db);
        m_db = nullptr;
        throw Error(kindOf(rc), m_label, fmt::format("cannot open: {}", message));
    }
    sqlite3_extended_result_codes(m_db, 1);
    sqlite3_busy_timeout(m_db, 5000);
}

Database::~Database() {
    sqlite3_close_v2(m_db);
}

void Database::exec(std::string_view sql) {
    char* message = nullptr;
    const std::string text(sql);
    const int rc = sqlite3_exec(m_db, text.c_str(), nullptr, nullptr, &message);
    if (rc != SQLITE_OK) {
        const std::string detail = message ? message : sqlite3_errstr(rc);
        sqlite3_free(message);
        fail(rc, detail);
    }
}

void Database::fail(int rc, std::string_view what) const {
    const ErrorKind kind = kindOf(rc);
    std::string message;
    if (kind == ErrorKind::kBusy) {
        message = "corpus is busy: another process is writing to it; try again when it is done";
    } else if (kind == ErrorKind::kCorrupt) {
        message = fmt::format("corpus is damaged or not a corpus ({}); 'prosodb check' tells more",
                              sqlite3_errstr(rc));
    } else {
        message = fmt::format("{}: {}", what, m_db ? sqlite3_errmsg(m_db) : sqlite3_errstr(rc));
    }
    throw Error(kind, m_label, message);
}

void Database::beginLevel() {
    if (m_depth == 0) {
        exec("BEGIN IMMEDIATE");
    } else {
        exec(fmt::format("SAVEPOINT s{}", m_depth));
    }
    ++m_depth;
}

void Database::commitLevel() {
    const int level = m_depth - 1;
    if (level == 0) {
        exec("COMMIT");
    } else {
        exec(fmt::format("RELEASE s{}", level));
    }
    m_depth = level;
}

void Database::rollbackLevel() noexcept {
    const int level = m_depth - 1;
    const std::string sql =
        level == 0 ? std::string("ROLLBACK") : fmt::format("ROLLBACK TO s{0}; RELEASE s{0}", level);
    sqlite3_exec(m_db, sql.c_str(), nullptr, nullptr, nullptr);
    m_depth = level;
}

Statement::Statement(Database& db, std::string_view sql) : m_db(db) {
    const int rc =
        sqlite3_prepare_v2(db.handle(), sql.data(), static_cast<int>(sql.size()), &m_stmt, nullptr);
    db.check(rc, "prepare");
}

Statement::~Statement() {
    sqlite3_finalize(m_stmt);
}

Statement& Statement::bind(int index, std::int64_t value) {
    m_db.check(sqlite3_bind_int64(m_stmt, index, value), "bind");
    return *this;
}

Statement& Statement::bind(int index, double value) {
    m_db.check(sqlite3_bind_double(m_stmt, index, value), "bind");
    return *this;
}

Statement& Statement::bind(int index, std::string_view value) {
    m_db.check(sqlite3_bind_text64(m_stmt, index, value.data(), value.size(), SQLITE_TRANSIENT,
                                   SQLITE_UTF8),
               "bind");
    return *this;
}

Statement& Statement::bindBlob(int index, std::span<const std::uint8_t> bytes) {
    static const std::uint8_t kEmpty = 0;
    const void* data = bytes.empty() ? &kEmpty : bytes.data();
    m_db.check(sqlite3_bind_blob64(m_stmt, index, data, bytes.size(), SQLITE_TRANSIENT), "bind");
    return *this;
}

Statement& Statement::bindNull(int index) {
    m_db.check(sqlite3_bind_null(m_stmt, index), "bind");
    return *this;
}

bool Statement::step() {
    const int rc = sqlite3_step(m_stmt);
    if (rc == SQLITE_ROW) return true;
    if (rc == SQLITE_DONE) return false;
    m_db.fail(rc, "query");
}

void Statement::run() {
    while (step()) {
    }
    reset();
}

void Statement::reset() {
    sqlite3_reset(m_stmt);
    sqlite3_clear_bindings(m_stmt);
}

namespace {

// Column reads need a current row (step() returned true) and a column of it.
void assertColumn(sqlite3_stmt* statement, int column) {
    PROSODB_ASSERT(column >= 0 && column < sqlite3_data_count(statement),
                   "a column of the statement's current row");
}

}  // namespace

bool Statement::isNull(int column) const {
    assertColumn(m_stmt, column);
    return sqlite3_column_type(m_stmt, column) == SQLITE_NULL;
}

std::int64_t Statement::int64(int column) const {
    assertColumn(m_stmt, column);
    return sqlite3_column_int64(m_stmt, column);
}

double Statement::real(int column) const {
    assertColumn(m_stmt, column);
    return sqlite3_column_double(m_stmt, column);
}

std::string Statement::text(int column) const {
    assertColumn(m_stmt, column);
    const auto* p = sqlite3_column_text(m_stmt, column);
    return p ? std::string(reinterpret_cast<const char*>(p),
                           static_cast<std::size_t>(sqlite3_column_bytes(m_stmt, column)))
             : std::string();
}

std::optional<std::int64_t> Statement::optInt64(int column) const {
    if (isNull(column)) return std::nullopt;
    return int64(column);
}

std::vector<std::uint8_t> Statement::blob(int column) const {
    assertColumn(m_stmt, column);
    const auto* p = static_cast<const std::uint8_t*>(sqlite3_column_blob(m_stmt, column));
    const int n = sqlite3_column_bytes(m_stmt, column);
    return p ? std::vector<std::uint8_t>(p, p + n) : std::vector<std::uint8_t>();
}

std::vector<std::uint8_t> toBytes(std::span<const double> values) {
    return rawBytes(values);
}
std::vector<std::uint8_t> toBytes(std::span<const float> values) {
    return rawBytes(values);
}

std::vector<double> doublesFromBytes(const std::vector<std::uint8_t>& bytes,
                                     const Database& db,
                                     std::string_view what) {
    return fromRaw<double>(bytes, db, what);
}

std::vector<float> floatsFromBytes(const std::vector<std::uint8_t>& bytes,
                                   const Database& db,
                                   std::string_view what) {
    return fromRaw<float>(bytes, db, what);
}

std::string nowUtc() {
    const std::time_t t = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
    std::tm tm{};
    gmtime_r(&t, &tm);
    char buffer[32];
    std::strftime(buffer, sizeof buffer, "%Y-%m-%dT%H:%M:%SZ", &tm);
    return buffer;
}

}  // namespace prosodb::db::internal
