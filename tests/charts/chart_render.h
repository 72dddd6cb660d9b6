// tests/charts/chart_render.h: one panel drawn at 96 dpi, so that scene coordinates are image
// pixels and a value's position in a chart can be looked up in the image. Header-only.
#pragma once

#include <QChart>
#include <QImage>
#include <QPainter>
#include <memory>

#include "app/charts/figure_scene.h"
#include "tests/charts/qt_app.h"

namespace prosodb::testing {

struct RenderedPanel {
    std::unique_ptr<charts::FigureScene> scene;
    QImage image;

    QChart* chart() const { return scene->charts().at(0); }
    // The image pixel of (x, y) in the axes of `series`.
    QPoint pixelOf(double x, double y, QAbstractSeries* series) const {
        const QPointF p = chart()->mapToScene(chart()->mapToPosition(QPointF(x, y), series));
        return QPoint(static_cast<int>(std::floor(p.x())), static_cast<int>(std::floor(p.y())));
    }
};

inline RenderedPanel renderPanel(const charts::Panel& panel, int width = 800, int height = 600) {
    ensureChartsApp();
    charts::ComparisonFigure figure;
    figure.panels = {panel};
    RenderedPanel out;
    out.scene = std::make_unique<charts::FigureScene>(figure, QSizeF(width, height));
    out.image = QImage(width, height, QImage::Format_ARGB32_Premultiplied);
    out.image.fill(Qt::white);
    QPainter painter(&out.image);
    out.scene->render(painter, QRectF(0, 0, width, height));
    painter.end();
    return out;
}

// The series of `chart` whose objectName is `name`, or null.
inline QAbstractSeries* seriesNamed(QChart* chart, const QString& name) {
    for (QAbstractSeries* s : chart->series())
        if (s->objectName() == name) return s;
    return nullptr;
}

}  // namespace prosodb::testing
