// tests/support/temp_dir.h: a fresh folder per test, removed afterwards.
#pragma once

#include <filesystem>
#include <string>

namespace prosodb::testing {

// Creates a unique folder under the system's temporary folder; removes it on destruction.
class TempDir {
public:
    TempDir();
    ~TempDir();
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;

    const std::filesystem::path& path() const { return m_path; }
    std::filesystem::path operator/(const std::string& name) const { return m_path / name; }

private:
    std::filesystem::path m_path;
};

// ../shared/data beside the project, or an empty path when it is not there.
std::filesystem::path sharedData();
// The shared file's path; the calling test is skipped, saying what is missing, when absent.
#define PROSODB_SHARED_FILE(var, relative)                                           \
    const std::filesystem::path var = ::prosodb::testing::sharedData() / (relative); \
    if (::prosodb::testing::sharedData().empty() || !std::filesystem::exists(var))   \
    GTEST_SKIP() << "needs ../shared/data/" << (relative) << ", which is not there"

}  // namespace prosodb::testing
