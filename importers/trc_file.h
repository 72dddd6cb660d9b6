// importers/trc_file.h: reads and writes TRC marker files (Motion Analysis's tab-separated text).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace prosodb::importers {

// A TRC file's markers. Coordinates are in the file's units (`units`, usually "mm" or "m").
struct TrcData {
    double dataRate = 0.0;    // Hz, > 0.
    double cameraRate = 0.0;  // Hz; dataRate when the file gives none.
    std::string units = "mm";
    std::int64_t firstFrame = 1;  // Frame number of the first row.
    std::vector<std::string> markers;
    std::int64_t frames = 0;          // Rows read (NumFrames is not trusted).
    std::vector<float> positions;     // frames × markers × 3; 0 where invalid.
    std::vector<std::uint8_t> valid;  // frames × markers: 0 where a cell is empty or NaN.
    std::vector<double> times;        // Seconds, one per row, as written.

    std::size_t markerCount() const { return markers.size(); }
};

// Reads a TRC file: the 5 header lines (PathFileType; the DataRate... keys and their values;
// Frame#/Time and marker names; X1 Y1 Z1...), then one row per frame. Empty cells, NaN and
// missing trailing cells mean an unseen marker. kIo when it cannot be read; kParse naming
// the file and line for a header that is not TRC, a non-positive rate, a cell that is not a
// number, or a row with more cells than markers.
TrcData readTrc(const std::filesystem::path& path);

// Writes a TRC file (tabs, CRLF-free, invalid samples as empty cells); times are
// (frame − firstFrame) / dataRate unless `times` holds one per frame. kInvalidArgument when
// the arrays disagree with the counts; kIo when it cannot be written.
void writeTrc(const std::filesystem::path& path, const TrcData& data);

// True when the file's first line starts with "PathFileType".
bool looksLikeTrc(const std::filesystem::path& path);

}  // namespace prosodb::importers
