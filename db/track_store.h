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
    std::int64_t version = 0;  // The current version: 0, or its newest hand correction's.
};

// One hand-corrected version of a track, for listings.
struct TrackVersionInfo {
    std::int64_t version = 0;  // >= 1.
    schema::RowId editId = 0;  // The edit-log entry that made it.
    bool undone = false;       // Its edit is undone: not current, redo brings it back.
    std::string created;       // ISO 8601 UTC.
};

// Reached through Corpus::tracks().
class TrackStore {
public:
    explicit TrackStore(internal::Database& db) : m_db(db) {}

    // Stores the track, replacing a track of the same name in the bundle (and with it all its
    // hand-corrected versions: see hasCorrections). kInvalidArgument for an empty name, a
    // non-positive frame rate, no columns, or values that are not a whole number of frames;
    // kNotFound for an unknown bundle.
    schema::RowId put(const schema::Track& track);
    // The track's current version: its newest hand correction whose edit is not undone, else
    // the values as stored by put (version 0). nullopt when the bundle has no such track.
    std::optional<schema::Track> find(schema::RowId bundleId, const std::string& name) const;
    // One version: 0 for the original, n for the n-th correction (also an undone one, until a
    // new edit discards it). nullopt when the track or that version does not exist.
    std::optional<schema::Track> find(schema::RowId bundleId,
                                      const std::string& name,
                                      std::int64_t version) const;
    // The track's hand-corrected versions, oldest first (empty for an unknown track).
    std::vector<TrackVersionInfo> versions(schema::RowId bundleId, const std::string& name) const;
    // True when the track has a correction that is not undone, which put would lose.
    bool hasCorrections(schema::RowId bundleId, const std::string& name) const;
    // Stores `values` as version (the track's highest + 1) of track `trackId`, made by edit-log
    // entry `editId`; returns the version. For db/track_editor, inside its transaction.
    // kInvalidArgument when the values are not the track's frames × columns; kNotFound for an
    // unknown track.
    std::int64_t addVersion(schema::RowId trackId,
                            const std::vector<double>& values,
                            schema::RowId editId);
    // All tracks, or one bundle's, ordered by bundle and name.
    std::vector<TrackSummary> list(std::optional<schema::RowId> bundleId = std::nullopt) const;
    // kNotFound when the bundle has no such track.
    void remove(schema::RowId bundleId, const std::string& name);

private:
    internal::Database& m_db;
};

}  // namespace prosodb::db
