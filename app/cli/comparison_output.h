// app/cli/comparison_output.h: a group comparison as JSON, tidy CSV rows, text tables and a chart
// figure, marked where it comes from synthetic motion capture.
#pragma once

#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/analysis/group_comparison.h"
#include "app/analysis/synthetic_mark.h"

// The charts library draws figures when this build has it (Qt found, app/charts present).
#if defined(PROSODB_HAVE_CHARTS) && __has_include("app/charts/plot_file.h")
#define PROSODB_COMPARE_PLOT 1
#include "app/charts/comparison_figure.h"
#include "app/charts/plot_file.h"
#endif

namespace prosodb::cli {

// Each layout takes `synthetic`, what of `c` comes from synthetic takes (analysis::syntheticPartOf;
// nullopt: nothing), and says so.

// Groups, curves (per point, per group: n, mean, sd) and measures with their pair tests;
// non-finite numbers as null. "synthetic_note" (first) is syntheticMarkerText of the note, or
// null; each curve and measure has "synthetic": true or false.
nlohmann::ordered_json comparisonJson(
    const analysis::Comparison& c,
    const std::optional<analysis::SyntheticComparison>& synthetic = std::nullopt);
// One header row, then one row per (section, name, group or pair, point) value: R's tidy layout.
// The last column, `synthetic`, is true on the rows of synthetic measures and curves, else false.
std::vector<std::vector<std::string>> comparisonRows(
    const analysis::Comparison& c,
    const std::optional<analysis::SyntheticComparison>& synthetic = std::nullopt);
// The groups, the measures with their tests, and the curves, as aligned text tables. With
// `synthetic`, a first line of syntheticMarkerText saying that the measures and curves marked
// " *" (after their names) come from it.
void printComparisonTables(
    std::ostream& out,
    const analysis::Comparison& c,
    const std::optional<analysis::SyntheticComparison>& synthetic = std::nullopt);

#ifdef PROSODB_COMPARE_PLOT
// Curves as mean ± sd bands, measures as bars with error bars grouped by unit (the studio's
// compare view draws the same figure). With `synthetic`, titled as the studio titles it
// ("SYNTHETIC motion capture (prosodb synth-mocap), not a recording"), and the panels of
// synthetic curves and the bar panels holding synthetic measures with " (SYNTHETIC motion
// capture)" after their titles.
charts::ComparisonFigure comparisonFigure(
    const analysis::Comparison& c,
    const std::optional<analysis::SyntheticComparison>& synthetic = std::nullopt);
#endif

}  // namespace prosodb::cli
