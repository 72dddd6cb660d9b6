// importers/internal/label_text.h: what the line-based legacy label readers (lab, hlb, tpl) share.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace prosodb::importers {

// A whole text file, refused (kParse naming the file and its size) when larger than maxBytes
// so that a stray multi-gigabyte file is never read into memory; kIo when unreadable.
std::string readBoundedText(const std::filesystem::path& path, std::uintmax_t maxBytes);

// The lines of a text, without their "\n" or "\r\n" ends and without a leading UTF-8 BOM.
// Views into `text`, which must outlive them.
std::vector<std::string_view> textLines(std::string_view text);

// Fields separated by runs of spaces and tabs; none for a blank line.
std::vector<std::string_view> whitespaceFields(std::string_view line);

// The line without leading and trailing spaces, tabs and carriage returns.
std::string_view trimmed(std::string_view line);

// A whole decimal integer (an optional '-' then digits, nothing else) within int64; false
// otherwise.
bool parseInt64(std::string_view text, std::int64_t& value);
// A finite number in decimal or exponent form (nothing else); false otherwise.
bool parseFiniteDouble(std::string_view text, double& value);

}  // namespace prosodb::importers
