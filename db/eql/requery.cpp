// db/eql/requery.cpp: requery_seq and requery_hier, one output row per input row.
#include <fmt/format.h>

#include "db/eql/engine_impl.h"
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
        if (c.attributes[i].name == row.attribute && c.levels[c.attributes[i].level].name == row.level) return i;
    }
    throw schema::Error(ErrorKind::kNotFound, fmt::format("requery row {}", index + 1),
                        fmt::format("the corpus has no attribute {} on level {}", row.attribute, row.level));
}

}  // namespace

namespace {

std::optional<schema::RowId> itemAt(internal::Database& db, std::unique_ptr<internal::Statement>& q,
                                    std::int64_t levelId, schema::RowId bundleId, std::int64_t seqIdx) {
    if (!q) q = std::make_unique<internal::Statement>(db, "SELECT id FROM item WHERE level_id = ?1 AND bundle_id = ?2 AND seq_idx = ?3");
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
        const std::int64_t first = (how.fromEnd ? row.endItemSeqIdx : row.startItemSeqIdx) + how.offset;
        const std::int64_t last = first + how.length - 1;
        const auto firstId = first < 0 ? std::nullopt : itemAt(e.db, e.m_itemAt, levelId, row.bundleId, first);
        const auto lastId = firstId ? itemAt(e.db, e.m_itemAt, levelId, row.bundleId, last) : std::nullopt;
        if (!firstId || !lastId) {
            if (!how.ignoreOutOfBounds) {
                throw schema::Error(ErrorKind::kInvalidArgument, fmt::format("requery row {}", i + 1),
                                    fmt::format("items {} to {} of level {} are out of bounds in bundle {}/{}", first,
                                                last, row.level, row.session, row.bundle));
            }
            out.push_back(missingRow(row));
            continue;
        }
        out.push_back(e.rowFor(*firstId, *lastId, attribute, e.timeSource(level, std::nullopt, true)));
    }
    return out;
}

ResultList QueryEngine::requeryHier(const ResultList& rows, const HierRequery& how) {
    Impl& e = *m_impl;
    const ReadTransaction read(e.db);
    const Catalog& c = e.catalog();
    const CatalogAttribute* target = c.findAttribute(how.level);
    if (!target) {
        throw schema::Error(ErrorKind::kNotFound, fmt::format("requery level '{}'", how.level),
                            fmt::format("no such level or attribute; the attributes are: {}", c.attributeNames()));
    }
    const std::size_t targetAttribute = static_cast<std::size_t>(target - c.attributes.data());
    const std::size_t targetLevel = target->level;
    const std::int64_t targetLevelId = c.levels[targetLevel].id;
    const TimeSource times = e.timeSource(targetLevel, how.timeRefLevel, how.calcTimes);
    auto spanEnd = [&](schema::RowId item, bool down, bool max) -> std::optional<std::int64_t> {
        internal::Statement q(e.db, fmt::format("SELECT {}(c.seq_idx) FROM dominance d JOIN item c ON c.id = d.{} "
                                                "WHERE d.{} = ?1 AND c.level_id = ?2",
                                                max ? "max" : "min", down ? "descendant_id" : "ancestor_id",
                                                down ? "ancestor_id" : "descendant_id"));
        q.bind(1, item).bind(2, targetLevelId);
        if (!q.step() || q.isNull(0)) return std::nullopt;
        return q.int64(0);
    };
    ResultList out;
    out.reserve(rows.size());
    for (std::size_t i = 0; i < rows.size(); ++i) {
        const ResultRow& row = rows[i];
        if (row.missing) {
            out.push_back(missingRow(row));
            continue;
        }
        const std::size_t level = c.attributes[attributeOf(c, row, i)].level;
        std::optional<std::int64_t> lo;
        std::optional<std::int64_t> hi;
        if (level == targetLevel) {
            lo = row.startItemSeqIdx;
            hi = row.endItemSeqIdx;
        } else {
            const bool down = c.dominates(level, targetLevel);
            if (!down && !c.dominates(targetLevel, level)) {
                throw schema::Error(ErrorKind::kInvalidArgument, fmt::format("requery row {}", i + 1),
                                    fmt::format("levels {} and {} are not linked by the hierarchy", row.level,
                                                c.levels[targetLevel].name));
            }
            lo = spanEnd(row.startRowId, down, false);
            hi = spanEnd(row.endRowId, down, true);
        }
        if (!lo || !hi || *lo > *hi) {
            out.push_back(missingRow(row));
            continue;
        }
        if (how.collapse) {
            const auto first = itemAt(e.db, e.m_itemAt, targetLevelId, row.bundleId, *lo);
            const auto last = itemAt(e.db, e.m_itemAt, targetLevelId, row.bundleId, *hi);
            if (!first || !last) {
                out.push_back(missingRow(row));
                continue;
            }
            out.push_back(e.rowFor(*first, *last, targetAttribute, times));
        } else {
            for (std::int64_t s = *lo; s <= *hi; ++s) {
                const auto id = itemAt(e.db, e.m_itemAt, targetLevelId, row.bundleId, s);
                if (id) out.push_back(e.rowFor(*id, *id, targetAttribute, times));
            }
        }
    }
    return out;
}

}  // namespace prosodb::db::eql
