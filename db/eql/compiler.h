// db/eql/compiler.h: an EQL parse tree to one SQL statement over the store's tables.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "db/eql/ast.h"
#include "db/eql/catalog.h"

namespace prosodb::db::internal {
class Database;
}

namespace prosodb::db::eql {

// The compiled query: `ctes` is a WITH clause whose last table, `root`, holds the hits as
// (rs, re): the row ids of the first and last item of each distinct hit (equal for single
// items; the projected item's when the query has '#'). params[i] binds to ?(i+1).
struct CompiledQuery {
    std::string ctes;
    std::string root;
    std::vector<std::string> params;
    std::size_t resultAttribute = 0;  // Index into Catalog::attributes.
    bool singleItems = false;         // Every hit is one item (rs = re).
    // The root is a conjunction led by a label term of the result attribute: its rows are
    // distinct items and its column v is their label.
    bool labelledRoot = false;
};

// Resolves names against the catalog and generates the SQL: label terms become IN lists on
// the label index (label groups expanded; regular expressions are matched against the
// attribute's distinct labels, read from `db`, with unanchored ECMAScript search as emuR's
// REGEXP), sequences join on seq_idx + 1, domination joins the dominance closure (start
// dominates start and end dominates end, so chains must be wholly dominated), Start/Medial/End
// and Num compare each child's seq_idx with its parent's span.
// Throws the parser's kParse error (unknown attribute, bad regex) or kInvalidArgument
// (sides on one level, levels not linked, conjunction across levels), pointing at the place.
CompiledQuery compileQuery(const Query& query, const Catalog& catalog, internal::Database& db);

}  // namespace prosodb::db::eql
