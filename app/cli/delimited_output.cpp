// app/cli/delimited_output.cpp: CSV and TSV lines, numbers as data.
#include "app/cli/delimited_output.h"

#include <cmath>
#include <ostream>

#include <fmt/format.h>

namespace prosodb::cli {

namespace {

std::string csvCell(const std::string& cell) {
    if (cell.find_first_of(",\"\n\r") == std::string::npos) return cell;
    std::string quoted = "\"";
    for (char c : cell) {
        if (c == '"') quoted += '"';
        quoted += c;
    }
    return quoted + '"';
}

std::string tsvCell(std::string cell) {
    for (char& c : cell) {
        if (c == '\t' || c == '\n' || c == '\r') c = ' ';
    }
    return cell;
}

}  // namespace

void writeDelimitedLine(std::ostream& out, const std::vector<std::string>& cells, Delimited kind) {
    for (std::size_t i = 0; i < cells.size(); ++i) {
        if (i) out << (kind == Delimited::kCsv ? ',' : '\t');
        out << (kind == Delimited::kCsv ? csvCell(cells[i]) : tsvCell(cells[i]));
    }
    out << '\n';
}

std::string dataNumber(double value) {
    if (std::isnan(value)) return "NA";
    if (std::isinf(value)) return value > 0 ? "Inf" : "-Inf";
    return fmt::format("{}", value);
}

}  // namespace prosodb::cli
