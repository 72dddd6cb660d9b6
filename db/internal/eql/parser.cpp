// db/internal/eql/parser.cpp: EQL2 text to a parse tree, by emuR's splitting rules, with offsets.
#include "db/internal/eql/parser.h"

#include <array>
#include <cctype>
#include <utility>

#include <fmt/format.h>

#include "schema/error.h"

namespace prosodb::db::eql {

namespace {

constexpr std::size_t kNone = std::string_view::npos;

bool isSpace(char c) {
    return std::isspace(static_cast<unsigned char>(c)) != 0;
}

class Parser {
public:
    explicit Parser(std::string_view text) : m_q(text) {}

    std::unique_ptr<Node> parse() {
        auto root = parseQuery(0, m_q.size());
        return root;
    }

private:
    [[noreturn]] void fail(std::size_t offset, const std::string& message) const {
        throwQueryError(m_q, offset, message);
    }

    std::pair<std::size_t, std::size_t> trim(std::size_t b, std::size_t e) const {
        while (b < e && isSpace(m_q[b])) ++b;
        while (e > b && isSpace(m_q[e - 1])) --e;
        return {b, e};
    }

    // The first offset in [b, e) where `needle` starts outside '…' quotes (and, when depth0,
    // outside brackets opened within [b, e)), or kNone.
    std::size_t find(std::string_view needle,
                     std::size_t b,
                     std::size_t e,
                     bool depth0 = false) const {
        bool quoted = false;
        int depth = 0;
        for (std::size_t i = b; i < e; ++i) {
            const char c = m_q[i];
            if (c == '\'') {
                quoted = !quoted;
                continue;
            }
            if (quoted) continue;
            if (depth0 && (c == '[' || c == ']')) {
                depth += c == '[' ? 1 : -1;
                continue;
            }
            if ((!depth0 || depth == 0) && i + needle.size() <= e &&
                m_q.substr(i, needle.size()) == needle) {
                return i;
            }
        }
        return kNone;
    }

    // Rule 1: a conjunction when no '[' appears, else exactly one bracketed pair.
    std::unique_ptr<Node> parseQuery(std::size_t b, std::size_t e) {
        std::tie(b, e) = trim(b, e);
        if (b == e) fail(b, "expected a query here, found nothing");
        if (find("[", b, e) == kNone) return parseConjunction(b, e);
        if (m_q[b] != '[') fail(b, "a query with brackets must start with '['");
        bool quoted = false;
        int depth = 0;
        std::size_t close = kNone;
        for (std::size_t i = b; i < e && close == kNone; ++i) {
            const char c = m_q[i];
            if (c == '\'') quoted = !quoted;
            if (quoted) continue;
            if (c == '[') ++depth;
            if (c == ']' && --depth == 0) close = i;
        }
        if (close == kNone) fail(b, "this '[' is never closed");
        if (close + 1 != e)
            fail(trim(close + 1, e).first, "unexpected text after the closing ']' of the query");
        auto [ib, ie] = trim(b + 1, close);
        if (ib == ie) fail(b + 1, "empty brackets: expected a query inside '[ ]'");

        Node::Kind kind = Node::Kind::kConjunction;
        std::size_t op = find("^", ib, ie, true);
        std::size_t opLen = 1;
        if (op != kNone) {
            kind = Node::Kind::kDomination;
        } else if ((op = find("->", ib, ie, true)) != kNone) {
            kind = Node::Kind::kSequence;
            opLen = 2;
        }
        if (kind == Node::Kind::kConjunction) {
            // [[A -> B]] or [A & B]: brackets around a whole query are allowed.
            auto node = find("[", ib, ie) == kNone ? parseConjunction(ib, ie) : parseQuery(ib, ie);
            node->offset = b;
            node->end = e;
            return node;
        }
        auto node = std::make_unique<Node>();
        node->kind = kind;
        node->offset = b;
        node->end = e;
        node->operatorOffset = op;
        if (trim(ib, op).first == op)
            fail(op, fmt::format("expected a query before '{}'", m_q.substr(op, opLen)));
        if (trim(op + opLen, ie).first == ie) {
            fail(op, fmt::format("expected a query after '{}'", m_q.substr(op, opLen)));
        }
        node->left = parseQuery(ib, op);
        node->right = parseQuery(op + opLen, ie);
        return node;
    }

