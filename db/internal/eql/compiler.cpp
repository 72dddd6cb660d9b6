// db/internal/eql/compiler.cpp: EQL parse tree to SQL common table expressions over the store.
#include "db/internal/eql/compiler.h"

#include <algorithm>
#include <map>
#include <optional>
#include <regex>
#include <utility>

#include <fmt/format.h>

#include "db/internal/eql/parser.h"
#include "db/internal/sqlite.h"
#include "schema/error.h"

namespace prosodb::db::eql {

namespace {

using schema::ErrorKind;

// SQLite's default limit of host parameters is 32766; stay well below it.
constexpr std::size_t kMaxParams = 30000;

// What a compiled node yields: its CTE (s, e, p), the level of its items, the attribute
// whose labels it reports and whether it carries a projection.
struct NodeInfo {
    std::string cte;
    std::size_t level = 0;
    std::size_t attribute = 0;
    bool projected = false;
    std::size_t projectedAttribute = 0;
    // Every hit is one item whose p is s (when projected) or NULL: a conjunction.
    bool single = false;
    // A conjunction led by a label term: its items are distinct and column v holds their
    // label of `attribute`.
    bool labelled = false;
    // Rows the node yields, roughly: exact for a leading label term, else the level's size.
    double estimate = 0;
};

class Compiler {
public:
    Compiler(const Query& query, const Catalog& catalog, internal::Database& db)
        : m_query(query), m_catalog(catalog), m_db(db) {}

    CompiledQuery run() {
        m_planned = planned(*m_query.root);
        const NodeInfo root = node(*m_query.root);
        CompiledQuery out;
        if (m_planned) out.plan = plan(*m_query.root);
        out.ctes = "WITH " + m_ctes;
        out.root = root.cte;
        out.params = std::move(m_params);
        out.resultAttribute = root.projected ? root.projectedAttribute : root.attribute;
        out.singleItems = root.single || root.projected;
        out.labelledRoot = root.labelled && out.resultAttribute == root.attribute;
        return out;
    }

private:
    [[noreturn]] void fail(std::size_t offset,
                           const std::string& message,
                           ErrorKind kind = ErrorKind::kInvalidArgument) const {
        throwQueryError(m_query.text, offset, message, kind);
    }

    std::string param(const std::string& value) {
        if (m_params.size() >= kMaxParams) {
            throw schema::Error(
                ErrorKind::kUnsupported, "query",
                fmt::format("the query expands to more than {} labels", kMaxParams));
        }
        m_params.push_back(value);
        return fmt::format("?{}", m_params.size());
    }

    std::string addCte(const std::string& body) {
        const std::string name = fmt::format("n{}", m_next++);
        if (!m_ctes.empty()) m_ctes += ",\n";
        m_ctes += name + " AS (" + body + ")";
        return name;
    }

    const CatalogAttribute& attribute(const std::string& name, std::size_t offset) const {
        const CatalogAttribute* a = m_catalog.findAttribute(name);
        if (!a) {
            fail(offset,
                 fmt::format("unknown level attribute name '{}'; the attributes are: {}", name,
                             m_catalog.attributeNames()),
                 ErrorKind::kParse);
        }
        return *a;
    }

    NodeInfo node(const Node& n) {
        switch (n.kind) {
            case Node::Kind::kConjunction:
                return conjunction(n);
            case Node::Kind::kSequence:
                return sequence(n);
            case Node::Kind::kDomination:
                return domination(n);
        }
        fail(n.offset, "unknown node");
    }

    static bool sequenceFree(const Node& n) {
        if (n.kind == Node::Kind::kSequence) return false;
        return n.kind == Node::Kind::kConjunction ||
               (sequenceFree(*n.left) && sequenceFree(*n.right));
    }

    // Sequence-free queries other than a conjunction of label terms, which the SQL answers from
    // the label index with one item lookup per hit: that is as fast as it gets.
    static bool planned(const Node& root) {
        if (!sequenceFree(root)) return false;
        if (root.kind != Node::Kind::kConjunction) return true;
        return std::any_of(root.terms.begin(), root.terms.end(), [](const Term& t) {
            return !std::holds_alternative<LabelTerm>(t.body);
        });
    }

