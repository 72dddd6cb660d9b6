# prosodb::charts: the Qt Charts plots, drawn on screen by the studio and offscreen by the CLI.
file(GLOB charts_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
list(FILTER charts_sources INCLUDE REGEX "\\.cpp$")
if(charts_sources)
  file(GLOB charts_headers CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
  add_library(prosodb_charts STATIC ${charts_sources} ${charts_headers})
  set_target_properties(prosodb_charts PROPERTIES AUTOMOC ON)
  target_include_directories(prosodb_charts PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(prosodb_charts PUBLIC prosodb::analysis Qt6::Core Qt6::Gui Qt6::Widgets Qt6::Charts Qt6::Svg
                        PRIVATE fmt::fmt prosodb_warnings)
  add_library(prosodb::charts ALIAS prosodb_charts)
endif()
