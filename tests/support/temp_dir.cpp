// tests/support/temp_dir.cpp: temporary folders and the shared data's location.
#include "tests/support/temp_dir.h"

#include <atomic>
#include <system_error>

#include <fmt/format.h>
#include <unistd.h>

namespace prosodb::testing {

namespace fs = std::filesystem;

TempDir::TempDir() {
    static std::atomic<int> counter{0};
    m_path = fs::temp_directory_path() / fmt::format("prosodb-test-{}-{}", getpid(), counter++);
    fs::remove_all(m_path);
    fs::create_directories(m_path);
}

TempDir::~TempDir() {
    std::error_code ec;
    fs::remove_all(m_path, ec);
}

fs::path sharedData() {
    const fs::path data(PROSODB_SHARED_DATA);
    std::error_code ec;
    return fs::is_directory(data, ec) ? data : fs::path();
}

}  // namespace prosodb::testing