    // The tree of a sequence-free query for the engine (names were resolved by node() already).
    std::unique_ptr<PlanNode> plan(const Node& n) {
        auto out = std::make_unique<PlanNode>();
        if (n.kind == Node::Kind::kDomination) {
            out->domination = true;
            out->left = plan(*n.left);
            out->right = plan(*n.right);
            out->level = out->left->level;
            out->leftAbove = m_catalog.dominates(out->left->level, out->right->level);
            return out;
        }
        out->level = termTarget(n.terms.front()).first;
        for (const Term& term : n.terms) out->terms.push_back(planTerm(term, *out));
        return out;
    }

    PlanTerm planTerm(const Term& term, PlanNode& node) {
        PlanTerm t;
        auto levels = [&](const std::string& outer, std::size_t outerOffset,
                          const std::string& inner, std::size_t innerOffset) {
            const std::size_t o = attribute(outer, outerOffset).level;
            const std::size_t i = attribute(inner, innerOffset).level;
            t.outerLevelId = m_catalog.levels[o].id;
            t.innerLevelId = m_catalog.levels[i].id;
            t.direct = m_catalog.directlyLinked(o, i);
        };
        if (const auto* l = std::get_if<LabelTerm>(&term.body)) {
            const CatalogAttribute& a = attribute(l->attribute, l->attributeOffset);
            node.projected = node.projected || l->projected;
            // The term's own parameters: its statement binds ?1.. of them alone.
            std::vector<std::string> outer = std::exchange(m_params, {});
            t.sql = fmt::format("SELECT item_id FROM label WHERE attribute_id = {} AND {}", a.id,
                                labelCondition(*l, a, "value"));
            t.params = std::exchange(m_params, std::move(outer));
        } else if (const auto* p = std::get_if<PositionTerm>(&term.body)) {
            t.kind = PlanTerm::Kind::kPosition;
            levels(p->outer, p->outerOffset, p->inner, p->innerOffset);
            t.fn = p->fn;
            t.value = p->value;
        } else {
            const auto& c = std::get<CountTerm>(term.body);
            t.kind = PlanTerm::Kind::kCount;
            levels(c.outer, c.outerOffset, c.inner, c.innerOffset);
            t.op = c.op;
            t.count = c.value;
        }
        return t;
    }

    // The distinct labels of an attribute, by index seeks (one per distinct value), read once
    // per query.
    const std::vector<std::string>& distinctLabels(std::int64_t attributeId) {
        const auto known = m_distinct.find(attributeId);
        if (known != m_distinct.end()) return known->second;
        std::vector<std::string>& out = m_distinct[attributeId];
        internal::Statement first(m_db, "SELECT min(value) FROM label WHERE attribute_id = ?1");
        first.bind(1, attributeId);
        if (!first.step() || first.isNull(0)) return out;
        out.push_back(first.text(0));
        internal::Statement next(
            m_db, "SELECT min(value) FROM label WHERE attribute_id = ?1 AND value > ?2");
        while (true) {
            next.reset();
            next.bind(1, attributeId).bind(2, out.back());
            if (!next.step() || next.isNull(0)) break;
            out.push_back(next.text(0));
        }
        return out;
    }

    // The SQL condition on `column` (a label value) of a label term.
    std::string labelCondition(const LabelTerm& t,
                               const CatalogAttribute& a,
                               const std::string& column) {
        std::vector<std::string> values;
        for (const LabelAlternative& alt : t.alternatives) {
            const schema::LabelGroup* group = nullptr;
            if (!alt.quoted) {
                for (const schema::LabelGroup& g : a.groups) {
                    if (!group && g.name == alt.text) group = &g;
                }
                for (const schema::LabelGroup& g : m_catalog.databaseGroups) {
                    if (!group && g.name == alt.text) group = &g;
                }
            }
            if (group) {
                values.insert(values.end(), group->values.begin(), group->values.end());
            } else {
                values.push_back(alt.text);
            }
        }
        const bool regex = t.op == LabelOp::kMatch || t.op == LabelOp::kNotMatch;
        if (regex) {
            std::vector<std::regex> patterns;
            for (std::size_t i = 0; i < values.size(); ++i) {
                try {
                    patterns.emplace_back(values[i], std::regex::ECMAScript);
                } catch (const std::regex_error& e) {
                    const std::size_t at = i < t.alternatives.size() ? t.alternatives[i].offset
                                                                     : t.alternatives[0].offset;
                    fail(at,
                         fmt::format("'{}' is not a valid regular expression: {}", values[i],
                                     e.what()),
                         ErrorKind::kParse);
                }
            }
            std::vector<std::string> matching;
            for (const std::string& label : distinctLabels(a.id)) {
                bool any = false;
                for (const std::regex& p : patterns) any = any || std::regex_search(label, p);
                if (any == (t.op == LabelOp::kMatch)) matching.push_back(label);
            }
            values = std::move(matching);
            if (values.empty()) return "0";
            std::string list;
            for (const std::string& v : values) list += (list.empty() ? "" : ",") + param(v);
            return column + " IN (" + list + ")";
        }
        std::string list;
        for (const std::string& v : values) list += (list.empty() ? "" : ",") + param(v);
        return column + (t.op == LabelOp::kNotEqual ? " NOT IN (" : " IN (") + list + ")";
    }

