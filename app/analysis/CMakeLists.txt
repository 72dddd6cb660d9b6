# prosodb::analysis: Qt-free analyses of a corpus (group comparison, viseme library and its
# evaluation, parameter impact, coverage, track extraction), below the pipeline.
file(GLOB analysis_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(prosodb_analysis STATIC ${analysis_sources})
add_library(prosodb::analysis ALIAS prosodb_analysis)
target_include_directories(prosodb_analysis PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(prosodb_analysis
  PUBLIC prosodb::schema prosodb::db prosodb::importers prosodb::dsp prosodb::fitting
  PRIVATE nlohmann_json::nlohmann_json fmt::fmt prosodb_warnings)
