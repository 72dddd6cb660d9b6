# Writes OUT, a C++ source defining prosodb::schema::migrations() from the SQL files in DIR.
file(GLOB sql_files "${DIR}/[0-9][0-9][0-9][0-9]_*.sql")
list(SORT sql_files)
set(body "")
set(expected 1)
foreach(f IN LISTS sql_files)
  get_filename_component(name "${f}" NAME_WE)
  string(SUBSTRING "${name}" 0 4 num)
  math(EXPR version "${num} + 0")
  if(NOT version EQUAL expected)
    message(FATAL_ERROR "migration ${name}: expected version ${expected}")
  endif()
  math(EXPR expected "${expected} + 1")
  file(READ "${f}" sql)
  string(APPEND body "    {${version}, \"${name}\", R\"prosodb_sql(${sql})prosodb_sql\"},\n")
endforeach()
file(WRITE "${OUT}.tmp" "// Generated from schema/migrations/*.sql by schema/embed_migrations.cmake. Do not edit.
#include \"schema/migrations.h\"

namespace prosodb::schema {

namespace {
const Migration kMigrations[] = {
${body}};
}  // namespace

std::span<const Migration> migrations() { return kMigrations; }

int currentSchemaVersion() { return kMigrations[std::size(kMigrations) - 1].version; }

}  // namespace prosodb::schema
")
execute_process(COMMAND ${CMAKE_COMMAND} -E copy_if_different "${OUT}.tmp" "${OUT}")
