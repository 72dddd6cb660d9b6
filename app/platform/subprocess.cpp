// app/platform/subprocess.cpp: posix_spawn with its file actions, and the checks of what it
// returns.
#include "app/platform/subprocess.h"

#include <cerrno>
#include <fstream>
#include <sstream>
#include <system_error>

#include <fcntl.h>
#include <fmt/format.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include "schema/error.h"

extern char** environ;

namespace prosodb::platform {
namespace {

using schema::Error;
using schema::ErrorKind;

// argv for posix_spawn: pointers into `storage`, which must outlive the call.
std::vector<char*> spawnArgv(std::vector<std::string>& storage) {
    std::vector<char*> argv;
    argv.reserve(storage.size() + 1);
    for (std::string& s : storage) argv.push_back(s.data());
    argv.push_back(nullptr);
    return argv;
}

// The posix_spawn attributes and file actions, released however the spawn ends.
class SpawnSetup {
public:
    SpawnSetup() {
        posix_spawnattr_init(&m_attributes);
        posix_spawn_file_actions_init(&m_actions);
    }
    ~SpawnSetup() {
        posix_spawn_file_actions_destroy(&m_actions);
        posix_spawnattr_destroy(&m_attributes);
    }
    SpawnSetup(const SpawnSetup&) = delete;
    SpawnSetup& operator=(const SpawnSetup&) = delete;

    posix_spawnattr_t* attributes() { return &m_attributes; }
    posix_spawn_file_actions_t* actions() { return &m_actions; }

    pid_t spawn(const std::filesystem::path& program, const std::vector<std::string>& arguments) {
        std::vector<std::string> storage{program.string()};
        storage.insert(storage.end(), arguments.begin(), arguments.end());
        std::vector<char*> argv = spawnArgv(storage);
        pid_t pid = 0;
        const int rc = posix_spawn(&pid, storage.front().c_str(), &m_actions, &m_attributes,
                                   argv.data(), environ);
        if (rc != 0) {
            throw Error(ErrorKind::kIo, program.string(),
                        fmt::format("cannot be started: {}", std::generic_category().message(rc)));
        }
        return pid;
    }

private:
    posix_spawnattr_t m_attributes;
    posix_spawn_file_actions_t m_actions;
};

}  // namespace

std::string logTail(const std::filesystem::path& file, std::size_t maxBytes) {
    std::ifstream in(file, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    std::string text = s.str();
    if (text.size() > maxBytes) text = "..." + text.substr(text.size() - maxBytes);
    while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
    return text.empty() ? "(no output)" : text;
}

void runProgram(const std::filesystem::path& program,
                const std::vector<std::string>& arguments,
                const std::filesystem::path& log) {
    SpawnSetup setup;
    posix_spawn_file_actions_addopen(setup.actions(), STDIN_FILENO, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_addopen(setup.actions(), STDOUT_FILENO, log.c_str(),
                                     O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(setup.actions(), STDOUT_FILENO, STDERR_FILENO);
    const pid_t pid = setup.spawn(program, arguments);
    int status = 0;
    while (waitpid(pid, &status, 0) < 0) {
        if (errno != EINTR) {
            throw Error(ErrorKind::kIo, program.string(),
                        fmt::format("lost track of the {} process", program.filename().string()));
        }
    }
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
        throw Error(ErrorKind::kIo, program.string(),
                    fmt::format("failed ({}): {}",
                                WIFEXITED(status) ? fmt::format("exit {}", WEXITSTATUS(status))
                                                  : "killed by a signal",
                                logTail(log, 600)));
    }
}

void startDetached(const std::filesystem::path& program,
                   const std::vector<std::string>& arguments) {
    SpawnSetup setup;
    posix_spawnattr_setflags(setup.attributes(), POSIX_SPAWN_SETSID);
    setup.spawn(program, arguments);
}

}  // namespace prosodb::platform
