// importers/csv_table.cpp: a small RFC 4180 reader.
#include "importers/csv_table.h"

#include <algorithm>
#include <set>

#include <fmt/format.h>

#include "importers/emudb.h"
#include "schema/error.h"

namespace prosodb::importers {

namespace {

std::string csvTrim(std::string s) {
    const auto notSpace = [](char c) { return c != ' ' && c != '\t'; };
    s.erase(s.begin(), std::find_if(s.begin(), s.end(), notSpace));
    s.erase(std::find_if(s.rbegin(), s.rend(), notSpace).base(), s.end());
    return s;
}

}  // namespace

CsvTable parseCsvTable(std::string_view text, const std::string& where) {
    using schema::Error;
    using schema::ErrorKind;
    std::vector<std::vector<std::string>> records;
    std::vector<int> starts;
    std::vector<std::string> record;
    std::string cell;
    bool quoted = false, wasQuoted = false, any = false;
    int line = 1, start = 1;
    auto endCell = [&] {
        record.push_back(wasQuoted ? cell : csvTrim(cell));
        cell.clear();
        wasQuoted = false;
    };
    auto endRecord = [&] {
        endCell();
        const bool blank = record.size() == 1 && record[0].empty() && !any;
        if (!blank) {
            records.push_back(std::move(record));
            starts.push_back(start);
        }
        record.clear();
        any = false;
    };
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (quoted) {
            if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') {
                cell += '"';
                ++i;
            } else if (c == '"') {
                quoted = false;
            } else {
                if (c == '\n') ++line;
                cell += c;
            }
            continue;
        }
        if (c == '"' && csvTrim(cell).empty()) {
            cell.clear();
            quoted = wasQuoted = any = true;
        } else if (c == ',') {
            endCell();
            any = true;
        } else if (c == '\n' || c == '\r') {
            if (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n') ++i;
            endRecord();
            start = ++line;
        } else {
            cell += c;
        }
    }
    if (quoted)
        throw Error(ErrorKind::kParse, fmt::format("{}:{}", where, start), "unclosed quote");
    if (!cell.empty() || !record.empty() || any) endRecord();
    if (records.empty()) throw Error(ErrorKind::kParse, where, "no header row");
    CsvTable table;
    table.columns = records[0];
    std::set<std::string> seen;
    for (const std::string& name : table.columns) {
        if (name.empty())
            throw Error(ErrorKind::kParse, fmt::format("{}:{}", where, starts[0]),
                        "a column of the header has no name");
        if (!seen.insert(name).second)
            throw Error(ErrorKind::kParse, fmt::format("{}:{}", where, starts[0]),
                        fmt::format("column {} appears twice", name));
    }
    for (std::size_t r = 1; r < records.size(); ++r) {
        if (records[r].size() != table.columns.size())
            throw Error(ErrorKind::kParse, fmt::format("{}:{}", where, starts[r]),
                        fmt::format("{} cells where the header has {}", records[r].size(),
                                    table.columns.size()));
        table.rows.push_back(std::move(records[r]));
        table.lines.push_back(starts[r]);
    }
    return table;
}

CsvTable readCsvTable(const std::filesystem::path& file) {
    return parseCsvTable(readTextFile(file), file.string());
}

}  // namespace prosodb::importers
