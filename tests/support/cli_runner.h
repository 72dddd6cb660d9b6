// tests/support/cli_runner.h: runs the prosodb program and captures what it prints.
#pragma once

#include <string>
#include <vector>

namespace prosodb::testing {

struct CliResult {
    int exitCode = -1;
    std::string out;  // stdout
    std::string err;  // stderr
};

// Runs PROSODB_CLI with the arguments (no shell involved) in the current folder.
CliResult runCli(const std::vector<std::string>& args);

}  // namespace prosodb::testing
