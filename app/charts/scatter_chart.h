// app/charts/scatter_chart.h: a scatter panel as a Qt chart: each group's points, outlines and
// labelled centre in its colour, on value axes that may run reversed.
#pragma once

#include <QChart>
#include <memory>

#include "app/charts/figure.h"

namespace prosodb::charts {

// Builds the chart of `panel` (validated: see validateFigure). Group i is drawn in
// seriesColour(group.colour, i): its points small and translucent, its outlines as lines
// (dashed where asked), its centre as a large marker with the group's label beside it; the
// legend lists each group once (by its centre). Child series are named "points:<i>",
// "outline:<i>:<k>" and "centre:<i>". The axes cover every point, outline and centre.
// Needs a QApplication. Throws schema::Error (kInvalidArgument) for a panel validateFigure refuses.
std::unique_ptr<QChart> buildScatterChart(const ScatterPanel& panel);

}  // namespace prosodb::charts
