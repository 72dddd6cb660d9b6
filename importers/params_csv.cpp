// importers/params_csv.cpp: reading and writing parameter CSV files.
#include "importers/params_csv.h"

#include <charconv>
#include <cmath>
#include <fstream>
#include <optional>

#include <fmt/format.h>

#include "schema/error.h"

namespace prosodb::importers {

namespace {

std::vector<std::string> csvCells(const std::string& line) {
    std::vector<std::string> cells;
    std::string cell;
    for (char c : line) {
        if (c == ',') {
            cells.push_back(cell);
            cell.clear();
        } else if (c != '\r') {
            cell += c;
        }
    }
    cells.push_back(cell);
    for (std::string& s : cells) {
        while (!s.empty() && (s.front() == ' ' || s.front() == '"')) s.erase(s.begin());
        while (!s.empty() && (s.back() == ' ' || s.back() == '"')) s.pop_back();
    }
    return cells;
}

std::optional<double> csvNumber(const std::string& s) {
    double v = 0;
    const char* end = s.data() + s.size();
    auto [ptr, ec] = std::from_chars(s.data(), end, v);
    if (ec != std::errc() || ptr != end || !std::isfinite(v)) return std::nullopt;
    return v;
}

}  // namespace

schema::ParamTrajectory readParamsCsv(const std::filesystem::path& file) {
    std::ifstream in(file);
    if (!in)
        throw schema::Error(schema::ErrorKind::kIo, file.string(), "cannot read the parameter CSV");
    const auto where = [&](long line) { return fmt::format("{}:{}", file.string(), line); };
    std::string line;
    long lineNumber = 1;
    if (!std::getline(in, line))
        throw schema::Error(schema::ErrorKind::kParse, where(1),
                            "empty file: expected a header row");
    const std::vector<std::string> header = csvCells(line);
    std::optional<std::size_t> timeColumn;
    std::vector<std::pair<std::size_t, int>> parameterColumns;
    for (std::size_t c = 0; c < header.size(); ++c) {
        if (header[c] == "time")
            timeColumn = c;
        else if (auto p = schema::findRigParameter(header[c]))
            parameterColumns.emplace_back(c, *p);
    }
    if (!timeColumn)
        throw schema::Error(schema::ErrorKind::kParse, where(1), "no `time` column in the header");
    schema::ParamTrajectory out;
    while (std::getline(in, line)) {
        ++lineNumber;
        if (line.empty() || line == "\r") continue;
        const std::vector<std::string> cells = csvCells(line);
        if (cells.size() != header.size())
            throw schema::Error(
                schema::ErrorKind::kParse, where(lineNumber),
                fmt::format("{} cells where the header has {}", cells.size(), header.size()));
        const auto time = csvNumber(cells[*timeColumn]);
        if (!time)
            throw schema::Error(schema::ErrorKind::kParse, where(lineNumber),
                                "time \"" + cells[*timeColumn] + "\" is not a number");
        if (!out.times.empty() && *time <= out.times.back())
            throw schema::Error(schema::ErrorKind::kParse, where(lineNumber),
                                "times must increase");
        schema::RigParameters k{};
        for (const auto& [column, parameter] : parameterColumns) {
            const auto v = csvNumber(cells[column]);
            if (!v)
                throw schema::Error(schema::ErrorKind::kParse, where(lineNumber),
                                    header[column] + " \"" + cells[column] + "\" is not a number");
            k[static_cast<std::size_t>(parameter)] = *v;
        }
        out.times.push_back(*time);
        out.values.push_back(k);
    }
    return out;
}

void writeParamsCsv(const std::filesystem::path& file,
                    const schema::ParamTrajectory& trajectory,
                    const std::vector<ExtraColumn>& extra) {
    if (trajectory.values.size() != trajectory.times.size())
        throw schema::Error(schema::ErrorKind::kInvalidArgument, file.string(),
                            "values and times differ in length");
    for (const ExtraColumn& c : extra)
        if (c.values.size() != trajectory.times.size())
            throw schema::Error(schema::ErrorKind::kInvalidArgument, file.string(),
                                "column " + c.name + " has the wrong length");
    std::ofstream out(file);
    if (!out)
        throw schema::Error(schema::ErrorKind::kIo, file.string(),
                            "cannot write the parameter CSV");
    out << "time";
    for (const std::string& name : schema::rigParameterNames()) out << ',' << name;
    for (const ExtraColumn& c : extra) out << ',' << c.name;
    out << '\n';
    auto cell = [&](double v) {
        out << ',';
        if (std::isfinite(v)) out << fmt::format("{:.6g}", v);
    };
    for (std::size_t r = 0; r < trajectory.times.size(); ++r) {
        out << fmt::format("{:.6f}", trajectory.times[r]);
        for (double v : trajectory.values[r]) cell(v);
        for (const ExtraColumn& c : extra) cell(c.values[r]);
        out << '\n';
    }
    if (!out) throw schema::Error(schema::ErrorKind::kIo, file.string(), "writing failed");
}

}  // namespace prosodb::importers
