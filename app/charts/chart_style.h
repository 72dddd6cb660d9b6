// app/charts/chart_style.h: the look every prosodb chart shares (white, no shadows, fonts in
// points, thin grey grid, palette colours), so a plot on screen and in a paper look alike.
#pragma once

#include <QColor>
#include <QFont>
#include <QString>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <string>

#include "app/charts/figure.h"

QT_BEGIN_NAMESPACE
class QAbstractSeries;
class QChart;
class QValueAxis;
QT_END_NAMESPACE

namespace prosodb::charts {

// Font sizes in points: at the 96 dpi a chart is laid out in, and scaled with the figure.
inline constexpr double kTitlePoints = 10.0;
inline constexpr double kAxisTitlePoints = 9.0;
inline constexpr double kLabelPoints = 8.0;
inline constexpr double kLegendPoints = 8.0;

// Widths in logical pixels (1/96 inch).
inline constexpr double kMeanLineWidth = 2.0;
inline constexpr double kErrorBarWidth = 1.2;
// Opacity of the ± sd bands, 0–1: low enough that two overlapping bands stay readable.
inline constexpr double kBandOpacity = 0.22;

// The colour of series or group `index` of a panel: its own colour when given, else the palette's.
QColor seriesColour(const std::optional<Rgb>& own, std::size_t index);

QString toQString(const std::string& utf8);

// A font of the application's family at `points`.
QFont chartFont(double points, bool bold = false);

// The title a panel is drawn with: `title`, marked "(no data)" when the panel has none.
std::string panelTitle(const std::string& title, bool hasData);

// Gives `chart` the shared look and `title` (none when empty), with its legend on top.
void applyChartStyle(QChart& chart, const std::string& title);

// A value axis in the shared look, titled `title`.
QValueAxis* makeValueAxis(const std::string& title);

// Sets `axis` to a range with round tick values covering [lo, hi] (widened when lo == hi) and
// labels with as many decimals as the tick interval needs.
void setNiceRange(QValueAxis& axis, double lo, double hi);

// The extent of a panel's finite values, for setNiceRange; empty until a value is added.
struct DataRange {
    double lo = std::numeric_limits<double>::infinity();
    double hi = -std::numeric_limits<double>::infinity();
    void add(double v) {
        if (!std::isfinite(v)) return;
        lo = std::min(lo, v);
        hi = std::max(hi, v);
    }
    bool empty() const { return lo > hi; }
};

// Adds `series` to the chart on the two axes (already added to the chart).
void attachToAxes(QChart& chart, QAbstractSeries* series, QValueAxis* x, QValueAxis* y);
// Leaves the series out of the legend (bands, extra lines of one group).
void hideFromLegend(QChart& chart, QAbstractSeries* series);

}  // namespace prosodb::charts
