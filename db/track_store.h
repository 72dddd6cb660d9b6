// db/track_store.h: sampled tracks of bundles (F0, intensity, imported SSFF).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "schema/track.h"

namespace prosodb::db {

namespace internal {
class Database;
}

// A track without its values, for listings.
struct TrackSummary {
    schema::RowId id = 0;
    schema::RowId bundleId = 0;
    std::string name;
    double frameRate = 0.0;  // Hz.
    std::int64_t frames = 0;
    int columns = 1;
    std::string unit;
    std::string algorithm;
};

// Reached through Corpus::tracks().
class TrackStore {
public:
    explicit TrackStore(internal::Database& db) : m_db(db) {}

    // Stores the track, replacing a track of the same name in the bundle. kInvalidArgument
    // for an empty name, a non-positive frame rate, no columns, or values that are not a
    // whole number of frames; kNotFound for an unknown bundle.
    schema::RowId put(const schema::Track& track);
    std::optional<schema::Track> find(schema::RowId bundleId, const std::string& name) const;
    // All tracks, or one bundle's, ordered by bundle and name.
    std::vector<TrackSummary> list(std::optional<schema::RowId> bundleId = std::nullopt) const;
    // kNotFound when the bundle has no such track.
    void remove(schema::RowId bundleId, const std::string& name);

private:
    internal::Database& m_db;
};

}  // namespace prosodb::db