    // The level a term's items are on, and the attribute it reports.
    std::pair<std::size_t, std::size_t> termTarget(const Term& term) const {
        if (const auto* l = std::get_if<LabelTerm>(&term.body)) {
            const CatalogAttribute& a = attribute(l->attribute, l->attributeOffset);
            return {a.level, index(a)};
        }
        if (const auto* p = std::get_if<PositionTerm>(&term.body)) {
            const CatalogAttribute& a = attribute(p->inner, p->innerOffset);
            return {a.level, index(a)};
        }
        const auto& c = std::get<CountTerm>(term.body);
        const CatalogAttribute& a = attribute(c.outer, c.outerOffset);
        return {a.level, index(a)};
    }

    std::size_t index(const CatalogAttribute& a) const {
        return static_cast<std::size_t>(&a - m_catalog.attributes.data());
    }

    // A CTE (pid, b, lo, hi, first, last): each outer item with the seq_idx span of its inner
    // descendants (grouped in the level index's order, so without a sort); first and last are
    // the row ids of the span's ends, valid only as SQLite's bare column of a lone min or max.
    std::string spans(const std::string& outerName,
                      std::size_t outerOffset,
                      const std::string& innerName,
                      std::size_t innerOffset,
                      const char* function,
                      const char* aggregates) {
        const CatalogAttribute& outer = attribute(outerName, outerOffset);
        const CatalogAttribute& inner = attribute(innerName, innerOffset);
        if (!m_catalog.dominates(outer.level, inner.level)) {
            fail(innerOffset, fmt::format("{}(): second level/attribute name '{}' (level {}) is "
                                          "not dominated by '{}' (level {})",
                                          function, innerName, m_catalog.levels[inner.level].name,
                                          outerName, m_catalog.levels[outer.level].name));
        }
        const std::int64_t outerLevel = m_catalog.levels[outer.level].id;
        const std::int64_t innerLevel = m_catalog.levels[inner.level].id;
        // A direct link definition needs only the link table, which is much smaller than the
        // closure.
        const bool direct = m_catalog.directlyLinked(outer.level, inner.level);
        return addCte(fmt::format(
            "SELECT p.id AS pid, c.bundle_id AS b, {5} "
            "FROM item p CROSS JOIN {0} d ON d.{1} = p.id CROSS JOIN item c ON c.id = d.{2} "
            "WHERE p.level_id = {3} AND +c.level_id = {4} GROUP BY p.level_id, p.bundle_id, "
            "p.seq_idx",
            direct ? "link" : "dominance", direct ? "from_id" : "ancestor_id",
            direct ? "to_id" : "descendant_id", outerLevel, innerLevel, aggregates));
    }

