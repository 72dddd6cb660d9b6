// app/charts/figure_scene.h: a whole figure (title, panels in a grid, caption) laid out in a
// graphics scene, ready to be painted on any device: an image, an SVG, a printer.
#pragma once

#include <QChart>
#include <QGraphicsScene>
#include <QRectF>
#include <QSizeF>
#include <memory>
#include <vector>

#include "app/charts/figure.h"

class QPainter;

namespace prosodb::charts {

// Builds the chart of one panel: buildCurveChart or buildBarChart. The studio's compare view and
// the offscreen figures both draw panels with it.
std::unique_ptr<QChart> buildPanelChart(const Panel& panel);

// The panels of a figure laid out on `logicalSize` (in 1/96 inch, the unit charts are laid out
// in): the title across the top, then panels row by row in figureColumns(figure) equal cells,
// the caption across the bottom. Needs a QApplication. Throws schema::Error (kInvalidArgument)
// for a figure validateFigure refuses, or a size under 64 × 64.
class FigureScene {
public:
    FigureScene(const ComparisonFigure& figure, QSizeF logicalSize);
    ~FigureScene();
    FigureScene(const FigureScene&) = delete;
    FigureScene& operator=(const FigureScene&) = delete;

    // The charts, one per panel in the figure's order, owned by the scene.
    const std::vector<QChart*>& charts() const { return m_charts; }
    // Where panel `index` sits, in logical units.
    QRectF panelRect(std::size_t index) const { return m_cells.at(index); }
    QRectF sceneRect() const { return m_scene.sceneRect(); }

    // Paints the white figure into `target` of `painter`'s device, scaled from the logical size.
    void render(QPainter& painter, const QRectF& target);

private:
    QGraphicsScene m_scene;
    std::vector<QChart*> m_charts;
    std::vector<QRectF> m_cells;
};

}  // namespace prosodb::charts
