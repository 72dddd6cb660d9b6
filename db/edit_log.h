// db/edit_log.h: the corpus's log of boundary, label and track edits, for undo, redo and audit.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "schema/edit.h"

namespace prosodb::db {

namespace internal {
class Database;
}

// Reached through Corpus::editLog(). Append an entry in the same Transaction as the edit it
// records, so that the two land together or not at all.
// One line saying what an entry changed, item by item, from its before and after states:
// "Phonetic 147: start 3749 -> 3800, dur 1389 -> 1338", "added Tone 190 at 9000 'L-'",
// "deleted Phonetic 148"; track corrections the track, bundle and change: "f0 of 0000/b1:
// 12 frames 0.512–0.633 s deleted". Entries whose states are neither give their operation.
std::string describeEdit(const schema::EditRecord& record);

class EditLog {
public:
    explicit EditLog(internal::Database& db) : m_db(db) {}

    // kInvalidArgument for an empty operation or user; the time is set to now.
    schema::RowId append(const schema::EditRecord& record);
    // Entries oldest first; only one bundle's when bundleId is set; at most `limit` newest.
    std::vector<schema::EditRecord> entries(std::optional<schema::RowId> bundleId = std::nullopt,
                                            std::size_t limit = 1000) const;
    // The newest entry not undone (what undo reverts) and the oldest undone one (what redo
    // re-applies); nullopt when there is none. Each reads the log from one end up to the row.
    std::optional<schema::EditRecord> newestDone() const;
    std::optional<schema::EditRecord> oldestUndone() const;
    // Marks an entry undone or redone. kNotFound when there is none.
    void setUndone(schema::RowId id, bool undone);
    // Drops the undone entries, as a new edit after undo does.
    void discardUndone();

private:
    internal::Database& m_db;
};

}  // namespace prosodb::db