    // A CTE (id) of a function term's items.
    std::string functionItems(const Term& term) {
        if (const auto* p = std::get_if<PositionTerm>(&term.body)) {
            const char* name = p->fn == PositionFn::kStart    ? "Start"
                               : p->fn == PositionFn::kMedial ? "Medial"
                                                              : "End";
            // The first or last child itself comes with its min or max: no second lookup.
            if (p->value && p->fn != PositionFn::kMedial) {
                const bool start = p->fn == PositionFn::kStart;
                const std::string sp =
                    spans(p->outer, p->outerOffset, p->inner, p->innerOffset, name,
                          start ? "min(c.seq_idx) AS lo, c.id AS first"
                                : "max(c.seq_idx) AS hi, c.id AS last");
                return addCte(fmt::format("SELECT {} AS id FROM {}", start ? "first" : "last", sp));
            }
            const std::string sp = spans(p->outer, p->outerOffset, p->inner, p->innerOffset, name,
                                         "min(c.seq_idx) AS lo, max(c.seq_idx) AS hi");
            const std::int64_t innerLevel =
                m_catalog.levels[attribute(p->inner, p->innerOffset).level].id;
            std::string cond;
            switch (p->fn) {
                case PositionFn::kStart:
                    cond = p->value ? "c.seq_idx = s.lo" : "c.seq_idx > s.lo AND c.seq_idx <= s.hi";
                    break;
                case PositionFn::kMedial:
                    cond = p->value ? "c.seq_idx > s.lo AND c.seq_idx < s.hi"
                                    : "(c.seq_idx = s.lo OR c.seq_idx = s.hi)";
                    break;
                case PositionFn::kEnd:
                    cond = p->value ? "c.seq_idx = s.hi" : "c.seq_idx >= s.lo AND c.seq_idx < s.hi";
                    break;
            }
            return addCte(
                fmt::format("SELECT DISTINCT c.id AS id FROM {0} s JOIN item c ON c.level_id = {1} "
                            "AND c.bundle_id = s.b AND {2}",
                            sp, innerLevel, cond));
        }
        const auto& c = std::get<CountTerm>(term.body);
        const std::string sp = spans(c.outer, c.outerOffset, c.inner, c.innerOffset, "Num",
                                     "min(c.seq_idx) AS lo, max(c.seq_idx) AS hi");
        static constexpr const char* kOps[] = {"=", "<>", "<", "<=", ">", ">="};
        return addCte(fmt::format("SELECT pid AS id FROM {} WHERE hi - lo + 1 {} {}", sp,
                                  kOps[static_cast<int>(c.op)], c.value));
    }

    NodeInfo conjunction(const Node& n) {
        NodeInfo info;
        std::string from;
        std::vector<std::string> where;
        for (std::size_t i = 0; i < n.terms.size(); ++i) {
            const Term& term = n.terms[i];
            const auto [level, attr] = termTarget(term);
            if (i == 0) {
                info.level = level;
                info.attribute = attr;
            } else if (level != info.level) {
                fail(term.offset,
                     fmt::format("the terms joined by '&' must be on one level: this one is on {}, "
                                 "the first on {}",
                                 m_catalog.levels[level].name, m_catalog.levels[info.level].name));
            }
            const auto* label = std::get_if<LabelTerm>(&term.body);
            if (label && label->projected) {
                info.projected = true;
                info.projectedAttribute = attr;
            }
            if (label) {
                const CatalogAttribute& a = m_catalog.attributes[attr];
                if (i == 0) {
                    from = fmt::format("label t WHERE t.attribute_id = {} AND {}", a.id,
                                       labelCondition(*label, a, "t.value"));
                    // Estimates shape only the SQL, which a planned query does not run.
                    info.estimate = m_planned ? 0 : count("SELECT count(*) FROM " + from);
                } else {
                    where.push_back(
                        fmt::format("EXISTS (SELECT 1 FROM label l WHERE l.item_id = t.item_id AND "
                                    "l.attribute_id = {} AND {})",
                                    a.id, labelCondition(*label, a, "l.value")));
                }
            } else {
                const std::string items = functionItems(term);
                if (i == 0) {
                    from = fmt::format("(SELECT id AS item_id FROM {}) t WHERE 1", items);
                    info.estimate = static_cast<double>(levelItems(level));
                } else {
                    where.push_back(fmt::format("t.item_id IN (SELECT id FROM {})", items));
                }
            }
        }
        info.labelled = std::holds_alternative<LabelTerm>(n.terms.front().body);
        std::string sql = fmt::format(
            "SELECT t.item_id AS s, t.item_id AS e, {} AS p, {} AS v FROM {}",
            info.projected ? "t.item_id" : "NULL", info.labelled ? "t.value" : "NULL", from);
        for (const std::string& w : where) sql += " AND " + w;
        info.cte = addCte(sql);
        info.single = true;
        return info;
    }

    static NodeInfo combined(const NodeInfo& left, const NodeInfo& right) {
        NodeInfo info;
        info.level = left.level;
        info.attribute = left.attribute;
        info.projected = left.projected || right.projected;
        info.projectedAttribute =
            left.projected ? left.projectedAttribute : right.projectedAttribute;
        info.estimate = std::min(left.estimate, right.estimate);
        return info;
    }

