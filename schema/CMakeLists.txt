file(GLOB migration_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/migrations/*.sql)
set(embedded ${CMAKE_CURRENT_BINARY_DIR}/migrations_embedded.cpp)
add_custom_command(
  OUTPUT ${embedded}
  COMMAND ${CMAKE_COMMAND} -DDIR=${CMAKE_CURRENT_SOURCE_DIR}/migrations -DOUT=${embedded}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_migrations.cmake
  DEPENDS ${migration_files} ${CMAKE_CURRENT_SOURCE_DIR}/embed_migrations.cmake
  COMMENT "Embedding schema migrations")

prosodb_layer_sources(schema_sources .)
add_library(prosodb_schema STATIC ${schema_sources} ${embedded})
add_library(prosodb::schema ALIAS prosodb_schema)
target_include_directories(prosodb_schema PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(prosodb_schema PRIVATE prosodb_warnings)
# The version reaches one source only, so that changing it recompiles one file, not every layer.
set_source_files_properties(version.cpp PROPERTIES COMPILE_DEFINITIONS PROSODB_VERSION="${PROJECT_VERSION}")
