// app/cli/commands.h: how CLI commands join the program, each from its own file.
#pragma once

#include <functional>
#include <string>

#include <CLI/CLI.hpp>

namespace prosodb::cli {

// A command file registers itself with a static CommandRegistration:
//   const CommandRegistration kInit{"", 10, addInitCommand};
// parent is "" for a top-level command, or the name of a top-level command ("import",
// "export") to add a subcommand to it; order sorts --help listings (smaller first).
// The CLI library is an object library, so every registration is linked in.
using AddCommand = std::function<void(CLI::App& parent)>;

struct CommandRegistration {
    CommandRegistration(std::string parent, int order, AddCommand add);
};

// Runs the program on argv: data on stdout, messages on stderr; returns 0 on success, 1 for
// bad input (a prosodb error), 2 for bad usage.
int run(int argc, char** argv);

}  // namespace prosodb::cli
