# prosodb-studio: the Qt6 Widgets + Charts desktop program. Its sources sit in folders by role
# (models/, views/, views/layers/, panels/, dialogs/, jobs/) and all build into one static
# library, so that adding a folder adds no target and no link step.
file(GLOB_RECURSE studio_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(studio_sources)
  # The headers are listed too, so that AUTOMOC finds the Q_OBJECT classes in every folder.
  file(GLOB_RECURSE studio_headers CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
  list(FILTER studio_sources EXCLUDE REGEX "/app/studio/main\\.cpp$")
  add_library(prosodb_studio_lib STATIC ${studio_sources} ${studio_headers})
  set_target_properties(prosodb_studio_lib PROPERTIES AUTOMOC ON)
  target_include_directories(prosodb_studio_lib PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(prosodb_studio_lib PUBLIC prosodb::pipeline Qt6::Core Qt6::Gui Qt6::Widgets Qt6::Charts
                        Qt6::Multimedia Qt6::Svg PRIVATE fmt::fmt prosodb_warnings)
  if(TARGET prosodb_charts)
    target_link_libraries(prosodb_studio_lib PUBLIC prosodb::charts)
  endif()
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
    add_executable(prosodb-studio main.cpp)
    target_link_libraries(prosodb-studio PRIVATE prosodb_studio_lib prosodb_warnings)
    set_target_properties(prosodb-studio PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
    install(TARGETS prosodb-studio RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
    prosodb_man_page(prosodb-studio "browse, query, look at and listen to a prosodb corpus")
  endif()
endif()
