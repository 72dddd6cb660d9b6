// importers/hlb_file.h: EMU legacy hierarchical label files (.hlb): items per level, and links.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace prosodb::importers {

// "<id> <label> [<label>...]": one item of a level block.
struct HlbItem {
    std::int64_t id = 0;              // >= 0, unique in the file.
    std::vector<std::string> labels;  // May be empty ("8" alone: an item with an empty label).
    int lineNumber = 0;
};

// A level block: the header line "<Level> [<attribute>...]" (EMU repeats the level's own name:
// "Word Word Accent Text"), then its items up to a blank line.
struct HlbLevel {
    std::string name;
    std::vector<std::string> header;  // The header's fields after the level name.
    std::vector<HlbItem> items;       // In file order, which is the sequence order.
    int lineNumber = 0;

    // The attribute that the item's k-th label (0-based) belongs to, as emuR reads it: label 0
    // is the level's own; label k >= 1 is the k-th header field that is not the level's name.
    // "" when the header names fewer attributes.
    std::string attributeOf(std::size_t k) const;
};

// "<from id> <to id> <to id>...": legacy EMU lists every item each item dominates, on every
// level below (the transitive closure), not only its direct children.
struct HlbLinkLine {
    std::int64_t from = 0;
    std::vector<std::int64_t> to;
    int lineNumber = 0;
};

struct HlbFile {
    std::int64_t maxId = 0;  // Line 2 of the file: EMU's largest id in use.
    std::vector<HlbLevel> levels;
    std::vector<HlbLinkLine> links;

    const HlbLevel* findLevel(const std::string& name) const;
};

// Files larger than this are refused before they are read.
constexpr std::uintmax_t kMaxHlbFileBytes = 64u << 20;

// Parses an hlb file. Line 1 is "**EMU hierarchical labels**" (trailing blanks allowed), line
// 2 the largest id. Then a line whose first field is not a number opens a level block, whose
// item lines run to the next blank line (or the next block header); number lines outside a
// block are link lines. CRLF and a BOM are accepted. kParse "where:line: ..." for a missing
// header or id line, an id that is not a whole number from 0 to 2^53, an id used twice, a level
// block given twice, or a link naming an id that no item has.
HlbFile parseHlbFile(std::string_view text, const std::string& where);
// Reads a file (kIo when unreadable, kParse when over kMaxHlbFileBytes), then as parseHlbFile.
HlbFile readHlbFile(const std::filesystem::path& path);

}  // namespace prosodb::importers
