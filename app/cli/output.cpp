// app/cli/output.cpp: tables, JSON and messages.
#include "app/cli/output.h"

#include <algorithm>
#include <iostream>

#include <fmt/format.h>
#include <unistd.h>

namespace prosodb::cli {

void addFormatOption(CLI::App& command, Format& format) {
    const std::map<std::string, Format> names{{"table", Format::kTable}, {"json", Format::kJson}};
    command.add_option("--format", format, "Output format: table or json")
        ->transform(CLI::CheckedTransformer(names, CLI::ignore_case))
        ->default_str("table");
}

Table::Table(std::vector<std::string> header, std::vector<bool> numeric)
    : m_header(std::move(header)), m_numeric(std::move(numeric)) {
    m_numeric.resize(m_header.size(), false);
}

void Table::add(std::vector<std::string> row) {
    row.resize(m_header.size());
    m_rows.push_back(std::move(row));
}

void Table::print(std::ostream& out) const {
    std::vector<std::size_t> width(m_header.size());
    for (std::size_t c = 0; c < m_header.size(); ++c) width[c] = m_header[c].size();
    for (const auto& row : m_rows) {
        for (std::size_t c = 0; c < row.size(); ++c) width[c] = std::max(width[c], row[c].size());
    }
    auto line = [&](const std::vector<std::string>& cells) {
        std::string text;
        for (std::size_t c = 0; c < cells.size(); ++c) {
            if (c) text += "  ";
            const std::string pad(width[c] - cells[c].size(), ' ');
            text += m_numeric[c] ? pad + cells[c] : cells[c] + (c + 1 < cells.size() ? pad : "");
        }
        out << text << '\n';
    };
    line(m_header);
    for (const auto& row : m_rows) line(row);
}

void printJson(std::ostream& out, const nlohmann::json& value) {
    out << value.dump(2) << '\n';
}

void warn(const std::string& message) {
    std::cerr << "prosodb: warning: " << message << '\n';
}

std::string correctedTracksText(const std::vector<std::string>& corrected) {
    constexpr std::size_t kNamed = 5;
    if (corrected.empty()) return {};
    std::string out = "hand-corrected tracks: ";
    for (std::size_t i = 0; i < corrected.size() && i < kNamed; ++i)
        out += (i ? ", " : "") + corrected[i];
    if (corrected.size() > kNamed) out += fmt::format(" (and {} more)", corrected.size() - kNamed);
    return out;
}

void noteCorrectedTracks(const std::vector<std::string>& corrected) {
    if (!corrected.empty())
        std::cerr << "prosodb: note: " << correctedTracksText(corrected) << '\n';
}

bool showProgress() {
    return isatty(STDERR_FILENO) != 0;
}

std::string formatNumber(double value, int digits) {
    std::string s = fmt::format("{:.{}f}", value, digits);
    if (s.find('.') != std::string::npos) {
        while (s.back() == '0') s.pop_back();
        if (s.back() == '.') s.pop_back();
    }
    return s;
}

}  // namespace prosodb::cli
