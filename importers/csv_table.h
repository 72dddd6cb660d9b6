// importers/csv_table.h: a CSV file with a header row as text cells (RFC 4180 quoting), for
// tables such as speaker metadata.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace prosodb::importers {

struct CsvTable {
    std::vector<std::string> columns;            // The header row's cells, trimmed.
    std::vector<std::vector<std::string>> rows;  // As many cells as columns each.
    std::vector<int> lines;                      // The file line each row starts on (1-based).
};

// Parses CSV text: cells separated by commas, a cell in double quotes may hold commas, line
// breaks and doubled quotes; unquoted cells are trimmed of spaces; CRLF or LF line ends; blank
// lines skipped. `where` names the text in errors. kParse naming where:line for no header, an
// empty or repeated column name, an unclosed quote, or a row with another number of cells.
CsvTable parseCsvTable(std::string_view text, const std::string& where);

// Reads and parses a file; kIo when it cannot be read, else as parseCsvTable.
CsvTable readCsvTable(const std::filesystem::path& file);

}  // namespace prosodb::importers
