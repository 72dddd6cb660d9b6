// app/charts/figure_scene.cpp: laying out the panels of a figure.
#include "app/charts/figure_scene.h"

#include <QCoreApplication>
#include <QFontMetricsF>
#include <QGraphicsLayout>
#include <QGraphicsSimpleTextItem>
#include <QPainter>

#include <fmt/format.h>

#include "app/charts/bar_chart.h"
#include "app/charts/chart_style.h"
#include "app/charts/curve_chart.h"
#include "app/charts/scatter_chart.h"
#include "schema/error.h"

namespace prosodb::charts {

namespace {

constexpr double kMinimumSide = 64.0;
constexpr double kPadding = 6.0;
constexpr double kCaptionPoints = 8.0;

// Adds `text` centred horizontally in [0, width] at `top`; returns the height it takes.
double addCentredText(QGraphicsScene& scene,
                      const std::string& text,
                      const QFont& font,
                      QColor colour,
                      double width,
                      double top) {
    if (text.empty()) return 0.0;
    auto* item = scene.addSimpleText(toQString(text), font);
    item->setBrush(colour);
    const QRectF box = item->boundingRect();
    item->setPos(std::max(0.0, (width - box.width()) / 2.0), top);
    return box.height() + kPadding;
}

}  // namespace

std::unique_ptr<QChart> buildPanelChart(const Panel& panel) {
    return std::visit(
        [](const auto& p) -> std::unique_ptr<QChart> {
            using P = std::decay_t<decltype(p)>;
            if constexpr (std::is_same_v<P, CurvePanel>)
                return buildCurveChart(p);
            else if constexpr (std::is_same_v<P, BarPanel>)
                return buildBarChart(p);
            else
                return buildScatterChart(p);
        },
        panel);
}

FigureScene::FigureScene(const ComparisonFigure& figure, QSizeF logicalSize) {
    validateFigure(figure);
    if (!(logicalSize.width() >= kMinimumSide && logicalSize.height() >= kMinimumSide))
        throw schema::Error(
            schema::ErrorKind::kInvalidArgument, "figure",
            fmt::format("a layout of {} × {} logical pixels is under {} × {}", logicalSize.width(),
                        logicalSize.height(), kMinimumSide, kMinimumSide));
    const double width = logicalSize.width();
    const double height = logicalSize.height();
    m_scene.setSceneRect(0, 0, width, height);
    m_scene.setBackgroundBrush(Qt::white);

    double top = kPadding;
    top += addCentredText(m_scene, figure.title, chartFont(kTitlePoints + 1.0, true),
                          QColor(0x11, 0x11, 0x11), width, top);
    double bottom = height;
    if (!figure.caption.empty()) {
        QFont font = chartFont(kCaptionPoints);
        font.setItalic(true);
        const double captionHeight = QFontMetricsF(font).height() + kPadding;
        bottom -= captionHeight;
        addCentredText(m_scene, figure.caption, font, QColor(0x44, 0x44, 0x44), width, bottom);
    }

    const int columns = figureColumns(figure);
    const int count = static_cast<int>(figure.panels.size());
    const int rows = (count + columns - 1) / columns;
    const double cellWidth = width / columns;
    const double cellHeight = std::max(1.0, (bottom - top) / rows);
    for (int i = 0; i < count; ++i) {
        const QRectF cell((i % columns) * cellWidth, top + (i / columns) * cellHeight, cellWidth,
                          cellHeight);
        std::unique_ptr<QChart> chart = buildPanelChart(figure.panels[static_cast<std::size_t>(i)]);
        QChart* raw = chart.release();
        m_scene.addItem(raw);  // The scene owns its items from here.
        raw->setGeometry(cell);
        m_charts.push_back(raw);
        m_cells.push_back(cell);
    }
    // Charts lay out their axes and series on posted layout requests: settle them now, since an
    // offscreen figure is painted before any event loop runs.
    for (QChart* chart : m_charts) {
        if (chart->layout()) chart->layout()->activate();
    }
    QCoreApplication::sendPostedEvents();
}

FigureScene::~FigureScene() = default;

void FigureScene::render(QPainter& painter, const QRectF& target) {
    painter.setRenderHint(QPainter::Antialiasing);
    painter.setRenderHint(QPainter::TextAntialiasing);
    painter.fillRect(target, Qt::white);
    m_scene.render(&painter, target, m_scene.sceneRect(), Qt::IgnoreAspectRatio);
}

}  // namespace prosodb::charts
