// app/cli/delimited_output.h: rows of cells as CSV (RFC 4180 quoting), TSV or an aligned table, for
// the analysis commands.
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

}  // namespace prosodb::cli
