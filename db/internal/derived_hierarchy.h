// db/internal/derived_hierarchy.h: what the store derives from a bundle's items and links:
// the dominance closure and the times of ITEM-level items.
#pragma once

#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include "schema/hierarchy.h"

namespace prosodb::db::internal {

// Items are named by their index in annotation.items, so that a writer that inserts them in
// that order maps an index to its row without a lookup by local id.
struct DerivedHierarchy {
    // Every (ancestor, descendant) pair of item indexes joined by a chain of links, sorted by
    // ancestor, then descendant (the order of the dominance table's primary key).
    std::vector<std::pair<std::uint32_t, std::uint32_t>> dominance;
    // One per item: for ITEM-level items with timed descendants, first sample and emuR's
    // sample_end (start + duration of the latest SEGMENT descendant; EVENT points when no
    // SEGMENT); nullopt otherwise.
    std::vector<std::optional<std::pair<std::int64_t, std::int64_t>>> times;
};

// Computed in memory from a validated annotation (links form no cycle, ids exist).
DerivedHierarchy deriveHierarchy(const schema::HierarchyDef& def,
                                 const schema::Annotation& annotation);

}  // namespace prosodb::db::internal
