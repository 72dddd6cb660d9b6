// db/internal/json_text.h: the little JSON db/ writes itself (SQLite's json_each reads it back).
#pragma once

#include <string>
#include <vector>

namespace prosodb::db::internal {

// A JSON array of strings, with quotes, backslashes and control characters escaped.
std::string jsonStringArray(const std::vector<std::string>& values);

}  // namespace prosodb::db::internal
