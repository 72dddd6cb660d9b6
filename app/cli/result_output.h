// app/cli/result_output.h: printing EQL result lists as table, CSV, TSV or JSON.
#pragma once

#include <iosfwd>

#include <CLI/CLI.hpp>

#include "db/eql/result.h"

namespace prosodb::cli {

enum class ResultFormat { kTable, kCsv, kTsv, kJson };

// Adds --format table|csv|tsv|json, defaulting to table.
void addResultFormatOption(CLI::App& command, ResultFormat& format);

// One row per result in emuR's columns (db/eql/result.h): CSV and TSV with a header row, JSON
// as an array of objects. Times are in ms with up to 6 decimals; a missing value is NA (null
// in JSON), as R prints it.
void printResults(std::ostream& out, const db::eql::ResultList& rows, ResultFormat format);

// The cells of one row, in resultColumns() order, as printResults writes them.
std::vector<std::string> resultCells(const db::eql::ResultRow& row);

}  // namespace prosodb::cli
