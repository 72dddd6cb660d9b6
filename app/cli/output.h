// app/cli/output.h: how commands print data (table or JSON) and messages.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

namespace prosodb::cli {

enum class Format { kTable, kJson };

// Adds --format table|json to a command, defaulting to table.
void addFormatOption(CLI::App& command, Format& format);

// A plain aligned text table; numbers are right-aligned when `numeric[i]` is set.
class Table {
public:
    explicit Table(std::vector<std::string> header, std::vector<bool> numeric = {});
    void add(std::vector<std::string> row);
    void print(std::ostream& out) const;
    bool empty() const { return m_rows.empty(); }

private:
    std::vector<std::string> m_header;
    std::vector<bool> m_numeric;
    std::vector<std::vector<std::string>> m_rows;
};

// Prints JSON with two-space indentation and a final newline.
void printJson(std::ostream& out, const nlohmann::json& value);

// "prosodb: warning: <message>" on stderr.
void warn(const std::string& message);

// The hand-corrected tracks an output read, as one sentence: "hand-corrected tracks: f0 of
// 0000/msajc003 (version 2), fm of ... (and 3 more)"; "" when there are none.
std::string correctedTracksText(const std::vector<std::string>& corrected);
// "prosodb: note: <correctedTracksText>" on stderr when there are any: outputs without room for
// the statement (CSV, TSV, tracks' frames) still say so.
void noteCorrectedTracks(const std::vector<std::string>& corrected);

// True when stderr is a terminal, so that progress is worth showing.
bool showProgress();

// A number with up to `digits` significant decimals and no trailing zeros: 2.90445, 20000.
std::string formatNumber(double value, int digits = 6);

}  // namespace prosodb::cli
