// app/charts/comparison_view.cpp: chart views in a grid.
#include "app/charts/comparison_view.h"

#include <QChartView>
#include <QGridLayout>
#include <QLabel>
#include <QVBoxLayout>
#include <memory>

#include "app/charts/chart_style.h"
#include "app/charts/figure_scene.h"
#include "schema/error.h"

namespace prosodb::charts {

ComparisonView::ComparisonView(QWidget* parent)
    : QWidget(parent),
      m_title(new QLabel(this)),
      m_caption(new QLabel(this)),
      m_grid(new QGridLayout) {
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    m_title->setAlignment(Qt::AlignHCenter);
    m_title->setFont(chartFont(kTitlePoints + 1.0, true));
    m_caption->setAlignment(Qt::AlignHCenter);
    QFont captionFont = chartFont(kLabelPoints);
    captionFont.setItalic(true);
    m_caption->setFont(captionFont);
    m_grid->setSpacing(0);
    layout->addWidget(m_title);
    layout->addLayout(m_grid, 1);
    layout->addWidget(m_caption);
    QPalette pal = palette();
    pal.setColor(QPalette::Window, Qt::white);
    setPalette(pal);
    setAutoFillBackground(true);
    clear();
}

void ComparisonView::setFigure(const ComparisonFigure& figure) {
    validateFigure(figure);
    // Build every chart before touching the shown ones, so that a failure keeps the old figure.
    std::vector<std::unique_ptr<QChart>> charts;
    for (const Panel& panel : figure.panels) charts.push_back(buildPanelChart(panel));
    clear();
    m_figure = figure;
    const int columns = figureColumns(figure);
    for (std::size_t i = 0; i < charts.size(); ++i) {
        auto* view = new QChartView(charts[i].release(), this);  // The view owns its chart.
        view->setRenderHint(QPainter::Antialiasing);
        view->setFrameShape(QFrame::NoFrame);
        view->setMinimumSize(240, 180);
        const int index = static_cast<int>(i);
        // The last panel takes what its row leaves: often the widest (19 parameters as bars).
        const int span = i + 1 == charts.size() ? columns - index % columns : 1;
        m_grid->addWidget(view, index / columns, index % columns, 1, span);
        m_views.push_back(view);
    }
    m_title->setText(toQString(figure.title));
    m_title->setVisible(!figure.title.empty());
    m_caption->setText(toQString(figure.caption));
    m_caption->setVisible(!figure.caption.empty());
}

void ComparisonView::clear() {
    for (QChartView* view : m_views) {
        m_grid->removeWidget(view);
        delete view;
    }
    m_views.clear();
    m_figure = ComparisonFigure{};
    m_title->clear();
    m_title->hide();
    m_caption->clear();
    m_caption->hide();
}

void ComparisonView::exportFigure(const std::filesystem::path& path, const PlotSize& size) const {
    if (m_figure.panels.empty())
        throw schema::Error(schema::ErrorKind::kInvalidArgument, path.string(),
                            "the compare view shows no figure to export");
    writeFigure(m_figure, path, size);
}

void ComparisonView::exportPanel(std::size_t index,
                                 const std::filesystem::path& path,
                                 const PlotSize& size) const {
    if (index >= m_figure.panels.size())
        throw schema::Error(schema::ErrorKind::kInvalidArgument, path.string(),
                            "the compare view shows " + std::to_string(m_figure.panels.size()) +
                                " panels, not a panel " + std::to_string(index + 1));
    ComparisonFigure one;
    one.caption = m_figure.caption;
    one.panels = {m_figure.panels[index]};
    writeFigure(one, path, size);
}

}  // namespace prosodb::charts