    std::unique_ptr<Node> parseConjunction(std::size_t b, std::size_t e) {
        const std::size_t stray = find("]", b, e);
        if (stray != kNone) fail(stray, "this ']' closes no '['");
        auto node = std::make_unique<Node>();
        node->offset = b;
        node->end = e;
        std::size_t start = b;
        while (true) {
            const std::size_t amp = find("&", start, e);
            const std::size_t stop = amp == kNone ? e : amp;
            auto [tb, te] = trim(start, stop);
            if (tb == te)
                fail(tb < e ? tb : e - 1, "expected a term here (a label query or a function)");
            node->terms.push_back(find("(", tb, te) == kNone ? parseLabelTerm(tb, te)
                                                             : parseFunctionTerm(tb, te));
            if (amp == kNone) break;
            start = amp + 1;
            if (trim(start, e).first == e) fail(amp, "expected a term after '&'");
        }
        return node;
    }

    Term parseLabelTerm(std::size_t b, std::size_t e) {
        static constexpr std::array<std::pair<std::string_view, LabelOp>, 5> kOps{
            {{"==", LabelOp::kEqual},
             {"!=", LabelOp::kNotEqual},
             {"=~", LabelOp::kMatch},
             {"!~", LabelOp::kNotMatch},
             {"=", LabelOp::kEqual}}};
        LabelTerm term;
        std::size_t op = kNone;
        std::size_t opLen = 0;
        for (const auto& [text, kind] : kOps) {
            op = find(text, b, e);
            if (op != kNone) {
                term.op = kind;
                opLen = text.size();
                break;
            }
        }
        if (op == kNone)
            fail(b,
                 "no operator in this term: expected ==, =, !=, =~ or !~ after a level attribute "
                 "name");
        auto [lb, le] = trim(b, op);
        if (lb < le && m_q[lb] == '#') {
            noteHash(lb);
            term.projected = true;
            std::tie(lb, le) = trim(lb + 1, le);
        }
        if (lb == le) fail(op, "expected a level attribute name before the operator");
        for (std::size_t i = lb; i < le; ++i) {
            if (isSpace(m_q[i]) || m_q[i] == '\'' || m_q[i] == '#') {
                fail(i, "a level attribute name cannot contain spaces, quotes or '#'");
            }
        }
        term.attribute = std::string(m_q.substr(lb, le - lb));
        term.attributeOffset = lb;

        auto [rb, re] = trim(op + opLen, e);
        if (rb == re) fail(op, fmt::format("expected a label after '{}'", m_q.substr(op, opLen)));
        static constexpr std::array<std::string_view, 5> kDenied{"^", "->", "==", "!=", "="};
        for (std::string_view denied : kDenied) {
            const std::size_t at = find(denied, rb, re);
            if (at != kNone) {
                fail(at,
                     fmt::format(
                         "the label contains '{}': quote the label ('…'){}", denied,
                         denied == "^" || denied == "->" ? " or put the query in brackets" : ""));
            }
        }
        std::size_t start = rb;
        std::size_t previousBar = rb;
        while (true) {
            const std::size_t bar = find("|", start, re);
            const std::size_t stop = bar == kNone ? re : bar;
            auto [ab, ae] = trim(start, stop);
            if (ab == ae)
                fail(bar == kNone ? previousBar : bar, "empty label alternative around '|'");
            LabelAlternative alt;
            alt.offset = ab;
            if (m_q[ab] == '\'') {
                if (ae - ab < 2 || m_q[ae - 1] != '\'') fail(ab, "this quote is never closed");
                alt.quoted = true;
                alt.text = std::string(m_q.substr(ab + 1, ae - ab - 2));
                if (alt.text.find('\'') != std::string::npos)
                    fail(ab, "a quoted label cannot contain a quote");
            } else {
                const std::size_t quote = m_q.substr(ab, ae - ab).find('\'');
                if (quote != std::string_view::npos)
                    fail(ab + quote, "a quote in the middle of an unquoted label");
                alt.text = std::string(m_q.substr(ab, ae - ab));
            }
            term.alternatives.push_back(std::move(alt));
            if (bar == kNone) break;
            start = bar + 1;
            previousBar = bar;
        }
        return Term{std::move(term), b, e};
    }

    std::pair<std::string, std::size_t> name(std::size_t b, std::size_t e, const char* what) const {
        auto [nb, ne] = trim(b, e);
        if (nb == ne) fail(b < e ? b : e, fmt::format("expected {} here", what));
        for (std::size_t i = nb; i < ne; ++i) {
            if (isSpace(m_q[i]) || m_q[i] == '\'' || m_q[i] == '#' || m_q[i] == '(') {
                fail(i, fmt::format("unexpected '{}' in {}", m_q[i], what));
            }
        }
        return {std::string(m_q.substr(nb, ne - nb)), nb};
    }

