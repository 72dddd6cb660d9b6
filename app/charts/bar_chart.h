// app/charts/bar_chart.h: a bar panel as a Qt chart: one cluster of bars per category, one bar
// per group, each with a ± sd error bar (Qt Charts has none: they are line series over the bars).
#pragma once

#include <QChart>
#include <memory>
#include <string>
#include <vector>

#include "app/charts/figure.h"

namespace prosodb::charts {

// The fraction of a category's width its cluster of bars takes (Qt's QBarSeries barWidth).
inline constexpr double kBarClusterWidth = 0.7;

// What the category axis shows: the names with the part every one shares cut off at ':'
// boundaries, and that part as the axis title ("param:OPEN_JAW:mid", "param:JAW_IN:mid" →
// "OPEN_JAW", "JAW_IN" titled "param:*:mid"; "f0:mean", "f0:peak" → "mean", "peak" titled "f0").
// Fewer than two names, nothing shared, or a name that would be left empty: the names whole and
// no title.
struct CategoryLabels {
    std::vector<std::string> labels;
    std::string title;
};
CategoryLabels categoryLabels(const std::vector<std::string>& categories);

// The x position, in category units (category c spans c − 0.5 … c + 0.5), of the centre of
// group `group`'s bar among `groups` bars in category `category`: where Qt Charts draws it.
double barCentre(int category, int group, int groups, double clusterWidth = kBarClusterWidth);

// Builds the chart of `panel` (validated: see validateFigure). Group g is drawn in
// seriesColour(panel.groups[g].colour, g); a NaN mean is drawn as no bar (height 0) without an
// error bar. Each error bar is a line series with objectName "errorbar:<g>:<c>", from mean − sd to
// mean + sd at barCentre(c, g, …) with caps, kept out of the legend. Flagged bars share one
// scatter series "flags" (black triangles at barCentre, 3% of the y axis above zero), in the
// legend as panel.flagLabel; no such series when nothing is flagged. The y axis covers zero and
// every mean ± sd with round ticks. Needs a QApplication. Throws schema::Error (kInvalidArgument)
// for a panel validateFigure refuses.
std::unique_ptr<QChart> buildBarChart(const BarPanel& panel);

}  // namespace prosodb::charts
