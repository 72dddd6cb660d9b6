// db/internal/eql/hit_sets.h: runs a sequence-free query plan in C++ over index range scans of the
// store.
#pragma once

#include <vector>

#include "db/internal/eql/catalog.h"
#include "db/internal/eql/compiler.h"
#include "schema/session.h"

namespace prosodb::db::internal {
class Database;
}

namespace prosodb::db::eql {

// The items a plan's query returns (each hit's projected item, else the hit), ascending and
// distinct: the same set as the compiled SQL's root. Label terms read the label index; function
// terms read their two levels from the (level, bundle, seq_idx) index and the link table (or the
// dominance closure) by ranges of the outer level's ids; domination walks the closure from the
// side with fewer closure rows. Throws the store's errors only.
std::vector<schema::RowId> planItems(internal::Database& db,
                                     const Catalog& catalog,
                                     const PlanNode& plan);

}  // namespace prosodb::db::eql
