// app/cli/delimited_output.h: rows of cells as CSV (RFC 4180 quoting), TSV or an aligned table, for the analysis commands.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

namespace prosodb::cli {

enum class Delimited { kCsv, kTsv };

// Writes one line: CSV quotes a cell holding a comma, quote or line break (quotes doubled);
// TSV has no quoting, so tabs and line breaks inside a cell become spaces.
void writeDelimitedLine(std::ostream& out, const std::vector<std::string>& cells, Delimited kind);

// A value as data: the shortest text that reads back as the same double ("NA" for NaN, as R
// writes a missing value; "Inf"/"-Inf" for infinities, as R reads them).
std::string dataNumber(double value);

// `rows` (a header row, then data rows) with a last column "synthetic": `synthetic` ("true" or
// "false") on every data row, for tables whose every row pools the same takes (a viseme
// library's groups pool all of its fits).
std::vector<std::vector<std::string>> withSyntheticColumn(std::vector<std::vector<std::string>> rows, bool synthetic);

}  // namespace prosodb::cli
