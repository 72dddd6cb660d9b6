// schema/version.h: the project's version, as CMake's project(prosodb VERSION ...) sets it, for
// every program and corpus.
#pragma once

namespace prosodb::schema {

// "MAJOR.MINOR.PATCH", e.g. "0.1.0": what --version prints and what a corpus records as the
// tool_version that last wrote it.
const char* projectVersion() noexcept;

}  // namespace prosodb::schema
