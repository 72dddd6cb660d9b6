// db/internal/eql/engine_impl.h: the query engine's private state, shared by its source files.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

#include "db/eql/query_engine.h"
#include "db/internal/eql/catalog.h"
#include "db/internal/eql/compiler.h"
#include "db/internal/eql/item_reader.h"
#include "db/internal/sqlite.h"

namespace prosodb::db::eql {

// Where an ITEM level's times come from: the store's derived span (default), a chosen SEGMENT
// level (when several are below), or nowhere (calcTimes false).
struct TimeSource {
    bool none = false;
    std::optional<std::int64_t> refLevelId;
};

// A bundle as rows show it; rank is its place in emuR's order (session, then bundle name).
struct BundleInfo {
    std::string name;
    std::string session;
    double sampleRate = 0;
    std::size_t rank = 0;
};

// One read transaction around a query or requery: one snapshot for all its statements, and one
// file lock instead of one per statement run.
class ReadTransaction {
public:
    explicit ReadTransaction(internal::Database& db);
    ~ReadTransaction();
    ReadTransaction(const ReadTransaction&) = delete;
    ReadTransaction& operator=(const ReadTransaction&) = delete;

private:
    internal::Database& m_db;
};

struct QueryEngine::Impl {
    explicit Impl(const std::filesystem::path& file);

    internal::Database db;
    std::string lastSql;

    // The definitions and bundles, read again when the corpus changed since the last call.
    const Catalog& catalog();
    const BundleInfo& bundle(schema::RowId id);
    ResultList run(std::string_view eql, const QueryOptions& options);
    // Which bundle ranks the patterns select (all when both are empty).
    std::vector<bool> bundleFilter(const QueryOptions& options);
    // kInvalidArgument when the level's times are ambiguous or the reference is no SEGMENT
    // level below it.
    TimeSource timeSource(std::size_t level,
                          const std::optional<std::string>& timeRef,
                          bool calcTimes);
    // Fills a row (all but labels) of the chain from `first` to `last` (equal for one item).
    void readRow(const ItemColumns& first,
                 const ItemColumns& last,
                 std::size_t attribute,
                 const TimeSource& times,
                 ResultRow& row);
    // The rows of the ascending item ids a plan gave, in emuR's order, of the kept bundles.
    ResultList planRows(const std::vector<schema::RowId>& ids,
                        std::size_t attribute,
                        const TimeSource& times,
                        const std::vector<bool>& keep);
    // The rows of single items (any order) with their labels (moved from), in emuR's order, of
    // the kept bundles.
    ResultList itemRows(const std::vector<ItemColumns>& items,
                        std::vector<std::string>& labels,
                        std::size_t attribute,
                        const TimeSource& times,
                        const std::vector<bool>& keep);
    // The row of the chain from item `first` to item `last` (row ids), labels included.
    ResultRow rowFor(schema::RowId first,
                     schema::RowId last,
                     std::size_t attribute,
                     const TimeSource& times);
    std::string chainLabels(schema::RowId bundleId,
                            std::int64_t levelId,
                            std::int64_t attributeId,
                            std::int64_t firstSeq,
                            std::int64_t lastSeq);
    // First sample (end false) or emuR's sample_end (end true) of the item's descendants on a
    // level.
    std::optional<std::int64_t> spanOn(schema::RowId item, std::int64_t levelId, bool end);

    std::optional<Catalog> m_catalog;
    std::unordered_map<schema::RowId, BundleInfo> m_bundles;
    std::int64_t m_catalogVersion = -1;
    std::size_t m_lastHits = 0;  // To reserve the next result's rows at once.
    std::unique_ptr<internal::Statement> m_spanStart;
    std::unique_ptr<internal::Statement> m_spanEnd;
    std::unique_ptr<internal::Statement> m_chainLabels;
    std::unique_ptr<internal::Statement> m_rowFor;
    std::unique_ptr<internal::Statement> m_itemAt;
    ItemReader m_reader{db};
};

}  // namespace prosodb::db::eql
