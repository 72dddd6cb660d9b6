// db/internal/eql/item_reader.h: item rows and labels for many row ids in one statement.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "db/internal/sqlite.h"
#include "schema/hierarchy.h"
#include "schema/session.h"

namespace prosodb::db::eql {

// The item columns a result row is made of (times in samples, as stored).
struct ItemColumns {
    schema::RowId id = 0;
    schema::RowId bundleId = 0;
    std::int64_t localId = 0;
    std::int64_t seqIdx = 0;
    std::optional<std::int64_t> sampleStart;
    std::optional<std::int64_t> sampleDur;
    std::optional<std::int64_t> samplePoint;
    std::optional<std::int64_t> derivedStart;
    std::optional<std::int64_t> derivedEnd;
};

// The columns an ItemColumns is read from, of the item table under `alias`: id, bundle_id,
// local_id, seq_idx and the two time columns of the level type (derived_* for ITEM,
// sample_start/dur for SEGMENT, sample_point and NULL for EVENT); only those, since a row costs
// about a column call each. readItemColumns reads them from column `first` on.
std::string itemColumnsSql(schema::LevelType type, const char* alias);
void readItemColumns(const internal::Statement& q,
                     int first,
                     schema::LevelType type,
                     ItemColumns& item);

// The ids as a JSON array, to bind to json_each(?N): one statement then joins them all, with
// SQLite's per-row cost instead of a statement run per id.
std::string idArray(std::span<const schema::RowId> ids);

// Ascending, distinct ids as runs, each read with one seek: bind to json_each(?N) AS r and join
// with `id_column kIdRunJoin`. An id at most maxGap rows after the end of a run extends it (the
// rows between are read and skipped), since stepping to the next row costs a fraction of a seek.
// The items of a level of a bundle are one run when they were written together, so reading
// most of a level costs a seek per bundle. A run is one integer, its first id << 20 | its
// length - 1 (runs longer than 2^20 ids are split); kUnsupported for ids of 2^43 or more.
struct IdRuns {
    std::string array;  // The JSON array.
    std::size_t runs = 0;
};
IdRuns idRunArray(std::span<const schema::RowId> ids, schema::RowId maxGap);
inline constexpr schema::RowId kRunGap = 2;  // The engine's maxGap.
inline constexpr const char* kIdRunJoin =
    "BETWEEN (r.value >> 20) AND (r.value >> 20) + (r.value & 1048575)";

// Sorts and removes duplicates.
void sortUnique(std::vector<schema::RowId>& ids);

// Where each of a list of distinct ids (any order) is in it: a dense table over their range
// when that is not much wider than their number, else a sorted copy searched by halves.
class IdIndex {
public:
    explicit IdIndex(std::span<const schema::RowId> ids);
    // The id's position in the list, or -1.
    std::int64_t find(schema::RowId id) const;

private:
    schema::RowId m_base = 0;
    std::vector<std::int32_t> m_dense;
    std::vector<std::pair<schema::RowId, std::int32_t>> m_sorted;
};

// Reads through the engine's connection; its statement is prepared once per reader.
class ItemReader {
public:
    explicit ItemReader(internal::Database& db) : m_db(db) {}

    // The rows of ascending, distinct ids of a level of that type, in their order, with the
    // time columns of the type only (itemColumnsSql); kCorrupt naming the id when one is not in
    // the store.
    std::vector<ItemColumns> items(std::span<const schema::RowId> ids, schema::LevelType type);
    // The attribute's label of each ascending, distinct id ("" when the item has none).
    // attributeItems, the items of the attribute's level, chooses between a seek per id and
    // one scan of all the attribute's labels, cheaper when the ids are a good part of them.
    std::vector<std::string> labels(std::span<const schema::RowId> ids,
                                    std::int64_t attributeId,
                                    std::int64_t attributeItems);

private:
    internal::Database& m_db;
    std::optional<internal::Statement> m_items[3];      // By LevelType, reading runs of ids.
    std::optional<internal::Statement> m_itemsById[3];  // By LevelType, a seek per id.
    std::optional<internal::Statement> m_labelSeek;
    std::optional<internal::Statement> m_labelScan;
};

}  // namespace prosodb::db::eql