    NodeInfo sequence(const Node& n) {
        const NodeInfo left = node(*n.left);
        const NodeInfo right = node(*n.right);
        if (left.level != right.level) {
            fail(
                n.operatorOffset,
                fmt::format("both sides of '->' must be on one level: the left is on {}, the "
                            "right on {}",
                            m_catalog.levels[left.level].name, m_catalog.levels[right.level].name));
        }
        NodeInfo info = combined(left, right);
        // The follower is found by the (level, bundle, seq_idx) index; a single-item right side
        // is then a set lookup instead of a join.
        const std::string follow = fmt::format(
            "FROM {0} x JOIN item ie ON ie.id = x.e JOIN item iy ON iy.level_id = ie.level_id "
            "AND iy.bundle_id = ie.bundle_id AND iy.seq_idx = ie.seq_idx + 1 ",
            left.cte);
        if (left.single && left.estimate > right.estimate) {
            // Fewer right hits: walk back from each to its predecessor and look that up.
            const std::string back = fmt::format(
                "FROM {0} y JOIN item iy ON iy.id = y.s JOIN item ix ON ix.level_id = iy.level_id "
                "AND ix.bundle_id = iy.bundle_id AND ix.seq_idx = iy.seq_idx - 1 ",
                right.cte);
            info.cte =
                addCte(fmt::format("SELECT ix.id AS s, y.e AS e, coalesce({0}, y.p) AS p {1}"
                                   "WHERE +ix.id IN (SELECT s FROM {2})",
                                   left.projected ? "ix.id" : "NULL", back, left.cte));
        } else if (right.single) {
            info.cte =
                addCte(fmt::format("SELECT x.s AS s, iy.id AS e, coalesce(x.p, {0}) AS p {1}"
                                   "WHERE +iy.id IN (SELECT s FROM {2})",
                                   right.projected ? "iy.id" : "NULL", follow, right.cte));
        } else {
            info.cte =
                addCte(fmt::format("SELECT x.s AS s, y.e AS e, coalesce(x.p, y.p) AS p {0}"
                                   "JOIN {1} y ON y.s = iy.id",
                                   follow, right.cte));
        }
        return info;
    }

    // The SQL of a domination whose upper side is a chain, as emuR's query_hierarchyWalk: each
    // upper chain's span is the lowest to the highest seq_idx of the lower level's items that
    // any item of the chain dominates (an item without descendants there, such as a Word
    // without a Tone, adds nothing), and a lower hit matches when its first and its last item
    // lie in that span, in the same bundle. Yields the left side's hits.
    std::string chainAbove(const NodeInfo& up,
                           const NodeInfo& lo,
                           bool leftAbove,
                           std::int64_t loLevelId) {
        const std::string span = addCte(fmt::format(
            "SELECT u.s AS s, u.e AS e, u.p AS p, i1.bundle_id AS b, min(c.seq_idx) AS lo, "
            "max(c.seq_idx) AS hi "
            "FROM {0} u CROSS JOIN item i1 CROSS JOIN item i2 CROSS JOIN item ui CROSS JOIN "
            "dominance d "
            "CROSS JOIN item c WHERE i1.id = u.s AND i2.id = u.e AND ui.level_id = i1.level_id AND "
            "ui.bundle_id = i1.bundle_id AND ui.seq_idx BETWEEN i1.seq_idx AND i2.seq_idx AND "
            "d.ancestor_id = ui.id AND c.id = d.descendant_id AND c.level_id = {1} GROUP BY u.s, "
            "u.e, u.p",
            up.cte, loLevelId));
        const std::string x = leftAbove ? "sp" : "l";
        const std::string y = leftAbove ? "l" : "sp";
        // A single lower item ends where it starts; a chain's last item is looked up.
        const std::string lastInSpan =
            lo.single ? std::string() : " AND le.id = l.e AND le.seq_idx <= sp.hi";
        return fmt::format(
            "SELECT DISTINCT {0}.s AS s, {0}.e AS e, coalesce({0}.p, {1}.p) AS p FROM {2} sp "
            "CROSS JOIN item c CROSS JOIN {3} l{4} WHERE c.level_id = {5} AND c.bundle_id = sp.b "
            "AND "
            "c.seq_idx BETWEEN sp.lo AND sp.hi AND l.s = c.id{6}",
            x, y, span, lo.cte, lo.single ? "" : " CROSS JOIN item le", loLevelId, lastInSpan);
    }

