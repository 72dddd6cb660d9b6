// schema/edit.h: one entry of the corpus's edit log.
#pragma once

#include <optional>
#include <string>

#include "schema/session.h"

namespace prosodb::schema {

// before and after are JSON documents that together let the edit be undone and redone.
struct EditRecord {
    RowId id = 0;
    std::string time;  // ISO 8601 UTC, set by the store.
    std::string user;
    std::optional<RowId> bundleId;
    std::string operation;  // "move-boundary", "set-label"...
    std::string before = "{}";
    std::string after = "{}";
    bool undone = false;
};

}  // namespace prosodb::schema
