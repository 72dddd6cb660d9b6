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
