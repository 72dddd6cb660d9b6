// app/charts/curve_chart.h: a curve panel as a Qt chart: each group's mean as a line over its
// translucent mean ± sd band, on value axes titled with their units, with a legend.
#pragma once

#include <QChart>
#include <memory>

#include "app/charts/figure.h"

namespace prosodb::charts {

// Builds the chart of `panel` (validated: see validateFigure). Series i is drawn in
// seriesColour(panel.series[i].colour, i). The mean of a series breaks into separate lines where
// it is NaN, its band where the mean or sd is NaN; the legend lists every series once.
// Child series are named for tests and tools: objectName "mean:<i>" and "band:<i>".
// The y axis covers every mean ± sd; the x axis every x, both with round ticks.
// Needs a QApplication. Throws schema::Error (kInvalidArgument) for a panel validateFigure refuses.
std::unique_ptr<QChart> buildCurveChart(const CurvePanel& panel);

}  // namespace prosodb::charts
