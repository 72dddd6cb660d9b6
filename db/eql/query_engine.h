// db/eql/query_engine.h: runs EQL2 queries and requeries over a corpus file.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "db/eql/result.h"

namespace prosodb::db::eql {

struct QueryOptions {
    // Regular expressions (ECMAScript, unanchored search as emuR's REGEXP) that the session
    // and bundle names must match; empty matches everything.
    std::string sessionPattern;
    std::string bundlePattern;
    // emuR's timeRefSegmentLevel: the SEGMENT level that ITEM-level times come from. Needed
    // only when an ITEM result level dominates more than one SEGMENT level (else kInvalidArgument).
    std::optional<std::string> timeRefLevel;
    // false: ITEM-level rows get no times (emuR's calcTimes = FALSE), which is faster.
    bool calcTimes = true;
};

// requery_seq: offset items from the first (fromEnd false) or last item of each chain, length
// items long (>= 1). Out of the bundle's level is kInvalidArgument naming the row, unless
// ignoreOutOfBounds, which gives a `missing` row instead.
struct SeqRequery {
    std::int64_t offset = 0;
    std::int64_t length = 1;
    bool fromEnd = false;
    bool ignoreOutOfBounds = false;
};

// requery_hier: the items of `level` linked (through any number of levels, up or down) to
// any item of each row's chain, from the lowest to the highest seq_idx; collapse gives one
// a->b->c row per input row (a `missing` row where nothing is linked), else one row per item.
// As emuR, going up from a list that holds a chain gives instead, for each row, every item of
// `level` that dominates the whole chain, one row each (a `missing` row where none does).
struct HierRequery {
    std::string level;
    bool collapse = true;
    std::optional<std::string> timeRefLevel;
    bool calcTimes = true;
};

// Opens its own read-only connection to the corpus file (kNotFound when it is missing,
// kCorrupt when it is no corpus). Not thread-safe: one engine per thread.
class QueryEngine {
public:
    explicit QueryEngine(const std::filesystem::path& corpusFile);
    ~QueryEngine();
    QueryEngine(QueryEngine&&) noexcept;
    QueryEngine& operator=(QueryEngine&&) noexcept;

    // Runs an EQL2 query (emu.md §2): rows in emuR's order (session, bundle, seq_idx).
    // Syntax errors and unknown names are kParse errors pointing at the offending character
    // (see parser.h); semantic errors (levels not linked, both sides of ^ on one level,
    // ambiguous times) are kInvalidArgument, pointing there too.
    ResultList query(std::string_view eql, const QueryOptions& options = {});

    // One output row per input row (see SeqRequery / HierRequery). `missing` input rows give
    // `missing` output rows.
    ResultList requerySeq(const ResultList& rows, const SeqRequery& how);
    ResultList requeryHier(const ResultList& rows, const HierRequery& how);

    // The SQL the compiler generated for the last query, for --explain and tests.
    const std::string& lastSql() const;

    struct Impl;

private:
    std::unique_ptr<Impl> m_impl;
};

}  // namespace prosodb::db::eql
