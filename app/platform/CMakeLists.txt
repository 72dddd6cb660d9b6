# prosodb::platform: what a program needs from the system, Qt-free: where it and its shipped data
# are, running other programs (Festival, the studio), and an ordered worker pool.
file(GLOB platform_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(prosodb_platform STATIC ${platform_sources})
add_library(prosodb::platform ALIAS prosodb_platform)
target_include_directories(prosodb_platform PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(prosodb_platform PUBLIC prosodb::schema PRIVATE fmt::fmt prosodb_warnings)
# Programs find the shipped rigs (fitting/rigs) by a path relative to their own bin directory, the
# same installed and in the build tree; the build's own paths are never compiled in. Only
# data_dir.cpp gets the definition, so that the other sources compile as in any other build.
include(GNUInstallDirs)
get_target_property(rig_install_dir prosodb_rigs PROSODB_INSTALL_DIR)
cmake_path(ABSOLUTE_PATH rig_install_dir BASE_DIRECTORY ${CMAKE_INSTALL_PREFIX} OUTPUT_VARIABLE rig_full_dir)
file(RELATIVE_PATH rigs_from_bin ${CMAKE_INSTALL_FULL_BINDIR} ${rig_full_dir})
set_source_files_properties(data_dir.cpp PROPERTIES COMPILE_DEFINITIONS PROSODB_RIGS_FROM_BIN="${rigs_from_bin}")
add_dependencies(prosodb_platform prosodb_rigs)
