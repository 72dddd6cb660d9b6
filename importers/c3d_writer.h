// importers/c3d_writer.h: writes C3D files in any of the three processor formats, integer or float
// storage.
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

#include "importers/c3d_data.h"

namespace prosodb::importers {

struct C3dWriteOptions {
    C3dProcessor processor = C3dProcessor::kIntel;
    bool floatStorage = true;
    // |POINT:SCALE|: the integer step (integer storage) and residual unit, in the data's units.
    // 0 picks data.scale when it is positive, else (integer storage) the largest |coordinate|
    // / 32000, or 0.1.
    float scale = 0.0f;
};

// Encodes `data` as a C3D file: header, parameter groups POINT, ANALOG, TRIAL (32-bit first
// and last frame), EVENT (when there are events), and the interleaved data section. More than
// 65,535 frames are written with POINT:FRAMES = 65535, POINT:LONG_FRAMES and the TRIAL fields.
// Invalid samples are written with a residual word of −1 and zero coordinates.
// kInvalidArgument when the arrays disagree with the counts, a coordinate or analog sample does
// not fit 16 bits at the chosen scale (integer storage), there are more than 18 header events,
// more than 255 events, or a label is longer than 255 characters.
std::vector<std::uint8_t> encodeC3d(const C3dData& data, const C3dWriteOptions& options = {});

// Writes encodeC3d's bytes to `path`; kIo when it cannot be written.
void writeC3d(const std::filesystem::path& path,
              const C3dData& data,
              const C3dWriteOptions& options = {});

}  // namespace prosodb::importers
