// db/internal/eql/compiler.h: an EQL parse tree to one SQL statement over the store's tables.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "db/internal/eql/ast.h"
#include "db/internal/eql/catalog.h"

namespace prosodb::db::internal {
class Database;
}

namespace prosodb::db::eql {

// One term of a conjunction, for the engine's own evaluation (hit_sets.h). A label term is
// `sql` selecting the matching item_ids from the label index, binding `params` to ?1..; a
// function term names its levels (store ids) and whether a link definition joins them directly
// (the link table suffices) or only the dominance closure does.
struct PlanTerm {
    enum class Kind { kLabel, kPosition, kCount };
    Kind kind = Kind::kLabel;
    std::string sql;
    std::vector<std::string> params;
    std::int64_t outerLevelId = 0;
    std::int64_t innerLevelId = 0;
    bool direct = false;
    PositionFn fn = PositionFn::kStart;
    bool value = true;  // Start/Medial/End(...) = 1 (true) or 0.
    CountOp op = CountOp::kEqual;
    std::int64_t count = 0;
};

// A query without sequences as a tree of single-item hit sets: a conjunction of terms on
// `level`, or a domination of two such trees (leftAbove: the left side is the upper level).
struct PlanNode {
    bool domination = false;
    std::size_t level = 0;  // Index into Catalog::levels.
    std::vector<PlanTerm> terms;
    bool projected = false;  // A conjunction with the query's '#'.
    std::unique_ptr<PlanNode> left;
    std::unique_ptr<PlanNode> right;
    bool leftAbove = false;
};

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
    // Set when the query has no sequence: then the engine evaluates this plan itself (which
    // gives the same hits as the SQL, faster) and the SQL is only what --explain shows.
    std::unique_ptr<PlanNode> plan;
};

// Resolves names against the catalog and generates the SQL: label terms become IN lists on
// the label index (label groups expanded; regular expressions are matched against the
// attribute's distinct labels, read from `db`, with unanchored ECMAScript search as emuR's
// REGEXP), sequences join on seq_idx + 1, domination joins the dominance closure (a lower
// hit must lie wholly in the span of lower-level items that its upper hit dominates, as in
// emuR), Start/Medial/End and Num compare each child's seq_idx with its parent's span.
// Throws the parser's kParse error (unknown attribute, bad regex) or kInvalidArgument
// (sides on one level, levels not linked, conjunction across levels), pointing at the place.
// For a query with a plan the SQL is shaped without reading label counts.
CompiledQuery compileQuery(const Query& query, const Catalog& catalog, internal::Database& db);

}  // namespace prosodb::db::eql
