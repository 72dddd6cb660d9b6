// db/take_store.h: motion-capture takes of bundles, raw and derived.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "schema/mocap.h"

namespace prosodb::db {

namespace internal {
class Database;
}

// A take without its frames, for listings.
struct TakeSummary {
    schema::RowId id = 0;
    schema::RowId bundleId = 0;
    std::string name;
    std::string derivation;
    double frameRate = 0.0;  // Hz.
    std::int64_t frames = 0;
    std::size_t markers = 0;
    double audioOffset = 0.0;                   // Seconds.
    std::optional<schema::RowId> sourceTakeId;  // Derived takes: the take they were made from.
    std::string settings =
        "{}";  // JSON; a synthetic take's has "synthetic" (pipeline/synthetic_mark.h).
};

// Reached through Corpus::takes().
class TakeStore {
public:
    explicit TakeStore(internal::Database& db) : m_db(db) {}

    // Adds a take. kInvalidArgument unless positions hold frames × markers × 3 values,
    // valid frames × markers flags, transforms are empty or frames × 12, residuals empty or
    // frames; kConflict when the bundle has a take of that name; kNotFound for an unknown
    // bundle or source take.
    schema::RowId add(const schema::MocapTake& take);
    // kNotFound when there is none; kCorrupt when its blobs disagree with its header.
    schema::MocapTake get(schema::RowId id) const;
    std::vector<TakeSummary> list(std::optional<schema::RowId> bundleId = std::nullopt) const;
    // Removes a take and the takes and fits derived from it.
    void remove(schema::RowId id);

private:
    internal::Database& m_db;
};

}  // namespace prosodb::db
