// db/internal/eql/hit_sets.cpp: conjunctions, Num/Start/Medial/End and domination as sorted id
// sets.
#include "db/internal/eql/hit_sets.h"

#include <algorithm>
#include <cstdint>
#include <span>
#include <tuple>
#include <utility>

#include <fmt/format.h>

#include "db/internal/eql/item_reader.h"
#include "db/internal/sqlite.h"

namespace prosodb::db::eql {

namespace {

using schema::RowId;

// One hit of a node: its item s and the projected item p (0 when it has none; row ids start at 1).
struct Hit {
    RowId s = 0;
    RowId p = 0;
    bool operator<(const Hit& o) const { return std::tie(s, p) < std::tie(o.s, o.p); }
    bool operator==(const Hit& o) const = default;
};

// A level's items in (bundle, seq_idx) order.
struct LevelItems {
    std::vector<RowId> id;
    std::vector<std::int64_t> seq;
};

class Runner {
public:
    Runner(internal::Database& db, const Catalog& catalog) : m_db(db), m_catalog(catalog) {}

    std::vector<Hit> node(const PlanNode& n) {
        if (n.domination) return domination(n);
        std::vector<RowId> items;
        for (std::size_t i = 0; i < n.terms.size(); ++i) {
            std::vector<RowId> term = termItems(n.terms[i]);
            if (i == 0) {
                items = std::move(term);
                continue;
            }
            std::vector<RowId> both;
            std::set_intersection(items.begin(), items.end(), term.begin(), term.end(),
                                  std::back_inserter(both));
            items = std::move(both);
        }
        std::vector<Hit> hits;
        hits.reserve(items.size());
        for (RowId id : items) hits.push_back({id, n.projected ? id : 0});
        return hits;
    }

private:
    std::vector<RowId> termItems(const PlanTerm& t) {
        if (t.kind != PlanTerm::Kind::kLabel) return functionItems(t);
        internal::Statement q(m_db, t.sql);
        for (std::size_t i = 0; i < t.params.size(); ++i)
            q.bind(static_cast<int>(i + 1), t.params[i]);
        std::vector<RowId> ids;
        while (q.step()) ids.push_back(q.int64(0));
        sortUnique(ids);
        return ids;
    }

    LevelItems levelItems(std::int64_t levelId) {
        LevelItems out;
        internal::Statement q(
            m_db, "SELECT id, seq_idx FROM item WHERE level_id = ?1 ORDER BY bundle_id, seq_idx");
        q.bind(1, levelId);
        while (q.step()) {
            out.id.push_back(q.int64(0));
            out.seq.push_back(q.int64(1));
        }
        return out;
    }

    // Each outer item's span [lo, hi] of dominated inner items, as places in the inner level's
    // (bundle, seq_idx) order, as the SQL's GROUP BY computes it (outer items dominating none
    // have no span and match nothing).
    std::vector<RowId> functionItems(const PlanTerm& t) {
        const LevelItems inner = levelItems(t.innerLevelId);
        const IdIndex innerIndex(inner.id);
        // The outer level's items as runs of ids: each run's closure rows are one range of the
        // table's key, read with one seek, each outer item's rows together.
        std::vector<RowId> outerIds;
        {
            internal::Statement q(m_db, "SELECT id FROM item WHERE level_id = ?1");
            q.bind(1, t.outerLevelId);
            while (q.step()) outerIds.push_back(q.int64(0));
        }
        sortUnique(outerIds);
        const IdIndex outerIndex(outerIds);
        internal::Statement q(
            m_db,
            fmt::format(
                "{} FROM json_each(?1) r CROSS JOIN {} {}",
                t.direct ? "SELECT d.from_id, d.to_id" : "SELECT d.ancestor_id, d.descendant_id",
                t.direct ? "link d ON d.from_id" : "dominance d ON d.ancestor_id", kIdRunJoin));
        q.bind(1, idRunArray(outerIds, kRunGap).array);
        std::vector<RowId> outer;
        std::vector<std::pair<std::int32_t, std::int32_t>> span;
        while (q.step()) {
            const std::int64_t c = innerIndex.find(q.int64(1));
            if (c < 0) continue;
            const RowId p = q.int64(0);
            if (outerIndex.find(p) < 0) continue;  // An item between two of a run.
            if (outer.empty() || outer.back() != p) {
                outer.push_back(p);
                span.emplace_back(-1, -1);
            }
            const auto place = static_cast<std::int32_t>(c);
            auto& [lo, hi] = span.back();
            if (lo < 0 || place < lo) lo = place;
            if (hi < 0 || place > hi) hi = place;
        }
        std::vector<RowId> ids;
        auto addPlaces = [&](std::int32_t from, std::int32_t to) {
            for (std::int32_t k = from; k <= to; ++k)
                ids.push_back(inner.id[static_cast<std::size_t>(k)]);
        };
        for (std::size_t o = 0; o < outer.size(); ++o) {
            const auto [lo, hi] = span[o];
            if (t.kind == PlanTerm::Kind::kCount) {
                const std::int64_t n = inner.seq[static_cast<std::size_t>(hi)] -
                                       inner.seq[static_cast<std::size_t>(lo)] + 1;
                if (compare(n, t.op, t.count)) ids.push_back(outer[o]);
                continue;
            }
            switch (t.fn) {
                case PositionFn::kStart:
                    t.value ? addPlaces(lo, lo) : addPlaces(lo + 1, hi);
                    break;
                case PositionFn::kMedial:
                    if (t.value) {
                        addPlaces(lo + 1, hi - 1);
                    } else {
                        addPlaces(lo, lo);
                        addPlaces(hi, hi);
                    }
                    break;
                case PositionFn::kEnd:
                    t.value ? addPlaces(hi, hi) : addPlaces(lo, hi - 1);
                    break;
            }
        }
        sortUnique(ids);
        return ids;
    }

