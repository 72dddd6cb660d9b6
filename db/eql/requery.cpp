// db/eql/requery.cpp: requery_seq and requery_hier, one output row per input row.
#include <algorithm>
#include <utility>

#include <fmt/format.h>

#include "db/internal/eql/engine_impl.h"
#include "schema/error.h"

namespace prosodb::db::eql {

using schema::ErrorKind;

namespace {

ResultRow missingRow(const ResultRow& from) {
    ResultRow row;
    row.missing = true;
    row.session = from.session;
    row.bundle = from.bundle;
    row.bundleId = from.bundleId;
    row.sampleRate = from.sampleRate;
    return row;
}

std::size_t attributeOf(const Catalog& c, const ResultRow& row, std::size_t index) {
    for (std::size_t i = 0; i < c.attributes.size(); ++i) {
        if (c.attributes[i].name == row.attribute &&
            c.levels[c.attributes[i].level].name == row.level)
            return i;
    }
    throw schema::Error(
        ErrorKind::kNotFound, fmt::format("requery row {}", index + 1),
        fmt::format("the corpus has no attribute {} on level {}", row.attribute, row.level));
}

}  // namespace

namespace {

std::optional<schema::RowId> itemAt(internal::Database& db,
                                    std::unique_ptr<internal::Statement>& q,
                                    std::int64_t levelId,
                                    schema::RowId bundleId,
                                    std::int64_t seqIdx) {
    if (!q)
        q = std::make_unique<internal::Statement>(
            db, "SELECT id FROM item WHERE level_id = ?1 AND bundle_id = ?2 AND seq_idx = ?3");
    q->reset();
    q->bind(1, levelId).bind(2, bundleId).bind(3, seqIdx);
    if (!q->step()) return std::nullopt;
    return q->int64(0);
}

}  // namespace

ResultList QueryEngine::requerySeq(const ResultList& rows, const SeqRequery& how) {
    Impl& e = *m_impl;
    const ReadTransaction read(e.db);
    if (how.length < 1) {
        throw schema::Error(ErrorKind::kInvalidArgument, "requery",
                            fmt::format("length {} is not positive", how.length));
    }
    const Catalog& c = e.catalog();
    ResultList out;
    out.reserve(rows.size());
    for (std::size_t i = 0; i < rows.size(); ++i) {
        const ResultRow& row = rows[i];
        if (row.missing) {
            out.push_back(missingRow(row));
            continue;
        }
        const std::size_t attribute = attributeOf(c, row, i);
        const std::size_t level = c.attributes[attribute].level;
        const std::int64_t levelId = c.levels[level].id;
        // The store's numbering: the row carries emuR's.
        const std::int64_t first =
            (how.fromEnd ? row.endItemSeqIdx : row.startItemSeqIdx) - kEmuRSeqIdxBase + how.offset;
        const std::int64_t last = first + how.length - 1;
        const auto firstId =
            first < 0 ? std::nullopt : itemAt(e.db, e.m_itemAt, levelId, row.bundleId, first);
        const auto lastId =
            firstId ? itemAt(e.db, e.m_itemAt, levelId, row.bundleId, last) : std::nullopt;
        if (!firstId || !lastId) {
            if (!how.ignoreOutOfBounds) {
                throw schema::Error(
                    ErrorKind::kInvalidArgument, fmt::format("requery row {}", i + 1),
                    fmt::format("items {} to {} of level {} are out of bounds in bundle {}/{}",
                                first + kEmuRSeqIdxBase, last + kEmuRSeqIdxBase, row.level,
                                row.session, row.bundle));
            }
            out.push_back(missingRow(row));
            continue;
        }
        out.push_back(
            e.rowFor(*firstId, *lastId, attribute, e.timeSource(level, std::nullopt, true)));
    }
    return out;
}

ResultList QueryEngine::requeryHier(const ResultList& rows, const HierRequery& how) {
    Impl& e = *m_impl;
    const ReadTransaction read(e.db);
    const Catalog& c = e.catalog();
    const CatalogAttribute* target = c.findAttribute(how.level);
    if (!target) {
        throw schema::Error(
            ErrorKind::kNotFound, fmt::format("requery level '{}'", how.level),
            fmt::format("no such level or attribute; the attributes are: {}", c.attributeNames()));
    }
    const std::size_t targetAttribute = static_cast<std::size_t>(target - c.attributes.data());
    const std::size_t targetLevel = target->level;
    const std::int64_t targetLevelId = c.levels[targetLevel].id;
    const TimeSource times = e.timeSource(targetLevel, how.timeRefLevel, how.calcTimes);
    // As emuR's query_hierarchyWalk: the lowest and highest seq_idx of the `to` level's items
    // linked to any item of a chain (from..last on its level), so that an item with nothing
    // linked on the way (a Word without a Tone) adds nothing.
    internal::Statement walkDown(
        e.db,
        "SELECT min(c.seq_idx), max(c.seq_idx) FROM item ui "
        "JOIN dominance d ON d.ancestor_id = ui.id JOIN item c ON c.id = d.descendant_id "
        "WHERE ui.level_id = ?1 AND ui.bundle_id = ?2 AND ui.seq_idx BETWEEN ?3 AND ?4 "
        "AND c.level_id = ?5");
    internal::Statement walkUp(
        e.db,
        "SELECT min(c.seq_idx), max(c.seq_idx) FROM item ui "
        "JOIN dominance d ON d.descendant_id = ui.id JOIN item c ON c.id = d.ancestor_id "
        "WHERE ui.level_id = ?1 AND ui.bundle_id = ?2 AND ui.seq_idx BETWEEN ?3 AND ?4 "
        "AND c.level_id = ?5");
    using Span = std::optional<std::pair<std::int64_t, std::int64_t>>;
    auto walk = [&](bool down, std::int64_t fromLevelId, schema::RowId bundleId, std::int64_t lo,
                    std::int64_t hi, std::int64_t toLevelId) -> Span {
        internal::Statement& q = down ? walkDown : walkUp;
        q.reset();
        q.bind(1, fromLevelId).bind(2, bundleId).bind(3, lo).bind(4, hi).bind(5, toLevelId);
        if (!q.step() || q.isNull(0)) return std::nullopt;
        return std::make_pair(q.int64(0), q.int64(1));
    };
    // emuR takes a second way up when any row of the list is a chain: each row then gets the
    // target items whose span on the row's level holds the whole chain, one row each (a chain
    // across two syllables has no Syllable and gets an NA row).
    const bool anyChain = std::any_of(rows.begin(), rows.end(), [](const ResultRow& r) {
        return !r.missing && r.startItemSeqIdx != r.endItemSeqIdx;
    });
    ResultList out;
    out.reserve(rows.size());
    for (std::size_t i = 0; i < rows.size(); ++i) {
        const ResultRow& row = rows[i];
        if (row.missing) {
            out.push_back(missingRow(row));
            continue;
        }
        const std::size_t level = c.attributes[attributeOf(c, row, i)].level;
        const std::int64_t levelId = c.levels[level].id;
        // The store's numbering: the row carries emuR's.
        const std::int64_t first = row.startItemSeqIdx - kEmuRSeqIdxBase;
        const std::int64_t last = row.endItemSeqIdx - kEmuRSeqIdxBase;
        Span span;
        if (level == targetLevel) {
            span = std::make_pair(first, last);
        } else {
            const bool down = c.dominates(level, targetLevel);
            if (!down && !c.dominates(targetLevel, level)) {
                throw schema::Error(ErrorKind::kInvalidArgument,
                                    fmt::format("requery row {}", i + 1),
                                    fmt::format("levels {} and {} are not linked by the hierarchy",
                                                row.level, c.levels[targetLevel].name));
            }
            span = walk(down, levelId, row.bundleId, first, last, targetLevelId);
            if (!down && anyChain && span) {
                const std::size_t before = out.size();
                for (std::int64_t s = span->first; s <= span->second; ++s) {
                    const Span under = walk(true, targetLevelId, row.bundleId, s, s, levelId);
                    if (!under || under->first > first || under->second < last) continue;
                    if (const auto id = itemAt(e.db, e.m_itemAt, targetLevelId, row.bundleId, s)) {
                        out.push_back(e.rowFor(*id, *id, targetAttribute, times));
                    }
                }
                if (out.size() == before) out.push_back(missingRow(row));
                continue;
            }
        }
        if (!span) {
            out.push_back(missingRow(row));
            continue;
        }
        const auto [lo, hi] = *span;
        if (how.collapse) {
            const auto firstId = itemAt(e.db, e.m_itemAt, targetLevelId, row.bundleId, lo);
            const auto lastId = itemAt(e.db, e.m_itemAt, targetLevelId, row.bundleId, hi);
            if (!firstId || !lastId) {
                out.push_back(missingRow(row));
                continue;
            }
            out.push_back(e.rowFor(*firstId, *lastId, targetAttribute, times));
        } else {
            for (std::int64_t s = lo; s <= hi; ++s) {
                const auto id = itemAt(e.db, e.m_itemAt, targetLevelId, row.bundleId, s);
                if (id) out.push_back(e.rowFor(*id, *id, targetAttribute, times));
            }
        }
    }
    return out;
}

}  // namespace prosodb::db::eql
