// importers/c3d_reader.h: reads C3D motion-capture files (Intel, DEC, MIPS; integer or float
// storage).
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>

#include "importers/c3d_data.h"

namespace prosodb::importers {

struct C3dReadOptions {
    // A data section shorter than the frame count says is an error unless this is set; then
    // the whole frames present are read and `frames` says how many.
    bool acceptTruncated = false;
};

// Reads a C3D file. Fails with kIo when it cannot be read, kParse naming the file and the byte
// offset when it is not C3D (no 0x50 key, unknown processor type), when a pointer or count
// leads past the end of the file (parameter section, data start, truncated frames), or when
// the counts contradict each other; never allocates more than the file's size warrants.
C3dData readC3d(const std::filesystem::path& path, const C3dReadOptions& options = {});

// The same, on bytes in memory; `name` names them in messages.
C3dData readC3dBytes(std::span<const std::uint8_t> bytes,
                     const std::string& name,
                     const C3dReadOptions& options = {});

// True when the first bytes look like a C3D header (0x50 key, a plausible parameter block).
bool looksLikeC3d(const std::filesystem::path& path);

}  // namespace prosodb::importers
