// app/platform/subprocess.h: running other programs (Festival, the studio), the one place prosodb
// starts a process.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace prosodb::platform {

// Runs `program` (a path; not looked up in PATH) with `arguments`, standard input from
// /dev/null and standard output and error both written to `log` (created or truncated), and
// waits for it. kIo naming the program when it cannot be started (with the system's reason),
// when it exits with a status other than 0 or is killed by a signal (with the last 600 bytes
// of its log), or when waiting for it fails.
void runProgram(const std::filesystem::path& program,
                const std::vector<std::string>& arguments,
                const std::filesystem::path& log);

// Starts `program` with `arguments` in a session of its own, so that it outlives the caller
// and its terminal's signals, and does not wait for it; it inherits the standard streams.
// kIo naming the program when it cannot be started (with the system's reason).
void startDetached(const std::filesystem::path& program, const std::vector<std::string>& arguments);

// The end of a program's log for an error message: its last maxBytes bytes (after "..." when
// cut), trailing newlines and spaces dropped; "(no output)" for an empty or unreadable file.
std::string logTail(const std::filesystem::path& file, std::size_t maxBytes);

}  // namespace prosodb::platform
