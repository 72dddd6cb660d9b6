// tests/bench/sqlite_floor_bench.cpp: SQLite's own cost of writing the rows the ae x1430 import
// writes (issue 3's 10,010 bundles), with nothing else: no parsing, hashing, validation or
// closure computing, prepared statements, one transaction, foreign keys off, the secondary
// indexes dropped and built again by one sort each, as db::BulkLoad does. It bounds from below
// what any importer on this store can reach (docs/benchmarks.md, emuDB import).
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>
#include <fmt/format.h>
#include <sqlite3.h>

#include "db/corpus.h"
#include "tests/support/temp_dir.h"

namespace {

namespace fs = std::filesystem;

// The ae x1430 corpus's row counts (as `prosodb import emudb` writes them).
constexpr std::int64_t kBundles = 10010;
constexpr std::int64_t kItems = 1052480;
constexpr std::int64_t kLabels = 1206920;
constexpr std::int64_t kLinks = 1122550;
constexpr std::int64_t kDominance = 5648500;

enum class Rows { kBare = 0, kIndexed = 1, kWithClosure = 2 };

void check(int rc, sqlite3* db, const char* what) {
    if (rc != SQLITE_OK && rc != SQLITE_DONE && rc != SQLITE_ROW) {
        throw std::runtime_error(fmt::format("{}: {}", what, sqlite3_errmsg(db)));
    }
}

void exec(sqlite3* db, const std::string& sql) {
    check(sqlite3_exec(db, sql.c_str(), nullptr, nullptr, nullptr), db, sql.c_str());
}

// Bundle b's share of a total spread over all bundles.
std::int64_t share(std::int64_t total, std::int64_t b) {
    return (b + 1) * total / kBundles - b * total / kBundles;
}

class Statement {
public:
    Statement(sqlite3* db, const char* sql) : m_db(db) {
        check(sqlite3_prepare_v2(db, sql, -1, &m_stmt, nullptr), db, sql);
    }
    ~Statement() { sqlite3_finalize(m_stmt); }
    Statement(const Statement&) = delete;
    Statement& operator=(const Statement&) = delete;
    Statement& bind(int i, std::int64_t v) {
        sqlite3_bind_int64(m_stmt, i, v);
        return *this;
    }
    Statement& bindNull(int i) {
        sqlite3_bind_null(m_stmt, i);
        return *this;
    }
    Statement& bindText(int i, const char* v) {
        sqlite3_bind_text(m_stmt, i, v, -1, SQLITE_STATIC);
        return *this;
    }
    void run() {
        check(sqlite3_step(m_stmt), m_db, "insert");
        sqlite3_reset(m_stmt);
    }

private:
    sqlite3* m_db;
    sqlite3_stmt* m_stmt = nullptr;
};

// Writes the rows into a new corpus (the store's own schema, made by db::Corpus::create).
void writeRows(const fs::path& file, Rows rows) {
    prosodb::db::Corpus::create(file);
    sqlite3* db = nullptr;
    check(sqlite3_open(file.string().c_str(), &db), db, "open");
    exec(db, "PRAGMA foreign_keys = OFF; PRAGMA synchronous = NORMAL; PRAGMA cache_size = -524288");
    std::vector<std::string> names;
    std::vector<std::string> indexes;
    {
        sqlite3_stmt* q = nullptr;
        check(
            sqlite3_prepare_v2(
                db,
                "SELECT name, sql FROM sqlite_master WHERE type = 'index' AND sql IS NOT NULL AND "
                "tbl_name IN ('item', 'label', 'link', 'dominance') AND sql NOT LIKE 'CREATE "
                "UNIQUE%'",
                -1, &q, nullptr),
            db, "indexes");
        while (sqlite3_step(q) == SQLITE_ROW) {
            names.emplace_back(reinterpret_cast<const char*>(sqlite3_column_text(q, 0)));
            indexes.emplace_back(reinterpret_cast<const char*>(sqlite3_column_text(q, 1)));
        }
        sqlite3_finalize(q);
    }
    for (const std::string& name : names) exec(db, "DROP INDEX " + name);
    exec(db, "BEGIN");
    exec(db, "INSERT INTO session (id, name) VALUES (1, 's')");
    Statement bundle(
        db,
        "INSERT INTO bundle (id, session_id, name, media_path, media_format, media_size, "
        "media_sha256, "
        "sample_rate, samples, channels) VALUES (?1, 1, ?1, 'a.wav', 'WAV', 1, 'x', 20000, 1, 1)");
    Statement item(
        db,
        "INSERT INTO item (id, bundle_id, level_id, local_id, seq_idx, sample_start, sample_dur, "
        "sample_point, derived_start, derived_end) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, NULL, ?8, "
        "?9)");
    Statement label(db, "INSERT INTO label (item_id, attribute_id, value) VALUES (?1, ?2, ?3)");
    Statement link(db, "INSERT INTO link (from_id, to_id, label) VALUES (?1, ?2, NULL)");
    Statement dominance(db, "INSERT INTO dominance (ancestor_id, descendant_id) VALUES (?1, ?2)");
    constexpr std::int64_t kLevels = 6;  // The thesis hierarchy's levels, ids 1..6.
    std::int64_t firstId = 1;
    for (std::int64_t b = 0; b < kBundles; ++b) {
        bundle.bind(1, b + 1).run();
        const std::int64_t n = share(kItems, b);
        for (std::int64_t i = 0; i < n; ++i) {
            const std::int64_t level = i * kLevels / n;  // Level-major, as the store writes them.
            item.bind(1, firstId + i)
                .bind(2, b + 1)
                .bind(3, level + 1)
                .bind(4, i)
                .bind(5, i - level * n / kLevels);
            item.bind(6, i * 100).bind(7, 100).bind(8, i * 100).bind(9, i * 100 + 99).run();
        }
        const std::int64_t labels = share(kLabels, b);
        for (std::int64_t k = 0; k < labels; ++k) {
            label.bind(1, firstId + k % n).bind(2, k / n + 1).bindText(3, "ae").run();
        }
        // Pairs (a, d), a < n / 2 <= d, in key order and distinct.
        const std::int64_t half = n / 2;
        const std::int64_t links = share(kLinks, b);
        for (std::int64_t k = 0; k < links; ++k)
            link.bind(1, firstId + k / (n - half)).bind(2, firstId + half + k % (n - half)).run();
        if (rows == Rows::kWithClosure) {
            const std::int64_t pairs = share(kDominance, b);
            for (std::int64_t k = 0; k < pairs; ++k) {
                dominance.bind(1, firstId + k / (n - half))
                    .bind(2, firstId + half + k % (n - half))
                    .run();
            }
        }
        firstId += n;
    }
    if (rows != Rows::kBare) {
        for (const std::string& sql : indexes) exec(db, sql);
    }
    exec(db, "COMMIT");
    sqlite3_close(db);
}

void BM_SqliteFloorAeCopies(benchmark::State& state) {
    const auto rows = static_cast<Rows>(state.range(0));
    const prosodb::testing::TempDir dir;
    for (auto _ : state) writeRows(dir / fmt::format("floor{}.prosodb", state.range(0)), rows);
    state.counters["items"] = static_cast<double>(kItems);
    state.counters["closure"] = rows == Rows::kWithClosure ? static_cast<double>(kDominance) : 0.0;
}
// 0: item, label and link rows only; 1: and their secondary indexes; 2: and the dominance closure.
BENCHMARK(BM_SqliteFloorAeCopies)
    ->Arg(0)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
