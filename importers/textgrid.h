// importers/textgrid.h: Praat TextGrid files (long and short text forms; UTF-8 or UTF-16) read and
// written.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace prosodb::importers {

struct TextGridInterval {
    double xmin = 0;  // Seconds.
    double xmax = 0;  // Seconds, >= xmin.
    std::string text;
};

struct TextGridPoint {
    double time = 0;  // Seconds.
    std::string mark;
};

// An IntervalTier (intervals) or a TextTier (points).
struct TextGridTier {
    std::string name;
    bool interval = true;
    double xmin = 0;
    double xmax = 0;
    std::vector<TextGridInterval> intervals;
    std::vector<TextGridPoint> points;
};

struct TextGrid {
    double xmin = 0;
    double xmax = 0;
    std::vector<TextGridTier> tiers;
};

// Parses a TextGrid in Praat's long ("xmin = 0") or short (values only) text form. The bytes
// may be UTF-8 (with or without BOM) or UTF-16 with a BOM, either byte order. As Praat does,
// anything that is not a number, a "string" (with "" for a quote) or a <flag> is skipped, and
// "!" starts a comment to the end of the line. kParse "where:line: ..." for bad encoding, a
// missing or wrong header, a truncated file, a count that exceeds what the file can hold,
// an interval that ends before it starts or overlaps its predecessor, points out of order.
TextGrid parseTextGrid(std::string_view bytes, const std::string& where);
// Reads a file; kIo when unreadable, then as parseTextGrid.
TextGrid readTextGrid(const std::filesystem::path& path);

// The long text form, UTF-8, as Praat writes it (numbers printed to round-trip exactly).
std::string textGridText(const TextGrid& grid);
void writeTextGrid(const std::filesystem::path& path, const TextGrid& grid);

}  // namespace prosodb::importers
