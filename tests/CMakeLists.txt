# One gtest executable per layer (tests/<layer>/*_test.cpp), the benchmarks and their helpers.
find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB support_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
add_library(prosodb_test_support STATIC ${support_sources})
target_include_directories(prosodb_test_support PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(prosodb_test_support PUBLIC prosodb::schema GTest::gtest PRIVATE PkgConfig::SNDFILE fmt::fmt)
target_compile_definitions(prosodb_test_support PUBLIC
  PROSODB_SHARED_DATA="${PROJECT_SOURCE_DIR}/../shared/data"
  PROSODB_FIXTURES="${CMAKE_CURRENT_SOURCE_DIR}/fixtures"
  PROSODB_CLI="$<TARGET_FILE:prosodb>"
  PROSODB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

function(prosodb_layer_tests layer)
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/*_test.cpp)
  list(FILTER sources EXCLUDE REGEX "/app/pipeline/demo_test\\.cpp$")
  if(NOT sources)
    return()
  endif()
  add_executable(${layer}_tests ${sources})
  target_link_libraries(${layer}_tests PRIVATE ${ARGN} prosodb_test_support GTest::gtest_main fmt::fmt prosodb_warnings)
  gtest_discover_tests(${layer}_tests DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS ${layer} ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
endfunction()

prosodb_layer_tests(schema prosodb::schema)
# The include rules of DESIGN.md §2, checked over the source tree (tests/support/include_rules.h).
prosodb_layer_tests(architecture prosodb::schema)
prosodb_layer_tests(db prosodb::db SQLite::SQLite3)
add_dependencies(db_tests prosodb)  # The EQL suites import the ae emuDB with the prosodb program.
prosodb_layer_tests(importers prosodb::importers)
prosodb_layer_tests(dsp prosodb::dsp)
prosodb_layer_tests(fitting prosodb::fitting)
prosodb_layer_tests(app prosodb::pipeline nlohmann_json::nlohmann_json)
if(TARGET app_tests)
  add_dependencies(app_tests prosodb)
  # The CLI's unit tests (tests/app/cli) call its option and output code directly; the object
  # library is compiled once for the program and linked here too.
  target_link_libraries(app_tests PRIVATE prosodb_cli)
endif()
# The demo's tests read one shared demo run, so they run in one process (one ctest test), not one
# process per test as gtest_discover_tests would, which would run the whole demo once per test.
add_executable(demo_tests app/pipeline/demo_test.cpp)
target_link_libraries(demo_tests PRIVATE prosodb::pipeline nlohmann_json::nlohmann_json prosodb_test_support
                      GTest::gtest_main fmt::fmt prosodb_warnings)
add_dependencies(demo_tests prosodb)
add_test(NAME DemoTest COMMAND demo_tests)
set_tests_properties(DemoTest PROPERTIES LABELS app)

# The programs as installed: --version prints CMake's PROJECT_VERSION, and the bash completion
# completes from the program's own help.
add_test(NAME VersionTest.Cli
         COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:prosodb> -DVERSION=${PROJECT_VERSION}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/app/cli/version_test.cmake)
set_tests_properties(VersionTest.Cli PROPERTIES LABELS app)
if(TARGET prosodb-studio)
  add_test(NAME VersionTest.Studio
           COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:prosodb-studio> -DVERSION=${PROJECT_VERSION}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/app/cli/version_test.cmake)
  set_tests_properties(VersionTest.Studio PROPERTIES LABELS "app;studio" ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
endif()
add_test(NAME BashCompletionTest
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/app/cli/bash_completion_test.sh $<TARGET_FILE:prosodb>
                 ${PROJECT_SOURCE_DIR}/app/cli/prosodb_completion.bash)
set_tests_properties(BashCompletionTest PROPERTIES LABELS app)

if(TARGET prosodb_studio_lib)
  prosodb_layer_tests(studio prosodb_studio_lib)
  add_dependencies(studio_tests prosodb)  # The CLI-parity tests run the prosodb program.
endif()
if(TARGET prosodb_charts)
  prosodb_layer_tests(charts prosodb::charts)
endif()

if(PROSODB_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
