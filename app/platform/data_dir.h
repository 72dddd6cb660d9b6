// app/platform/data_dir.h: where a program finds the data files prosodb ships (the rigs of
// fitting/rigs).
#pragma once

#include <filesystem>

namespace prosodb::platform {

// The directory of the running program (/proc/self/exe, symbolic links resolved); empty when the
// system does not say.
std::filesystem::path executableDir();

// The directory holding default_rig.json and viseme_targets.json: $PROSODB_RIG_DIR when that
// variable is set (then the only place looked in), else share/prosodb/rigs beside the program's
// bin directory (<exe_dir>/../share/prosodb/rigs), which is where `cmake --install` and the
// Debian package put them and where the build copies them (build/<preset>/share/prosodb/rigs, for
// build/<preset>/bin and the test programs one level below the build directory). Never the
// source tree. kNotFound naming every place looked in when none holds default_rig.json.
std::filesystem::path shippedRigDir();

}  // namespace prosodb::platform
