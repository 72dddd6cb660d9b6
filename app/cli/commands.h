// app/cli/commands.h: each CLI command adds itself to the program's parser.
#pragma once

#include <CLI/CLI.hpp>

namespace prosodb::cli {

// Each adds its subcommand (with --help, options and the action to run) to `app`.
void addInitCommand(CLI::App& app);
void addImportCommand(CLI::App& app);
void addInfoCommand(CLI::App& app);
void addInspectCommand(CLI::App& app);

// Runs the program on argv: data on stdout, messages on stderr; returns 0 on success, 1 for
// bad input (a prosodb error), 2 for bad usage.
int run(int argc, char** argv);

}  // namespace prosodb::cli
