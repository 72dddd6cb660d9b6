add_subdirectory(pipeline)
add_subdirectory(cli)

option(PROSODB_BUILD_STUDIO "Build the Qt studio and the Qt Charts plots" ON)
if(PROSODB_BUILD_STUDIO)
  find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets Charts Multimedia Svg)
  add_subdirectory(charts)
  add_subdirectory(studio)
endif()
