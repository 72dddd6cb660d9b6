# prosodb: an audio-visual speech prosody corpus database. Layers and their rules: ../shared/DESIGN.md §2.
cmake_minimum_required(VERSION 3.25)
project(prosodb VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(PROSODB_WERROR "Treat compiler warnings as errors" OFF)
option(PROSODB_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(PROSODB_BUILD_TESTS "Build the tests and benchmarks" ON)
option(PROSODB_BUILD_BENCHMARKS "Build the benchmarks (with the tests)" ON)
option(PROSODB_FUZZ "Build the libFuzzer targets (clang)" OFF)
# A unity build compiles each target as a few large translation units, so that the heavy headers
# (nlohmann-json, CLI11, gtest, Qt, Eigen) are parsed and their templates instantiated and
# optimised once per batch instead of once per file: the full builds of CI and of a new machine
# take about half as long. It needs names private to a file (anonymous namespaces) to be unique
# within their target. Turn it off for quick edit-compile loops on one file.
option(PROSODB_UNITY "Build each target as batches of its sources (unity build)" ON)
set(CMAKE_UNITY_BUILD ${PROSODB_UNITY})
set(CMAKE_UNITY_BUILD_BATCH_SIZE 8)

add_library(prosodb_warnings INTERFACE)
target_compile_options(prosodb_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wfloat-conversion
                       -Wno-sign-conversion -Wnon-virtual-dtor -Woverloaded-virtual)
# g++ 12 at -O3 reports false -Wrestrict overlaps inside std::string's own code when a string is
# built by concatenation (GCC bug 105651, fixed in g++ 13): dozens of warnings a newcomer cannot act
# on, about code that is not ours. Off for g++ before 13 only; every other compiler keeps it.
target_compile_options(prosodb_warnings INTERFACE
                       $<$<AND:$<CXX_COMPILER_ID:GNU>,$<VERSION_LESS:$<CXX_COMPILER_VERSION>,13>>:-Wno-restrict>)
if(PROSODB_WERROR)
  target_compile_options(prosodb_warnings INTERFACE -Werror)
endif()
if(PROSODB_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all -g)
  add_link_options(-fsanitize=address,undefined)
endif()
if(PROSODB_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  # With the sanitizers at -O1, g++ 12 reports false maybe-uninitialized reads inside std::regex's
  # std::function members; the release build keeps the warning (as an error).
  add_compile_options($<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
  add_link_options(-fsanitize=address,undefined)
endif()

# PROSODB_ASSERT (schema/assert.h) checks the contracts between prosodb's own parts; the debug,
# sanitizer and fuzzing builds turn it on, the release build compiles it away.
if(PROSODB_SANITIZE OR PROSODB_FUZZ OR CMAKE_BUILD_TYPE STREQUAL "Debug")
  set(prosodb_asserts_default ON)
else()
  set(prosodb_asserts_default OFF)
endif()
option(PROSODB_ASSERTS "Check PROSODB_ASSERT contracts (on in debug, sanitizer and fuzzing builds)" ${prosodb_asserts_default})
if(PROSODB_ASSERTS)
  add_compile_definitions(PROSODB_ENABLE_ASSERTS)
endif()

# Every layer globs its own sources, so adding a file never touches a shared list.
function(prosodb_layer_sources out dir)
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
  set(${out} ${sources} PARENT_SCOPE)
endfunction()

find_package(PkgConfig REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
pkg_check_modules(SNDFILE REQUIRED IMPORTED_TARGET sndfile)
pkg_check_modules(FFTW REQUIRED IMPORTED_TARGET fftw3)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)

add_subdirectory(schema)
add_subdirectory(db)
add_subdirectory(importers)
add_subdirectory(dsp)
add_subdirectory(fitting)
add_subdirectory(app)

if(PROSODB_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(PROSODB_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

# Installing and packaging. Each folder installs its own outputs (the programs and their man pages
# in app/, the rigs in fitting/rigs); the documentation and the Debian package are the project's.
include(GNUInstallDirs)
file(GLOB doc_pages CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/docs/*.md)
file(GLOB doc_screenshots CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/docs/screenshots/*.png)
# The docs keep their place beside README.md so that its links (docs/eql.md ...) still lead somewhere.
install(FILES README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(FILES ${doc_pages} DESTINATION ${CMAKE_INSTALL_DOCDIR}/docs)
install(FILES ${doc_screenshots} DESTINATION ${CMAKE_INSTALL_DOCDIR}/docs/screenshots)

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME ${PROJECT_NAME})
set(CPACK_PACKAGE_VENDOR "prosodb maintainers")
set(CPACK_PACKAGE_CONTACT "prosodb maintainers <maintainers@users.noreply.prosodb.example>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "audio-visual speech prosody corpus database")
set(CPACK_PACKAGE_DESCRIPTION
    "prosodb keeps audio, EMU-style annotation hierarchies, F0 and intensity, facial motion capture and
fitted lip-model parameters of a speech corpus in one file, with a query language (EQL) over them.
It ships the command-line program prosodb and the Qt desktop program prosodb-studio.")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
# dpkg-shlibdeps turns the libraries the programs link (Qt, SQLite, FFTW, libsndfile...) into Depends.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# Festival (with the CMU lexicon and a voice) makes the demo corpus; Praat is for comparisons.
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "festival, festlex-cmu, festvox-kallpc16k")
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "praat")
include(CPack)
