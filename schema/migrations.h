// schema/migrations.h: the numbered SQL migrations of the corpus schema, embedded at build time.
#pragma once

#include <span>
#include <string_view>

namespace prosodb::schema {

// Migration n takes a corpus from user_version n - 1 to n. The SQL is the text of
// schema/migrations/NNNN_*.sql, applied in one transaction.
struct Migration {
    int version;
    std::string_view name;
    std::string_view sql;
};

// All migrations, ordered by version 1, 2, ... without gaps.
std::span<const Migration> migrations();

// The schema version this build writes: the last migration's version.
int currentSchemaVersion();

}  // namespace prosodb::schema
