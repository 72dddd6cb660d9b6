// db/internal/edit_state.h: the item states an edit-log entry holds, and replaying them onto
// a bundle's annotation (for edits, undo and redo alike).
#pragma once

#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "schema/hierarchy.h"

namespace prosodb::db::internal {

// An item's state: {"level", "id", "start"/"dur"/"point" when set, "labels": {attribute: value}},
// plus "links": [[from, to, label], ...] (every link touching the item, sorted) when withLinks.
// Entries written before links were recorded lack "links"; replaying them leaves links alone.
nlohmann::json itemState(const schema::Annotation& annotation,
                         const schema::Item& item,
                         bool withLinks);
// The state of an item that does not exist: before an insertion, after a deletion.
nlohmann::json absentState(const std::string& level, std::int64_t localId);

// Replays an edit onto `annotation` in memory: checks that every state of `expected` holds now
// (kConflict naming the item when one does not), then makes every state of `target` hold:
// absent items are removed with their links, new ones are inserted among their level's items by
// time (SEGMENT start, EVENT point), and "links" replace the item's links. `where` prefixes errors.
void replayStates(schema::Annotation& annotation,
                  const nlohmann::json& expected,
                  const nlohmann::json& target,
                  const std::string& where);

}  // namespace prosodb::db::internal
