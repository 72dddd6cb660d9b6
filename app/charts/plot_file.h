// app/charts/plot_file.h: the Qt-free way to draw a figure into a file, for the CLI's --plot.
#pragma once

#include <filesystem>

#include "app/charts/figure.h"

namespace prosodb::charts {

// The size of a written figure. Charts are laid out at 96 dpi on widthPx × heightPx scaled by
// 96 / dpi, so `dpi` sets how large text and lines are against the pixels: 2400 × 1600 px at
// 300 dpi is an 8 × 5.3 inch figure with 8–10 pt text. An SVG gets the same size in inches.
// A width or height of 0 is automatic: 4 inches per column and 3 per row of panels at `dpi`,
// with room for the title and caption (a figure of 2 × 2 panels at 300 dpi: 2400 × 1950 px).
struct PlotSize {
    int widthPx = 0;     // 0 (automatic) or 64 … 10000.
    int heightPx = 0;    // 0 (automatic) or 64 … 10000.
    double dpi = 300.0;  // 24 … 1200.
};

// `size` with its automatic width and height worked out for `figure` (clamped to 64 … 10000 px).
// An invalid dpi is left for validatePlotSize to report.
PlotSize resolvePlotSize(const ComparisonFigure& figure, PlotSize size);

// Checks a resolved `size` against the ranges above; throws schema::Error (kInvalidArgument,
// where "plot size").
void validatePlotSize(const PlotSize& size);

// Draws `figure` into `path`, as PNG or SVG by its extension (".png", ".svg", any case), with
// the charts the studio shows. Makes an offscreen QApplication for the call when the program has
// none (see GuiApplicationScope). Overwrites `path`. Throws schema::Error naming `path`:
// kInvalidArgument for another extension, an invalid figure (validateFigure) or size; kIo when
// the file cannot be written (no partial file is left behind); kUnsupported when the program
// runs a QCoreApplication without widgets.
void writeFigure(const ComparisonFigure& figure,
                 const std::filesystem::path& path,
                 const PlotSize& size = {});

}  // namespace prosodb::charts
