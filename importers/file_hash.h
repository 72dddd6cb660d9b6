// importers/file_hash.h: SHA-256 of files and byte strings, for media and rig identity.
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

namespace prosodb::importers {

// Lower-case hex SHA-256 of a file's bytes, read in 1 MiB blocks. kIo when unreadable.
std::string sha256File(const std::filesystem::path& path);
// Lower-case hex SHA-256 of bytes.
std::string sha256(std::span<const std::uint8_t> bytes);
// A whole file's bytes. kIo when unreadable.
std::vector<std::uint8_t> readFileBytes(const std::filesystem::path& path);

}  // namespace prosodb::importers