    NodeInfo domination(const Node& n) {
        const NodeInfo left = node(*n.left);
        const NodeInfo right = node(*n.right);
        const std::string& ln = m_catalog.levels[left.level].name;
        const std::string& rn = m_catalog.levels[right.level].name;
        if (left.level == right.level) {
            fail(n.operatorOffset,
                 fmt::format("both sides of '^' are on level {}: domination needs two levels", ln));
        }
        bool leftAbove = m_catalog.dominates(left.level, right.level);
        if (!leftAbove && !m_catalog.dominates(right.level, left.level)) {
            fail(n.operatorOffset,
                 fmt::format("levels {} and {} are not linked by the hierarchy", ln, rn));
        }
        const NodeInfo& up = leftAbove ? left : right;
        const NodeInfo& lo = leftAbove ? right : left;
        NodeInfo info = combined(left, right);
        // Drive from the side with fewer closure rows to walk: each lower item has about one
        // ancestor per level above it, each upper item every descendant below it.
        const std::size_t upLevel = leftAbove ? left.level : right.level;
        const std::size_t loLevel = leftAbove ? right.level : left.level;
        const double costFromLower =
            lo.estimate * static_cast<double>(m_catalog.levelsAbove(loLevel));
        const double costFromUpper = up.estimate * m_catalog.descendantsPerItem(m_db, upLevel);
        std::string sql;
        if (!up.single) {
            sql = chainAbove(up, lo, leftAbove, m_catalog.levels[loLevel].id);
        } else {
            // The IN filters carry a unary + so that SQLite probes them per closure row instead
            // of seeking the closure once per member of the set.
            const bool fromLower = !lo.single || costFromLower <= costFromUpper;
            // u* and l* name the upper and lower hit's columns in the FROM clause below.
            std::string us, ue, up_, ls, le, lp, from;
            if (fromLower) {
                ls = "l.s", le = "l.e", lp = "l.p";
                us = ue = "d.ancestor_id";
                up_ = up.projected ? "d.ancestor_id" : "NULL";
                from = fmt::format(
                    "FROM {0} l CROSS JOIN dominance d WHERE d.descendant_id = l.s AND "
                    "+d.ancestor_id IN (SELECT s FROM {1})",
                    lo.cte, up.cte);
            } else {
                us = "u.s", ue = "u.e", up_ = "u.p";
                ls = le = "d.descendant_id";
                lp = lo.projected ? "d.descendant_id" : "NULL";
                from = fmt::format(
                    "FROM {0} u CROSS JOIN dominance d WHERE d.ancestor_id = u.s AND "
                    "+d.descendant_id IN (SELECT s FROM {1})",
                    up.cte, lo.cte);
            }
            const std::string& xs = leftAbove ? us : ls;
            const std::string& xe = leftAbove ? ue : le;
            const std::string& xp = leftAbove ? up_ : lp;
            const std::string& yp = leftAbove ? lp : up_;
            // A single upper item must dominate both ends of a lower chain.
            sql = fmt::format(
                "SELECT DISTINCT {0} AS s, {1} AS e, coalesce({2}, {3}) AS p {4} AND ({5} = {6} "
                "AND "
                "{7} = {8} OR EXISTS (SELECT 1 FROM dominance d2 WHERE d2.ancestor_id = {6} AND "
                "d2.descendant_id = {8}))",
                xs, xe, xp, yp, from, us, ue, ls, le);
        }
        info.cte = addCte(sql);
        info.estimate = left.estimate;
        return info;
    }

    std::int64_t count(const std::string& sql) {
        internal::Statement q(m_db, sql);
        for (std::size_t i = 0; i < m_params.size(); ++i)
            q.bind(static_cast<int>(i + 1), m_params[i]);
        return q.step() ? q.int64(0) : 0;
    }

    std::int64_t levelItems(std::size_t level) { return m_catalog.levelItems(m_db, level); }

    const Query& m_query;
    const Catalog& m_catalog;
    internal::Database& m_db;
    std::string m_ctes;
    std::vector<std::string> m_params;
    int m_next = 0;
    bool m_planned = false;
    std::map<std::int64_t, std::vector<std::string>> m_distinct;
};

}  // namespace

CompiledQuery compileQuery(const Query& query, const Catalog& catalog, internal::Database& db) {
    return Compiler(query, catalog, db).run();
}

}  // namespace prosodb::db::eql
