// app/charts/chart_style.cpp: the shared chart look.
#include "app/charts/chart_style.h"

#include <QAbstractSeries>
#include <QChart>
#include <QLegend>
#include <QLegendMarker>
#include <QPen>
#include <QValueAxis>
#include <algorithm>
#include <cmath>

#include "app/charts/palette.h"

namespace prosodb::charts {

namespace {

const QColor kInk(0x22, 0x22, 0x22);
const QColor kGrid(0xDD, 0xDD, 0xDD);

}  // namespace

QColor seriesColour(const std::optional<Rgb>& own, std::size_t index) {
    const Rgb c = own ? *own : paletteColour(index);
    return QColor(c.r, c.g, c.b);
}

QString toQString(const std::string& utf8) {
    return QString::fromUtf8(utf8.data(), static_cast<qsizetype>(utf8.size()));
}

QFont chartFont(double points, bool bold) {
    // The generic family, which fontconfig resolves on screen and which an SVG viewer
    // understands (a family name such as "Sans Serif" falls back to a serif face in browsers).
    QFont font(QStringLiteral("sans-serif"));
    font.setStyleHint(QFont::SansSerif);
    font.setPointSizeF(points);
    font.setBold(bold);
    return font;
}

std::string panelTitle(const std::string& title, bool hasData) {
    if (hasData) return title;
    return title.empty() ? std::string("no data") : title + " (no data)";
}

void applyChartStyle(QChart& chart, const std::string& title) {
    chart.setTheme(QChart::ChartThemeLight);
    chart.setAnimationOptions(QChart::NoAnimation);
    chart.setBackgroundRoundness(0);
    chart.setDropShadowEnabled(false);
    chart.setBackgroundBrush(Qt::white);
    chart.setBackgroundPen(Qt::NoPen);
    chart.setPlotAreaBackgroundVisible(false);
    chart.setMargins(QMargins(6, 4, 10, 4));
    chart.setTitleFont(chartFont(kTitlePoints, true));
    chart.setTitleBrush(kInk);
    chart.setTitle(toQString(title));
    QLegend* legend = chart.legend();
    legend->setVisible(true);
    legend->setAlignment(Qt::AlignTop);
    legend->setFont(chartFont(kLegendPoints));
    legend->setLabelColor(kInk);
    legend->setMarkerShape(QLegend::MarkerShapeFromSeries);
    legend->setBackgroundVisible(false);
}

QValueAxis* makeValueAxis(const std::string& title) {
    auto* axis = new QValueAxis;
    axis->setTitleText(toQString(title));
    axis->setTitleFont(chartFont(kAxisTitlePoints));
    axis->setTitleBrush(kInk);
    axis->setLabelsFont(chartFont(kLabelPoints));
    axis->setLabelsColor(kInk);
    axis->setLinePen(QPen(kInk, 1.0));
    axis->setGridLinePen(QPen(kGrid, 0.6));
    axis->setMinorGridLineVisible(false);
    axis->setShadesVisible(false);
    return axis;
}

void setNiceRange(QValueAxis& axis, double lo, double hi) {
    if (!(lo < hi)) {
        const double pad = lo == 0.0 ? 1.0 : std::abs(lo) * 0.1;
        lo -= pad;
        hi += pad;
    }
    axis.setRange(lo, hi);
    axis.setTickCount(6);
    axis.applyNiceNumbers();
    const int ticks = std::max(2, axis.tickCount());
    const double interval = (axis.max() - axis.min()) / (ticks - 1);
    // The fewest decimals that write every tick exactly (an interval of 0.25 needs two).
    int decimals = 0;
    while (decimals < 6) {
        const double scaled = interval * std::pow(10.0, decimals);
        if (std::abs(scaled - std::round(scaled)) < 1e-6 * std::max(1.0, scaled)) break;
        ++decimals;
    }
    axis.setLabelFormat(QStringLiteral("%.%1f").arg(decimals));
}

void attachToAxes(QChart& chart, QAbstractSeries* series, QValueAxis* x, QValueAxis* y) {
    chart.addSeries(series);
    series->attachAxis(x);
    series->attachAxis(y);
}

void hideFromLegend(QChart& chart, QAbstractSeries* series) {
    for (QLegendMarker* marker : chart.legend()->markers(series)) marker->setVisible(false);
}

}  // namespace prosodb::charts
