// app/charts/comparison_view.h: a figure on screen, for the studio's compare view: one chart view
// per panel in the figure's grid (the last panel spanning what its row leaves free), drawn by the
// same builders as the offscreen plots.
#pragma once

#include <QWidget>
#include <filesystem>
#include <vector>

#include "app/charts/figure.h"
#include "app/charts/plot_file.h"

QT_BEGIN_NAMESPACE
class QChartView;
class QGridLayout;
class QLabel;
QT_END_NAMESPACE

namespace prosodb::charts {

class ComparisonView : public QWidget {
    Q_OBJECT
public:
    explicit ComparisonView(QWidget* parent = nullptr);

    // Shows `figure`, replacing what was shown. Throws schema::Error (kInvalidArgument) for a
    // figure validateFigure refuses, and then keeps showing the previous one.
    void setFigure(const ComparisonFigure& figure);
    // Shows nothing.
    void clear();

    const ComparisonFigure& figure() const { return m_figure; }
    // The chart views, one per panel in the figure's order (empty when nothing is shown).
    const std::vector<QChartView*>& chartViews() const { return m_views; }

    // Writes the shown figure as writeFigure does (PNG or SVG by extension) at `size`.
    // Throws as writeFigure, and schema::Error (kInvalidArgument) when nothing is shown.
    void exportFigure(const std::filesystem::path& path, const PlotSize& size = {}) const;
    // Writes panel `index` of the shown figure alone (with the figure's caption), as exportFigure.
    // Throws as exportFigure, and schema::Error (kInvalidArgument) for an index past the panels.
    void exportPanel(std::size_t index,
                     const std::filesystem::path& path,
                     const PlotSize& size = {}) const;

private:
    ComparisonFigure m_figure;
    QLabel* m_title;
    QLabel* m_caption;
    QGridLayout* m_grid;
    std::vector<QChartView*> m_views;
};

}  // namespace prosodb::charts