    Term parseFunctionTerm(std::size_t b, std::size_t e) {
        const std::size_t open = find("(", b, e);
        const std::size_t hash = find("#", b, e);
        if (hash != kNone) fail(hash, "'#' can only mark a label query, not a function");
        auto [fname, fnameAt] =
            name(b, open, "a function name (Start, Medial, End or Num) before '('");
        const std::size_t close = find(")", open, e);
        if (close == kNone) fail(open, "this '(' is never closed");
        const std::size_t comma = find(",", open + 1, close);
        if (comma == kNone)
            fail(close, "expected two level names separated by ',' in the function's brackets");
        if (find(",", comma + 1, close) != kNone)
            fail(find(",", comma + 1, close), "a function takes two level names");
        auto [outer, outerAt] = name(open + 1, comma, "a level name");
        auto [inner, innerAt] = name(comma + 1, close, "a level name");
        auto [vb, ve] = trim(close + 1, e);
        if (vb == ve) fail(close, "expected a comparison after the function's ')'");
        const std::string_view rest = m_q.substr(vb, ve - vb);

        if (fname == "Num") {
            static constexpr std::array<std::pair<std::string_view, CountOp>, 7> kOps{
                {{"==", CountOp::kEqual},
                 {"!=", CountOp::kNotEqual},
                 {"<=", CountOp::kLessEqual},
                 {">=", CountOp::kGreaterEqual},
                 {"=", CountOp::kEqual},
                 {">", CountOp::kGreater},
                 {"<", CountOp::kLess}}};
            CountTerm term{outer, outerAt, inner, innerAt};
            std::size_t opLen = 0;
            for (const auto& [text, kind] : kOps) {
                if (rest.substr(0, text.size()) == text) {
                    term.op = kind;
                    opLen = text.size();
                    break;
                }
            }
            if (opLen == 0) fail(vb, "expected one of == = != < <= > >= after Num(...)");
            auto [nb, ne] = trim(vb + opLen, ve);
            if (nb == ne) fail(vb, "expected a whole number after the comparison");
            if (ne - nb > 9) fail(nb, "the number is too large");
            std::int64_t value = 0;
            for (std::size_t i = nb; i < ne; ++i) {
                if (!std::isdigit(static_cast<unsigned char>(m_q[i])))
                    fail(i, "expected a whole number (0, 1, 2, ...)");
                value = value * 10 + (m_q[i] - '0');
            }
            term.value = value;
            return Term{term, b, e};
        }
        PositionTerm term;
        if (fname == "Start") {
            term.fn = PositionFn::kStart;
        } else if (fname == "Medial") {
            term.fn = PositionFn::kMedial;
        } else if (fname == "End") {
            term.fn = PositionFn::kEnd;
        } else {
            fail(fnameAt,
                 fmt::format("unknown function '{}': expected Start, Medial, End or Num", fname));
        }
        term.outer = outer;
        term.outerOffset = outerAt;
        term.inner = inner;
        term.innerOffset = innerAt;
        const std::size_t opLen = rest.substr(0, 2) == "==" ? 2 : rest.substr(0, 1) == "=" ? 1 : 0;
        if (opLen == 0) fail(vb, fmt::format("expected '=' or '==' after {}(...)", fname));
        auto [nb, ne] = trim(vb + opLen, ve);
        const std::string_view value = m_q.substr(nb, ne - nb);
        if (value == "1" || value == "T" || value == "TRUE") {
            term.value = true;
        } else if (value == "0" || value == "F" || value == "FALSE") {
            term.value = false;
        } else {
            fail(nb < ve ? nb : vb,
                 fmt::format("expected 0 or 1 (F/T, FALSE/TRUE) after {}(...) =", fname));
        }
        return Term{term, b, e};
    }

    void noteHash(std::size_t offset) {
        if (m_hash != kNone) {
            fail(offset, fmt::format("multiple hash tags: only one '#' is allowed per query (the "
                                     "first is at character {})",
                                     m_hash + 1));
        }
        m_hash = offset;
    }

    std::string_view m_q;
    std::size_t m_hash = kNone;
};

}  // namespace

void throwQueryError(std::string_view query,
                     std::size_t offset,
                     const std::string& message,
                     schema::ErrorKind kind) {
    if (offset > query.size()) offset = query.size();
    std::string caret(offset, ' ');
    // Keep tabs in the caret line so that it lines up under the query.
    for (std::size_t i = 0; i < offset; ++i) {
        if (query[i] == '\t') caret[i] = '\t';
    }
    throw schema::Error(kind, fmt::format("query, character {}", offset + 1),
                        fmt::format("{}\n  {}\n  {}^", message, query, caret));
}

Query parseQuery(std::string_view text) {
    Query query;
    query.text = std::string(text);
    Parser parser(query.text);
    query.root = parser.parse();
    return query;
}

}  // namespace prosodb::db::eql