    static bool compare(std::int64_t n, CountOp op, std::int64_t value) {
        switch (op) {
            case CountOp::kEqual:
                return n == value;
            case CountOp::kNotEqual:
                return n != value;
            case CountOp::kLess:
                return n < value;
            case CountOp::kLessEqual:
                return n <= value;
            case CountOp::kGreater:
                return n > value;
            case CountOp::kGreaterEqual:
                return n >= value;
        }
        return false;
    }

    static std::vector<RowId> distinctItems(const std::vector<Hit>& hits) {
        std::vector<RowId> ids;
        for (const Hit& h : hits) {
            if (ids.empty() || ids.back() != h.s) ids.push_back(h.s);
        }
        return ids;
    }

    // The (upper, lower) item pairs of the closure, read from the side with fewer rows to walk.
    std::vector<std::pair<RowId, RowId>> closurePairs(const std::vector<RowId>& upper,
                                                      std::size_t upperLevel,
                                                      const std::vector<RowId>& lower,
                                                      std::size_t lowerLevel) {
        const double fromLower = static_cast<double>(lower.size()) *
                                 static_cast<double>(m_catalog.levelsAbove(lowerLevel));
        const double fromUpper =
            static_cast<double>(upper.size()) * m_catalog.descendantsPerItem(m_db, upperLevel);
        const bool up = fromUpper < fromLower;
        const std::vector<RowId>& walked = up ? upper : lower;
        const IdIndex otherIndex(up ? lower : upper);
        internal::Statement q(m_db,
                              up ? "SELECT d.ancestor_id, d.descendant_id FROM json_each(?1) j "
                                   "CROSS JOIN dominance d ON d.ancestor_id = j.value"
                                 : "SELECT d.descendant_id, d.ancestor_id FROM json_each(?1) j "
                                   "CROSS JOIN dominance d ON d.descendant_id = j.value");
        q.bind(1, idArray(walked));
        std::vector<std::pair<RowId, RowId>> pairs;
        while (q.step()) {
            const RowId from = q.int64(0);
            const RowId to = q.int64(1);
            if (otherIndex.find(to) < 0) continue;
            pairs.push_back(up ? std::make_pair(from, to) : std::make_pair(to, from));
        }
        return pairs;
    }

    // The left hits whose item dominates (or is dominated by) a right hit's, with the projected
    // item of either side, as the SQL's SELECT DISTINCT gives them.
    std::vector<Hit> domination(const PlanNode& n) {
        const std::vector<Hit> left = node(*n.left);
        const std::vector<Hit> right = node(*n.right);
        const std::vector<RowId> leftIds = distinctItems(left);
        const std::vector<RowId> rightIds = distinctItems(right);
        const auto pairs = n.leftAbove
                               ? closurePairs(leftIds, n.left->level, rightIds, n.right->level)
                               : closurePairs(rightIds, n.right->level, leftIds, n.left->level);
        // Hits are sorted by item: each item's hits are one range.
        auto hitsOf = [](const std::vector<Hit>& hits, RowId item) {
            return std::equal_range(hits.begin(), hits.end(), Hit{item, 0},
                                    [](const Hit& a, const Hit& b) { return a.s < b.s; });
        };
        std::vector<Hit> out;
        for (const auto& [u, l] : pairs) {
            const auto [x0, x1] = hitsOf(left, n.leftAbove ? u : l);
            const auto [y0, y1] = hitsOf(right, n.leftAbove ? l : u);
            for (auto x = x0; x != x1; ++x) {
                for (auto y = y0; y != y1; ++y) out.push_back({x->s, x->p != 0 ? x->p : y->p});
            }
        }
        std::sort(out.begin(), out.end());
        out.erase(std::unique(out.begin(), out.end()), out.end());
        return out;
    }

    internal::Database& m_db;
    const Catalog& m_catalog;
};

}  // namespace

std::vector<schema::RowId> planItems(internal::Database& db,
                                     const Catalog& catalog,
                                     const PlanNode& plan) {
    const std::vector<Hit> hits = Runner(db, catalog).node(plan);
    std::vector<RowId> ids;
    ids.reserve(hits.size());
    for (const Hit& h : hits) ids.push_back(h.p != 0 ? h.p : h.s);
    sortUnique(ids);
    return ids;
}

}  // namespace prosodb::db::eql
