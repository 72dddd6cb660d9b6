// app/charts/scatter_chart.cpp: points, outlines and labelled centres.
#include "app/charts/scatter_chart.h"

#include <QLegend>
#include <QLegendMarker>
#include <QLineSeries>
#include <QPen>
#include <QScatterSeries>
#include <QValueAxis>
#include <cmath>
#include <limits>

#include "app/charts/chart_style.h"

namespace prosodb::charts {

namespace {

constexpr double kScatterPointSize = 5.0;
constexpr double kScatterCentreSize = 10.0;
constexpr double kScatterPointOpacity = 0.45;

}  // namespace

std::unique_ptr<QChart> buildScatterChart(const ScatterPanel& panel) {
    ComparisonFigure check;
    check.panels.emplace_back(panel);
    validateFigure(check);

    auto chart = std::make_unique<QChart>();
    applyChartStyle(*chart, panelTitle(panel.title, panelHasData(panel)));
    QValueAxis* xAxis = makeValueAxis(panel.xLabel);
    QValueAxis* yAxis = makeValueAxis(panel.yLabel);
    xAxis->setReverse(panel.reverseX);
    yAxis->setReverse(panel.reverseY);
    // A reversed x axis reads from the right, so it sits on top as on a phonetician's chart.
    chart->addAxis(xAxis, panel.reverseX ? Qt::AlignTop : Qt::AlignBottom);
    chart->addAxis(yAxis, panel.reverseX ? Qt::AlignRight : Qt::AlignLeft);

    DataRange xr, yr;
    // Points first, then outlines, then centres, so that every centre is drawn over every point.
    for (std::size_t g = 0; g < panel.groups.size(); ++g) {
        const ScatterGroup& group = panel.groups[g];
        if (group.x.empty()) continue;
        QColor fill = seriesColour(group.colour, g);
        fill.setAlphaF(static_cast<float>(kScatterPointOpacity));
        auto* points = new QScatterSeries;
        points->setObjectName(QStringLiteral("points:%1").arg(g));
        points->setMarkerShape(QScatterSeries::MarkerShapeCircle);
        points->setMarkerSize(kScatterPointSize);
        points->setColor(fill);
        points->setBorderColor(Qt::transparent);
        for (std::size_t i = 0; i < group.x.size(); ++i) {
            points->append(group.x[i], group.y[i]);
            xr.add(group.x[i]);
            yr.add(group.y[i]);
        }
        attachToAxes(*chart, points, xAxis, yAxis);
        hideFromLegend(*chart, points);
    }
    for (std::size_t g = 0; g < panel.groups.size(); ++g) {
        const ScatterGroup& group = panel.groups[g];
        for (std::size_t k = 0; k < group.outlines.size(); ++k) {
            const Outline& o = group.outlines[k];
            if (o.x.empty()) continue;
            auto* line = new QLineSeries;
            line->setObjectName(QStringLiteral("outline:%1:%2").arg(g).arg(k));
            for (std::size_t i = 0; i < o.x.size(); ++i) {
                line->append(o.x[i], o.y[i]);
                xr.add(o.x[i]);
                yr.add(o.y[i]);
            }
            line->append(o.x[0], o.y[0]);
            QPen pen(seriesColour(group.colour, g), kErrorBarWidth);
            if (o.dashed) pen.setStyle(Qt::DashLine);
            line->setPen(pen);
            attachToAxes(*chart, line, xAxis, yAxis);
            hideFromLegend(*chart, line);
        }
    }
    for (std::size_t g = 0; g < panel.groups.size(); ++g) {
        const ScatterGroup& group = panel.groups[g];
        auto* centre = new QScatterSeries;
        centre->setObjectName(QStringLiteral("centre:%1").arg(g));
        centre->setName(toQString(group.name));
        centre->setMarkerShape(QScatterSeries::MarkerShapeCircle);
        centre->setMarkerSize(kScatterCentreSize);
        centre->setColor(seriesColour(group.colour, g));
        centre->setBorderColor(Qt::white);
        if (std::isfinite(group.centreX) && std::isfinite(group.centreY)) {
            centre->append(group.centreX, group.centreY);
            xr.add(group.centreX);
            yr.add(group.centreY);
        }
        if (!group.label.empty()) {
            // A format without @xPoint/@yPoint is drawn as it is: the group's label.
            centre->setPointLabelsFormat(toQString(group.label));
            centre->setPointLabelsVisible(true);
            centre->setPointLabelsFont(chartFont(kLabelPoints + 1.0, true));
            centre->setPointLabelsColor(seriesColour(group.colour, g).darker(170));
            centre->setPointLabelsClipping(false);
        }
        attachToAxes(*chart, centre, xAxis, yAxis);
    }
    chart->legend()->setVisible(panel.legend);
    setNiceRange(*xAxis, xr.empty() ? 0.0 : xr.lo, xr.empty() ? 1.0 : xr.hi);
    setNiceRange(*yAxis, yr.empty() ? 0.0 : yr.lo, yr.empty() ? 1.0 : yr.hi);
    return chart;
}

}  // namespace prosodb::charts
