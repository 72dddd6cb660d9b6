// db/fit_store.h: fits of a rig to a take, frame by frame.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "schema/fit.h"

namespace prosodb::db {

namespace internal {
class Database;
}

// A fit without its per-frame data, for listings.
struct FitSummary {
    schema::RowId id = 0;
    schema::RowId takeId = 0;
    schema::RowId rigId = 0;
    std::string method;
    std::int64_t frames = 0;
    std::optional<double> noiseFloor;  // mm.
    std::string created;
};

// Reached through Corpus::fits().
class FitStore {
public:
    explicit FitStore(internal::Database& db) : m_db(db) {}

    // kInvalidArgument unless values hold frames × parameters, errors frames × stages and
    // outcomes frames entries, and method is not empty; kNotFound for an unknown take or rig.
    schema::RowId add(const schema::Fit& fit);
    schema::Fit get(schema::RowId id) const;  // kNotFound when there is none.
    // All fits, or one take's, newest last.
    std::vector<FitSummary> list(std::optional<schema::RowId> takeId = std::nullopt) const;
    void remove(schema::RowId id);

private:
    internal::Database& m_db;
};

}  // namespace prosodb::db
