// db/eql/result.h: a query's answer, row for row as emuR's segment list (emuRsegs tibble).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "schema/session.h"

namespace prosodb::db::eql {

// emuR numbers the items of a level in a bundle from 1 (start_item_seq_idx of the first is 1);
// the store numbers them from 0. Rows carry emuR's numbers, so that every output of a result
// (tables, CSV, JSON, the studio) gives what emuR gives; the engine converts where it looks
// items up.
constexpr std::int64_t kEmuRSeqIdxBase = 1;

// One hit: a single item or a chain of consecutive items on one level. Times follow emuR:
// SEGMENT start = (sample_start - 0.5) / rate (0 when sample_start is 0), end =
// (sample_end + 0.5) / rate, in ms; EVENT start = sample_point / rate, end = 0; ITEM levels
// take the span of their time-bearing descendants and have no times (nullopt) when there are
// none or times were not asked for. EVENT chains: sample_end is the first event's point, as
// emuR's. A row of requery with nothing to point at has `missing` set and only bundle,
// session and sample_rate filled, for the engine and the studio; emuR's NA row, which the
// CLI prints, is NA in every column.
struct ResultRow {
    std::string labels;  // The attribute's labels of the chain, joined with "->".
    std::optional<double> startMs;
    std::optional<double> endMs;
    std::string session;
    std::string bundle;
    std::int64_t startItemId = 0;  // Bundle-local ids (the _annot.json ids).
    std::int64_t endItemId = 0;
    std::string level;
    std::string attribute;
    std::int64_t startItemSeqIdx = 0;  // emuR's numbering (kEmuRSeqIdxBase), not the store's.
    std::int64_t endItemSeqIdx = 0;
    std::string type;  // "ITEM", "SEGMENT" or "EVENT".
    std::optional<std::int64_t> sampleStart;
    std::optional<std::int64_t> sampleEnd;
    double sampleRate = 0.0;  // Hz.
    bool missing = false;

    // Corpus row ids, for requery and track extraction.
    schema::RowId bundleId = 0;
    schema::RowId startRowId = 0;
    schema::RowId endRowId = 0;
};

// The column names of a result, in emuR's order (without db_uuid).
inline const std::vector<std::string>& resultColumns() {
    static const std::vector<std::string> kColumns{
        "labels",           "start",       "end",          "session",    "bundle",
        "start_item_id",    "end_item_id", "level",        "attribute",  "start_item_seq_idx",
        "end_item_seq_idx", "type",        "sample_start", "sample_end", "sample_rate"};
    return kColumns;
}

using ResultList = std::vector<ResultRow>;

}  // namespace prosodb::db::eql
