// app/charts/comparison_figure.h: a group comparison (analysis::compareGroups) as a figure, the
// same for `prosodb compare --plot`, the demo report and the studio's compare view.
#pragma once

#include "app/analysis/group_comparison.h"
#include "app/analysis/synthetic_mark.h"
#include "app/charts/figure.h"

namespace prosodb::charts {

// One curve panel per curve of `c` (mean line over a ± sd band per group, x in % of the
// normalised time, legend "LABEL (n = N)"), then the measures as bars with ± sd error bars, a
// panel per unit (ms, Hz, dB, mm …), except that fitted parameters at their midpoint and at their
// extreme get a panel each (their scale differs from every other measure's). Captioned with what
// the bands mean and the context the curves include. Groups keep their palette colour in every
// panel. Validation is left to the drawing (validateFigure): a comparison without curves or
// measures gives a figure without panels.
ComparisonFigure comparisonFigure(const analysis::Comparison& c);

// Titles `figure` "SYNTHETIC motion capture (prosodb synth-mocap), not a recording", short
// enough for the narrowest export; the synthesis note's details are left to banners and notes.
void markFigureSynthetic(ComparisonFigure& figure);
// The panel's title with " (SYNTHETIC motion capture)" after it, which it keeps when it is
// exported alone.
void markPanelSynthetic(Panel& panel);
// Marks a figure made by comparisonFigure(c) where it shows what came from synthetic takes: its
// title, the panels of those curves (the first panels, one per curve) and the bar panels holding
// those measures.
void markSynthetic(ComparisonFigure& figure,
                   const analysis::Comparison& c,
                   const analysis::SyntheticComparison& synthetic);

}  // namespace prosodb::charts
