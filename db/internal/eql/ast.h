// db/internal/eql/ast.h: the parse tree of an EQL2 query, with the character offset of every part.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <variant>
#include <vector>

namespace prosodb::db::eql {

// Label operators: == and = (equal to one alternative), != (equal to none), =~ and !~
// (regular expression, unanchored search as in SQLite's regexp.c).
enum class LabelOp { kEqual, kNotEqual, kMatch, kNotMatch };

// Comparison of Num(): == and = are the same.
enum class CountOp { kEqual, kNotEqual, kLess, kLessEqual, kGreater, kGreaterEqual };

enum class PositionFn { kStart, kMedial, kEnd };

// One alternative of a label term: quoted ('x', always literal) or not (a label group name
// of the attribute or of the database expands to the group's values).
struct LabelAlternative {
    std::string text;  // Without the quotes.
    bool quoted = false;
    std::size_t offset = 0;  // Of the alternative's first character in the query.
};

// [#]ATTRIBUTE OP ALTERNATIVES
struct LabelTerm {
    bool projected = false;  // Marked with #.
    std::string attribute;
    std::size_t attributeOffset = 0;
    LabelOp op = LabelOp::kEqual;
    std::vector<LabelAlternative> alternatives;
};

// Start|Medial|End(OUTER, INNER) = 0|1: INNER items at that place in their OUTER parent.
struct PositionTerm {
    PositionFn fn = PositionFn::kStart;
    std::string outer;
    std::size_t outerOffset = 0;
    std::string inner;
    std::size_t innerOffset = 0;
    bool value = true;
};

// Num(OUTER, INNER) COP N: OUTER items dominating a span of INNER items of that length.
struct CountTerm {
    std::string outer;
    std::size_t outerOffset = 0;
    std::string inner;
    std::size_t innerOffset = 0;
    CountOp op = CountOp::kEqual;
    std::int64_t value = 0;
};

struct Term {
    std::variant<LabelTerm, PositionTerm, CountTerm> body;
    std::size_t offset = 0;  // First character of the term.
    std::size_t end = 0;     // One past its last character.
};

// A node: a conjunction of terms (all on one level), or a sequence (left directly followed by
// right) or a domination (left and right linked through the hierarchy) of two nodes.
struct Node {
    enum class Kind { kConjunction, kSequence, kDomination };
    Kind kind = Kind::kConjunction;
    std::vector<Term> terms;     // kConjunction only.
    std::unique_ptr<Node> left;  // kSequence, kDomination.
    std::unique_ptr<Node> right;
    std::size_t offset = 0;
    std::size_t end = 0;
    std::size_t operatorOffset = 0;  // Of ^ or ->.
};

struct Query {
    std::string text;
    std::unique_ptr<Node> root;
};

}  // namespace prosodb::db::eql
