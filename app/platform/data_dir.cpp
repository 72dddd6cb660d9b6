// app/platform/data_dir.cpp: the shipped data files found from the environment or the program's own
// place.
#include "app/platform/data_dir.h"

#include <cstdlib>
#include <string>
#include <system_error>

#include "schema/error.h"

// The rigs' path relative to the installed bin directory (GNUInstallDirs), set by CMake.
#ifndef PROSODB_RIGS_FROM_BIN
#error "PROSODB_RIGS_FROM_BIN must be defined by app/pipeline/CMakeLists.txt"
#endif

namespace prosodb::platform {

namespace {

constexpr const char* kRigDirVariable = "PROSODB_RIG_DIR";
constexpr const char* kDefaultRigFile = "default_rig.json";

bool holdsDefaultRig(const std::filesystem::path& dir) {
    std::error_code ec;
    return std::filesystem::is_regular_file(dir / kDefaultRigFile, ec);
}

}  // namespace

std::filesystem::path executableDir() {
    std::error_code ec;
    const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
    if (ec || exe.empty()) return {};
    return exe.parent_path();
}

std::filesystem::path shippedRigDir() {
    // An explicit choice is honoured or reported, never silently replaced by the shipped rigs.
    if (const char* dir = std::getenv(kRigDirVariable); dir && *dir) {
        if (holdsDefaultRig(dir)) return dir;
        throw schema::Error(
            schema::ErrorKind::kNotFound, "default rig",
            std::string("no ") + kDefaultRigFile + " in " + dir + " ($" + kRigDirVariable + ")");
    }
    const std::filesystem::path exeDir = executableDir();
    const std::filesystem::path dir = (exeDir / PROSODB_RIGS_FROM_BIN).lexically_normal();
    if (!exeDir.empty() && holdsDefaultRig(dir)) return dir;
    const std::string place =
        exeDir.empty() ? std::string("the program's directory (/proc/self/exe is unreadable)")
                       : dir.string() + " (beside the program)";
    throw schema::Error(schema::ErrorKind::kNotFound, "default rig",
                        std::string("no ") + kDefaultRigFile + " in " + place + ", and $" +
                            kRigDirVariable + " is not set to a directory holding one");
}

}  // namespace prosodb::platform
