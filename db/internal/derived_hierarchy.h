// db/internal/derived_hierarchy.h: what the store derives from a bundle's items and links:
// the dominance closure and the times of ITEM-level items.
#pragma once

#include <cstdint>
#include <optional>
#include <unordered_map>
#include <utility>
#include <vector>

#include "schema/hierarchy.h"

namespace prosodb::db::internal {

struct DerivedHierarchy {
    // Every (ancestor, descendant) pair of local ids joined by a chain of links.
    std::vector<std::pair<std::int64_t, std::int64_t>> dominance;
    // For ITEM-level items with timed descendants: first sample and emuR's sample_end
    // (start + duration of the latest SEGMENT descendant; EVENT points when no SEGMENT).
    std::unordered_map<std::int64_t, std::pair<std::int64_t, std::int64_t>> times;
};

// Computed in memory from a validated annotation (links form no cycle, ids exist).
DerivedHierarchy deriveHierarchy(const schema::HierarchyDef& def, const schema::Annotation& annotation);

}  // namespace prosodb::db::internal
