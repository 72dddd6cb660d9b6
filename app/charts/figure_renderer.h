// app/charts/figure_renderer.h: a figure drawn offscreen into an image, a PNG file or an SVG file.
#pragma once

#include <QImage>
#include <QSizeF>
#include <filesystem>

#include "app/charts/figure.h"
#include "app/charts/plot_file.h"

namespace prosodb::charts {

// The logical layout size (1/96 inch units) of a figure of `size`: its pixels × 96 / dpi.
QSizeF logicalSize(const PlotSize& size);

// Draws `figure` on a white image of size.widthPx × size.heightPx pixels (resolvePlotSize) that
// records size.dpi.
// Needs a QApplication. Throws schema::Error (kInvalidArgument) for an invalid figure or size.
QImage renderFigureImage(const ComparisonFigure& figure, const PlotSize& size);

// Writes the image of `figure` as a PNG file at `path`. Throws as renderFigureImage, and
// schema::Error (kIo, where `path`) when the file cannot be written; no partial file remains.
void writeFigurePng(const ComparisonFigure& figure,
                    const std::filesystem::path& path,
                    const PlotSize& size);

// Writes `figure` as an SVG file at `path`, its text as text and its curves as paths, sized in
// inches as the PNG of the same PlotSize. Throws as writeFigurePng.
void writeFigureSvg(const ComparisonFigure& figure,
                    const std::filesystem::path& path,
                    const PlotSize& size);

}  // namespace prosodb::charts
