// app/cli/comparison_output.h: a group comparison as JSON, tidy CSV rows, text tables and a chart figure.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/pipeline/group_comparison.h"

// The charts library draws figures when this build has it (Qt found, app/charts present).
#if defined(PROSODB_HAVE_CHARTS) && __has_include("app/charts/plot_file.h")
#define PROSODB_COMPARE_PLOT 1
#include "app/charts/comparison_figure.h"
#include "app/charts/plot_file.h"
#endif

namespace prosodb::cli {

// Groups, curves (per point, per group: n, mean, sd) and measures with their pair tests;
// non-finite numbers as null.
nlohmann::ordered_json comparisonJson(const pipeline::Comparison& c);
// One header row, then one row per (section, name, group or pair, point) value: R's tidy layout.
std::vector<std::vector<std::string>> comparisonRows(const pipeline::Comparison& c);
// The groups, the measures with their tests, and the curves, as aligned text tables.
void printComparisonTables(std::ostream& out, const pipeline::Comparison& c);

#ifdef PROSODB_COMPARE_PLOT
// Curves as mean ± sd bands, measures as bars with error bars grouped by unit (the studio's
// compare view draws the same figure).
using charts::comparisonFigure;
#endif

}  // namespace prosodb::cli
