# prosodb: the command-line program.
file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER cli_sources EXCLUDE REGEX "/main\\.cpp$")
add_library(prosodb_cli OBJECT ${cli_sources})
target_include_directories(prosodb_cli PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(prosodb_cli PUBLIC prosodb::pipeline CLI11::CLI11 nlohmann_json::nlohmann_json fmt::fmt
                      PRIVATE prosodb_warnings)
add_executable(prosodb main.cpp)
target_link_libraries(prosodb PRIVATE prosodb_cli prosodb_warnings)
set_target_properties(prosodb PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
if(TARGET prosodb::charts)
  target_link_libraries(prosodb_cli PUBLIC prosodb::charts)
  target_compile_definitions(prosodb_cli PUBLIC PROSODB_HAVE_CHARTS=1)
endif()

install(TARGETS prosodb RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
prosodb_man_page(prosodb "an audio-visual speech prosody corpus database")
# Completes subcommands and options from the installed program's own --help (prosodb_completion.bash).
install(FILES prosodb_completion.bash DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions
        RENAME prosodb)
