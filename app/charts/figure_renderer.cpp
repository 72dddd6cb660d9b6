// app/charts/figure_renderer.cpp: offscreen PNG and SVG output.
#include "app/charts/figure_renderer.h"

#include <QBuffer>
#include <QFile>
#include <QImageWriter>
#include <QPainter>
#include <QSvgGenerator>
#include <algorithm>
#include <cmath>
#include <system_error>

#include <fmt/format.h>

#include "app/charts/chart_style.h"
#include "app/charts/figure_scene.h"
#include "schema/error.h"

namespace prosodb::charts {

namespace {

using schema::Error;
using schema::ErrorKind;

constexpr double kLayoutDpi = 96.0;
// The automatic size of one panel.
constexpr double kPanelWidthInches = 4.0;
constexpr double kPanelHeightInches = 3.0;

QString qPath(const std::filesystem::path& path) {
    return QString::fromStdString(path.string());
}

// Writes `bytes` to `path` in full, or throws and leaves no file: the figure is produced in
// memory first so that a failure half way never leaves a truncated plot.
void writeBytes(const QByteArray& bytes, const std::filesystem::path& path) {
    QFile file(qPath(path));
    if (!file.open(QIODevice::WriteOnly | QIODevice::Truncate))
        throw Error(ErrorKind::kIo, path.string(),
                    fmt::format("cannot write the plot: {}", file.errorString().toStdString()));
    const qint64 written = file.write(bytes);
    const bool flushed = file.flush();
    if (written != bytes.size() || !flushed) {
        const std::string why = file.errorString().toStdString();
        file.close();
        std::error_code ignored;
        std::filesystem::remove(path, ignored);
        throw Error(ErrorKind::kIo, path.string(), fmt::format("cannot write the plot: {}", why));
    }
}

}  // namespace

PlotSize resolvePlotSize(const ComparisonFigure& figure, PlotSize size) {
    if (!(size.dpi >= 24.0 && size.dpi <= 1200.0)) return size;
    const int columns = figureColumns(figure);
    const int panels = std::max<int>(1, static_cast<int>(figure.panels.size()));
    const int rows = (panels + columns - 1) / columns;
    auto pixels = [&](double inches) {
        return static_cast<int>(std::clamp(std::lround(inches * size.dpi), 64L, 10000L));
    };
    if (size.widthPx == 0) size.widthPx = pixels(kPanelWidthInches * columns);
    if (size.heightPx == 0) {
        const double extra =
            (figure.title.empty() ? 0.0 : 0.3) + (figure.caption.empty() ? 0.0 : 0.2);
        size.heightPx = pixels(kPanelHeightInches * rows + extra);
    }
    return size;
}

void validatePlotSize(const PlotSize& size) {
    auto bad = [](const std::string& what) {
        return Error(ErrorKind::kInvalidArgument, "plot size", what);
    };
    if (!(size.dpi >= 24.0 && size.dpi <= 1200.0))
        throw bad(fmt::format("{} dpi is outside 24 … 1200 dpi", size.dpi));
    if (size.widthPx < 64 || size.widthPx > 10000)
        throw bad(fmt::format("width {} px is outside 64 … 10000 px", size.widthPx));
    if (size.heightPx < 64 || size.heightPx > 10000)
        throw bad(fmt::format("height {} px is outside 64 … 10000 px", size.heightPx));
}

QSizeF logicalSize(const PlotSize& size) {
    const double scale = kLayoutDpi / size.dpi;
    return {size.widthPx * scale, size.heightPx * scale};
}

QImage renderFigureImage(const ComparisonFigure& figure, const PlotSize& requested) {
    const PlotSize size = resolvePlotSize(figure, requested);
    validatePlotSize(size);
    FigureScene scene(figure, logicalSize(size));
    QImage image(size.widthPx, size.heightPx, QImage::Format_ARGB32_Premultiplied);
    image.fill(Qt::white);
    const int dotsPerMetre = static_cast<int>(std::lround(size.dpi / 0.0254));
    image.setDotsPerMeterX(dotsPerMetre);
    image.setDotsPerMeterY(dotsPerMetre);
    QPainter painter(&image);
    scene.render(painter, QRectF(0, 0, size.widthPx, size.heightPx));
    painter.end();
    return image;
}

void writeFigurePng(const ComparisonFigure& figure,
                    const std::filesystem::path& path,
                    const PlotSize& size) {
    const QImage image = renderFigureImage(figure, size);
    QByteArray bytes;
    QBuffer buffer(&bytes);
    buffer.open(QIODevice::WriteOnly);
    QImageWriter writer(&buffer, "png");
    if (!writer.write(image))
        throw Error(ErrorKind::kIo, path.string(),
                    fmt::format("cannot encode the PNG: {}", writer.errorString().toStdString()));
    buffer.close();
    writeBytes(bytes, path);
}

void writeFigureSvg(const ComparisonFigure& figure,
                    const std::filesystem::path& path,
                    const PlotSize& requested) {
    const PlotSize size = resolvePlotSize(figure, requested);
    validatePlotSize(size);
    const QSizeF logical = logicalSize(size);
    FigureScene scene(figure, logical);
    QByteArray bytes;
    QBuffer buffer(&bytes);
    buffer.open(QIODevice::WriteOnly);
    QSvgGenerator generator;
    generator.setOutputDevice(&buffer);
    generator.setResolution(static_cast<int>(kLayoutDpi));
    generator.setSize(logical.toSize());
    generator.setViewBox(QRectF(QPointF(0, 0), logical));
    generator.setTitle(
        toQString(figure.title.empty() ? std::string("prosodb figure") : figure.title));
    generator.setDescription(QStringLiteral("Drawn by prosodb"));
    QPainter painter;
    if (!painter.begin(&generator))
        throw Error(ErrorKind::kIo, path.string(), "cannot start the SVG drawing");
    scene.render(painter, QRectF(QPointF(0, 0), logical));
    painter.end();
    buffer.close();
    writeBytes(bytes, path);
}

}  // namespace prosodb::charts
