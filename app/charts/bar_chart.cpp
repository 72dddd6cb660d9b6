// app/charts/bar_chart.cpp: grouped bars and their error bars.
#include "app/charts/bar_chart.h"

#include <QBarCategoryAxis>
#include <QBarLegendMarker>
#include <QBarSeries>
#include <QBarSet>
#include <QLegend>
#include <QLegendMarker>
#include <QLineSeries>
#include <QPen>
#include <QValueAxis>

#include <algorithm>
#include <cmath>

#include "app/charts/chart_style.h"

namespace prosodb::charts {

namespace {

const QColor kErrorBarInk(0x11, 0x11, 0x11);
// More letters than this in all category labels together and the labels are slanted.
constexpr std::size_t kUpright = 40;
// Cap length as a fraction of one bar's width.
constexpr double kCapFraction = 0.4;

}  // namespace

double barCentre(int category, int group, int groups, double clusterWidth) {
    const double barWidth = clusterWidth / groups;
    return category - clusterWidth / 2.0 + (group + 0.5) * barWidth;
}

std::unique_ptr<QChart> buildBarChart(const BarPanel& panel) {
    ComparisonFigure check;
    check.panels.emplace_back(panel);
    validateFigure(check);

    auto chart = std::make_unique<QChart>();
    applyChartStyle(*chart, panelTitle(panel.title, panelHasData(panel)));
    auto* xAxis = new QBarCategoryAxis;
    for (const std::string& c : panel.categories) xAxis->append(toQString(c));
    xAxis->setLabelsFont(chartFont(kAxisTitlePoints));
    xAxis->setLabelsColor(QColor(0x22, 0x22, 0x22));
    xAxis->setLinePen(QPen(QColor(0x22, 0x22, 0x22), 1.0));
    xAxis->setGridLineVisible(false);
    // Measure names ("param:OPEN_JAW:mid") side by side would be cut short: slant crowded ones.
    std::size_t letters = 0;
    for (const std::string& c : panel.categories) letters += c.size();
    if (letters > kUpright) xAxis->setLabelsAngle(-40);
    QValueAxis* yAxis = makeValueAxis(panel.yLabel);
    chart->addAxis(xAxis, Qt::AlignBottom);
    chart->addAxis(yAxis, Qt::AlignLeft);

    auto* bars = new QBarSeries;
    bars->setBarWidth(kBarClusterWidth);
    double lo = 0.0;
    double hi = 0.0;
    const int groups = static_cast<int>(panel.groups.size());
    for (int g = 0; g < groups; ++g) {
        const BarGroup& group = panel.groups[static_cast<std::size_t>(g)];
        auto* set = new QBarSet(toQString(group.name));
        const QColor colour = seriesColour(group.colour, static_cast<std::size_t>(g));
        // A whole brush and pen: setColor alone keeps the set's default brush style, which the
        // legend draws as an empty square.
        set->setBrush(QBrush(colour, Qt::SolidPattern));
        set->setPen(QPen(colour.darker(140), 0.8));
        for (std::size_t c = 0; c < panel.categories.size(); ++c) {
            const double mean = group.mean[c];
            set->append(std::isfinite(mean) ? mean : 0.0);
            if (!std::isfinite(mean)) continue;
            const double sd = group.sd.empty() ? std::nan("") : group.sd[c];
            lo = std::min(lo, std::isfinite(sd) ? mean - sd : mean);
            hi = std::max(hi, std::isfinite(sd) ? mean + sd : mean);
        }
        bars->append(set);
    }
    chart->addSeries(bars);
    bars->attachAxis(xAxis);
    bars->attachAxis(yAxis);
    // The legend's squares take the theme's colours unless told the groups' own.
    for (QLegendMarker* marker : chart->legend()->markers(bars)) {
        const QBarSet* set = static_cast<QBarLegendMarker*>(marker)->barset();
        marker->setShape(QLegend::MarkerShapeRectangle);
        marker->setBrush(QBrush(set->brush().color(), Qt::SolidPattern));
        marker->setPen(set->pen());
    }

    QPen pen(kErrorBarInk, kErrorBarWidth);
    pen.setCapStyle(Qt::FlatCap);
    const double cap = kCapFraction * kBarClusterWidth / groups / 2.0;
    for (int g = 0; g < groups; ++g) {
        const BarGroup& group = panel.groups[static_cast<std::size_t>(g)];
        if (group.sd.empty()) continue;
        for (std::size_t c = 0; c < panel.categories.size(); ++c) {
            const double mean = group.mean[c];
            const double sd = group.sd[c];
            if (!std::isfinite(mean) || !std::isfinite(sd)) continue;
            const double x = barCentre(static_cast<int>(c), g, groups);
            // One polyline draws the I: top cap, down the stem, bottom cap.
            auto* bar = new QLineSeries;
            bar->setObjectName(QStringLiteral("errorbar:%1:%2").arg(g).arg(c));
            bar->append(x - cap, mean + sd);
            bar->append(x + cap, mean + sd);
            bar->append(x, mean + sd);
            bar->append(x, mean - sd);
            bar->append(x - cap, mean - sd);
            bar->append(x + cap, mean - sd);
            bar->setPen(pen);
            chart->addSeries(bar);
            bar->attachAxis(xAxis);
            bar->attachAxis(yAxis);
            for (QLegendMarker* marker : chart->legend()->markers(bar)) marker->setVisible(false);
        }
    }
    setNiceRange(*yAxis, lo, hi);
    return chart;
}

}  // namespace prosodb::charts
