// db/internal/eql/parser.h: EQL2 text to a parse tree, splitting the way emuR's query.database.R
// does.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

#include "db/internal/eql/ast.h"
#include "schema/error.h"

namespace prosodb::db::eql {

// Parses an EQL2 query (emu.md §2). The structure follows emuR: a query with no '[' outside
// quotes is a conjunction; otherwise it is one bracketed pair whose inside splits at the
// first '^' at depth 0, else the first '->', else is a conjunction; '&' binds tighter than
// both. Attribute names and label groups are not resolved here (see compiler.h).
// Throws schema::Error(kParse) whose place is "query, character N" (1-based) and whose
// message says what is wrong, followed by the query and a caret under the offending character.
Query parseQuery(std::string_view text);

// The error for the character at `offset` (0-based) of `query`, as parseQuery throws it;
// the compiler uses it for names that do not resolve (kParse) and for semantic errors.
[[noreturn]] void throwQueryError(std::string_view query,
                                  std::size_t offset,
                                  const std::string& message,
                                  schema::ErrorKind kind = schema::ErrorKind::kParse);

}  // namespace prosodb::db::eql
