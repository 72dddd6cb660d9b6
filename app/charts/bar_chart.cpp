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
#include <QScatterSeries>
#include <QValueAxis>
#include <algorithm>
#include <cmath>

#include "app/charts/chart_style.h"

namespace prosodb::charts {

namespace {

const QColor kErrorBarInk(0x11, 0x11, 0x11);
// Category labels stand upright while the longest times their number is at most this many
// letters (about what fits under a 4 inch panel at 9 pt).
constexpr std::size_t kUpright = 36;
// More categories than this and their labels stand vertical, a point smaller.
constexpr std::size_t kManyCategories = 8;
// Cap length as a fraction of one bar's width.
constexpr double kCapFraction = 0.4;
// Flag markers: size in logical pixels, and how far above zero, as a fraction of the y axis.
constexpr double kFlagSize = 7.0;
constexpr double kFlagLift = 0.03;

// One scatter series "flags" of triangles just above the foot of every flagged bar, in the legend
// as the panel's flagLabel.
void addFlags(QChart& chart, const BarPanel& panel, QAbstractAxis& xAxis, QValueAxis& yAxis) {
    auto* flags = new QScatterSeries;
    flags->setObjectName(QStringLiteral("flags"));
    flags->setName(toQString(panel.flagLabel.empty() ? "flagged" : panel.flagLabel));
    flags->setMarkerShape(QScatterSeries::MarkerShapeTriangle);
    flags->setMarkerSize(kFlagSize);
    flags->setColor(kErrorBarInk);
    flags->setBorderColor(kErrorBarInk);
    // Above zero by a fraction of the axis, so that the axis line does not cut the marker.
    const double y = std::max(0.0, yAxis.min()) + kFlagLift * (yAxis.max() - yAxis.min());
    const int groups = static_cast<int>(panel.groups.size());
    for (int g = 0; g < groups; ++g) {
        const BarGroup& group = panel.groups[static_cast<std::size_t>(g)];
        for (std::size_t c = 0; c < group.flagged.size(); ++c) {
            if (group.flagged[c]) flags->append(barCentre(static_cast<int>(c), g, groups), y);
        }
    }
    if (flags->count() == 0) {
        delete flags;
        return;
    }
    chart.addSeries(flags);
    flags->attachAxis(&xAxis);
    flags->attachAxis(&yAxis);
}

}  // namespace

CategoryLabels categoryLabels(const std::vector<std::string>& categories) {
    CategoryLabels out{categories, {}};
    if (categories.size() < 2) return out;
    // The longest prefix ending in ':' and suffix starting with ':' that every name shares.
    std::string prefix = categories.front().substr(0, categories.front().rfind(':') + 1);
    std::string suffix;
    if (const std::size_t colon = categories.front().find(':'); colon != std::string::npos)
        suffix = categories.front().substr(categories.front().rfind(':'));
    for (const std::string& c : categories) {
        while (!prefix.empty() && c.rfind(prefix, 0) != 0) {
            const std::size_t cut = prefix.rfind(':', prefix.size() - 2);
            prefix = cut == std::string::npos ? std::string() : prefix.substr(0, cut + 1);
        }
        while (!suffix.empty() &&
               (c.size() < suffix.size() ||
                c.compare(c.size() - suffix.size(), suffix.size(), suffix) != 0)) {
            const std::size_t cut = suffix.find(':', 1);
            suffix = cut == std::string::npos ? std::string() : suffix.substr(cut);
        }
    }
    std::vector<std::string> stripped;
    for (const std::string& c : categories) {
        if (c.size() <= prefix.size() + suffix.size())
            return out;  // A name would vanish: keep them whole.
        stripped.push_back(c.substr(prefix.size(), c.size() - prefix.size() - suffix.size()));
    }
    if (prefix.empty() && suffix.empty()) return out;
    out.labels = std::move(stripped);
    out.title = prefix.empty()   ? "*" + suffix
                : suffix.empty() ? prefix.substr(0, prefix.size() - 1)
                                 : prefix + "*" + suffix;
    return out;
}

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
    const CategoryLabels labels = categoryLabels(panel.categories);
    for (const std::string& c : labels.labels) xAxis->append(toQString(c));
    xAxis->setTitleText(toQString(labels.title));
    xAxis->setTitleFont(chartFont(kAxisTitlePoints));
    xAxis->setTitleBrush(QColor(0x22, 0x22, 0x22));
    xAxis->setLabelsFont(
        chartFont(panel.categories.size() > kManyCategories ? kLabelPoints : kAxisTitlePoints));
    xAxis->setLabelsColor(QColor(0x22, 0x22, 0x22));
    xAxis->setLinePen(QPen(QColor(0x22, 0x22, 0x22), 1.0));
    xAxis->setGridLineVisible(false);
    // Qt cuts labels it finds too wide ("intensity:…") even where they fit: draw them whole, and
    // turn them when the longest, once per category, would crowd the axis.
    xAxis->setTruncateLabels(false);
    std::size_t longest = 0;
    for (const std::string& c : labels.labels) longest = std::max(longest, c.size());
    if (panel.categories.size() > kManyCategories) {
        // Qt does not leave room under vertical labels for an axis title: the shared part of
        // the names goes to the chart title instead.
        xAxis->setLabelsAngle(-90);
        xAxis->setTitleText({});
        if (!labels.title.empty())
            chart->setTitle(chart->title().isEmpty() ? toQString(labels.title)
                                                     : chart->title() + QStringLiteral(" (") +
                                                           toQString(labels.title) + ")");
    } else if (longest * panel.categories.size() > kUpright) {
        xAxis->setLabelsAngle(-40);
    }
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
    addFlags(*chart, panel, *xAxis, *yAxis);
    return chart;
}

}  // namespace prosodb::charts
