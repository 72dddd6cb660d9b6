// schema/version.cpp: the one translation unit that is given the version by CMake
// (schema/CMakeLists.txt).
#include "schema/version.h"

#ifndef PROSODB_VERSION
#error "PROSODB_VERSION must be defined by schema/CMakeLists.txt"
#endif

namespace prosodb::schema {

const char* projectVersion() noexcept {
    return PROSODB_VERSION;
}

}  // namespace prosodb::schema
