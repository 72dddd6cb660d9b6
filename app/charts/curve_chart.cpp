// app/charts/curve_chart.cpp: mean lines and ± sd bands.
#include "app/charts/curve_chart.h"

#include <QAreaSeries>
#include <QLegend>
#include <QLegendMarker>
#include <QLineSeries>
#include <QPen>
#include <QValueAxis>
#include <cmath>
#include <limits>
#include <vector>

#include "app/charts/chart_style.h"

namespace prosodb::charts {

namespace {

// Half-open index ranges [first, last) over which `keep(i)` holds.
template <typename Keep>
std::vector<std::pair<std::size_t, std::size_t>> runs(std::size_t n, Keep keep) {
    std::vector<std::pair<std::size_t, std::size_t>> out;
    std::size_t i = 0;
    while (i < n) {
        while (i < n && !keep(i)) ++i;
        const std::size_t first = i;
        while (i < n && keep(i)) ++i;
        if (i > first) out.emplace_back(first, i);
    }
    return out;
}

}  // namespace

std::unique_ptr<QChart> buildCurveChart(const CurvePanel& panel) {
    ComparisonFigure check;
    check.panels.emplace_back(panel);
    validateFigure(check);

    auto chart = std::make_unique<QChart>();
    applyChartStyle(*chart, panelTitle(panel.title, panelHasData(panel)));
    QValueAxis* xAxis = makeValueAxis(panel.xLabel);
    QValueAxis* yAxis = makeValueAxis(panel.yLabel);
    chart->addAxis(xAxis, Qt::AlignBottom);
    chart->addAxis(yAxis, Qt::AlignLeft);

    DataRange xr;
    DataRange yr;
    std::vector<QLineSeries*> means;
    // Bands go in first so that every mean line is drawn over every band.
    for (std::size_t s = 0; s < panel.series.size(); ++s) {
        const CurveSeries& cs = panel.series[s];
        const QColor colour = seriesColour(cs.colour, s);
        for (std::size_t i = 0; i < cs.x.size(); ++i) {
            xr.add(cs.x[i]);
            yr.add(cs.mean[i]);
            if (!cs.sd.empty() && std::isfinite(cs.mean[i]) && std::isfinite(cs.sd[i])) {
                yr.add(cs.mean[i] - cs.sd[i]);
                yr.add(cs.mean[i] + cs.sd[i]);
            }
        }
        if (cs.sd.empty()) continue;
        const auto bandRuns = runs(cs.x.size(), [&](std::size_t i) {
            return std::isfinite(cs.mean[i]) && std::isfinite(cs.sd[i]);
        });
        for (const auto& [first, last] : bandRuns) {
            auto* band = new QAreaSeries;
            auto* upper = new QLineSeries(band);
            auto* lower = new QLineSeries(band);
            for (std::size_t i = first; i < last; ++i) {
                upper->append(cs.x[i], cs.mean[i] + cs.sd[i]);
                lower->append(cs.x[i], cs.mean[i] - cs.sd[i]);
            }
            band->setUpperSeries(upper);
            band->setLowerSeries(lower);
            band->setObjectName(QStringLiteral("band:%1").arg(s));
            QColor fill = colour;
            fill.setAlphaF(static_cast<float>(kBandOpacity));
            band->setBrush(fill);
            band->setPen(Qt::NoPen);
            attachToAxes(*chart, band, xAxis, yAxis);
            hideFromLegend(*chart, band);
        }
    }
    for (std::size_t s = 0; s < panel.series.size(); ++s) {
        const CurveSeries& cs = panel.series[s];
        QPen pen(seriesColour(cs.colour, s), kMeanLineWidth);
        pen.setCapStyle(Qt::RoundCap);
        pen.setJoinStyle(Qt::RoundJoin);
        auto lineRuns = runs(cs.x.size(), [&](std::size_t i) { return std::isfinite(cs.mean[i]); });
        if (lineRuns.empty())
            lineRuns.emplace_back(0, 0);  // An empty line keeps the group in the legend.
        bool first = true;
        for (const auto& [begin, end] : lineRuns) {
            auto* line = new QLineSeries;
            for (std::size_t i = begin; i < end; ++i) line->append(cs.x[i], cs.mean[i]);
            line->setName(toQString(cs.name));
            line->setObjectName(QStringLiteral("mean:%1").arg(s));
            line->setPen(pen);
            // A run of one point would be an invisible zero-length line.
            line->setPointsVisible(end - begin == 1);
            attachToAxes(*chart, line, xAxis, yAxis);
            if (!first) hideFromLegend(*chart, line);
            first = false;
        }
    }
    setNiceRange(*xAxis, xr.empty() ? 0.0 : xr.lo, xr.empty() ? 1.0 : xr.hi);
    setNiceRange(*yAxis, yr.empty() ? 0.0 : yr.lo, yr.empty() ? 1.0 : yr.hi);
    return chart;
}

}  // namespace prosodb::charts
