include(GNUInstallDirs)
# A man page per program, written at build time by help2man from the program's --help and
# --version, so that it stays what the program says.
find_program(PROSODB_HELP2MAN help2man)
# Sanitizer builds are for testing, not installing, and would run the programs under LeakSanitizer.
if(PROSODB_SANITIZE OR PROSODB_FUZZ)
  set(prosodb_man_pages OFF)
elseif(PROSODB_HELP2MAN)
  set(prosodb_man_pages ON)
else()
  set(prosodb_man_pages OFF)
  message(STATUS "help2man not found: the programs are built and installed without man pages")
endif()
function(prosodb_man_page target summary)
  if(NOT prosodb_man_pages)
    return()
  endif()
  set(page ${PROJECT_BINARY_DIR}/man/${target}.1)
  # Debian installs man pages gzip-compressed; -n leaves out the time stamp.
  add_custom_command(OUTPUT ${page}.gz
    COMMAND ${PROSODB_HELP2MAN} --no-info --name "${summary}" --output ${page} $<TARGET_FILE:${target}>
    COMMAND gzip -9nf ${page}
    DEPENDS ${target}
    COMMENT "Writing the man page of ${target} with help2man")
  add_custom_target(${target}_man_page ALL DEPENDS ${page}.gz)
  install(FILES ${page}.gz DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
endfunction()

add_subdirectory(platform)
add_subdirectory(analysis)
add_subdirectory(pipeline)

option(PROSODB_BUILD_STUDIO "Build the Qt studio and the Qt Charts plots" ON)
if(PROSODB_BUILD_STUDIO)
  find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets Charts Multimedia Svg)
  add_subdirectory(charts)
endif()
# The CLI draws `--plot` files with the charts library when the Qt build is on.
add_subdirectory(cli)
if(PROSODB_BUILD_STUDIO)
  add_subdirectory(studio)
endif()

# `programs`: what is installed (the programs, their man pages, the rigs) and nothing else: the
# main job builds it, and `cmake --install` / `cpack` need no more (the tests are not installed).
add_custom_target(programs)
foreach(target IN ITEMS prosodb prosodb-studio prosodb_man_page prosodb-studio_man_page prosodb_rigs)
  if(TARGET ${target})
    add_dependencies(programs ${target})
  endif()
endforeach()
