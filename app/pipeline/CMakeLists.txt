# prosodb::pipeline: Qt-free orchestration shared by the CLI and the studio.
file(GLOB pipeline_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(prosodb_pipeline STATIC ${pipeline_sources})
add_library(prosodb::pipeline ALIAS prosodb_pipeline)
target_include_directories(prosodb_pipeline PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(prosodb_pipeline
  PUBLIC prosodb::analysis prosodb::platform prosodb::schema prosodb::db prosodb::importers prosodb::dsp prosodb::fitting
  PRIVATE nlohmann_json::nlohmann_json fmt::fmt prosodb_warnings)
