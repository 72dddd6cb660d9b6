// tests/charts/bar_chart_test.cpp: grouped bars, and error bars at mean ± sd over the right bar.
#include "app/charts/bar_chart.h"

#include <QBarCategoryAxis>
#include <QBarSeries>
#include <QBarSet>
#include <QLegend>
#include <QLegendMarker>
#include <QLineSeries>
#include <QValueAxis>
#include <limits>

#include <gtest/gtest.h>

#include "app/charts/chart_style.h"
#include "schema/error.h"
#include "tests/charts/chart_render.h"

namespace prosodb {
namespace {

class BarChartTest : public ::testing::Test {
protected:
    void SetUp() override { testing::ensureChartsApp(); }
};

QBarSeries* barsOf(QChart* chart) {
    for (QAbstractSeries* s : chart->series())
        if (auto* bars = qobject_cast<QBarSeries*>(s)) return bars;
    return nullptr;
}

TEST_F(BarChartTest, OneBarSetPerGroupWithItsMeans) {
    auto chart = charts::buildBarChart(testing::durationPanel());
    QBarSeries* bars = barsOf(chart.get());
    ASSERT_NE(bars, nullptr);
    ASSERT_EQ(bars->count(), 2);
    EXPECT_EQ(bars->barSets()[0]->label(), "AH0 (n = 12)");
    EXPECT_DOUBLE_EQ(bars->barSets()[1]->at(1), 240.0);
    auto* x = qobject_cast<QBarCategoryAxis*>(chart->axes(Qt::Horizontal).value(0));
    ASSERT_NE(x, nullptr);
    EXPECT_EQ(x->categories(), (QStringList{"vowel", "syllable"}));
}

TEST_F(BarChartTest, ErrorBarRunsFromMeanMinusSdToMeanPlusSdAtTheBarCentre) {
    auto chart = charts::buildBarChart(testing::durationPanel());
    auto* bar = qobject_cast<QLineSeries*>(testing::seriesNamed(chart.get(), "errorbar:1:0"));
    ASSERT_NE(bar, nullptr);
    double lo = 1e9;
    double hi = -1e9;
    for (const QPointF& p : bar->points()) {
        lo = std::min(lo, p.y());
        hi = std::max(hi, p.y());
    }
    // Group AH1, vowel: 95 ± 14 ms.
    EXPECT_DOUBLE_EQ(lo, 81.0);
    EXPECT_DOUBLE_EQ(hi, 109.0);
    // The stem (the third and fourth points) stands at the centre of the group's bar.
    EXPECT_DOUBLE_EQ(bar->at(2).x(), charts::barCentre(0, 1, 2));
    EXPECT_DOUBLE_EQ(bar->at(3).x(), charts::barCentre(0, 1, 2));
}

TEST_F(BarChartTest, ErrorBarsStayOutOfTheLegend) {
    const testing::RenderedPanel r = testing::renderPanel(testing::durationPanel());
    QStringList names;
    for (QLegendMarker* m : r.chart()->legend()->markers())
        if (m->isVisible()) names << m->label();
    EXPECT_EQ(names, (QStringList{"AH0 (n = 12)", "AH1 (n = 9)"}));
}

TEST_F(BarChartTest, LegendSquaresHaveTheGroupsColours) {
    auto chart = charts::buildBarChart(testing::durationPanel());
    const QList<QLegendMarker*> markers = chart->legend()->markers(barsOf(chart.get()));
    ASSERT_EQ(markers.size(), 2);
    EXPECT_EQ(markers[0]->brush().color(), charts::seriesColour({}, 0));
    EXPECT_EQ(markers[1]->brush().color(), charts::seriesColour({}, 1));
    EXPECT_EQ(markers[0]->brush().style(), Qt::SolidPattern);
    EXPECT_EQ(markers[1]->brush().style(), Qt::SolidPattern);
    // The series' own shape for bars is drawn as an empty square in Qt 6.4.
    EXPECT_EQ(markers[0]->shape(), QLegend::MarkerShapeRectangle);
}

TEST_F(BarChartTest, BarCentresSplitTheClusterEvenly) {
    EXPECT_DOUBLE_EQ(charts::barCentre(0, 0, 1, 0.8), 0.0);
    EXPECT_DOUBLE_EQ(charts::barCentre(2, 0, 2, 0.8), 1.8);
    EXPECT_DOUBLE_EQ(charts::barCentre(2, 1, 2, 0.8), 2.2);
}

TEST_F(BarChartTest, ErrorBarsAreDrawnAtTheHeightsOfMeanPlusAndMinusSdOverTheirBar) {
    const testing::RenderedPanel r = testing::renderPanel(testing::durationPanel());
    QBarSeries* bars = barsOf(r.chart());
    ASSERT_NE(bars, nullptr);
    const auto panel = testing::durationPanel();
    const QColor ink(0x11, 0x11, 0x11);
    for (int g = 0; g < 2; ++g) {
        const QColor fill = charts::seriesColour({}, static_cast<std::size_t>(g));
        for (int c = 0; c < 2; ++c) {
            SCOPED_TRACE(::testing::Message() << "group " << g << ", category " << c);
            const double mean = panel.groups[g].mean[c];
            const double sd = panel.groups[g].sd[c];
            const double centre = charts::barCentre(c, g, 2);
            // Beside the stem but inside the bar (a bar is 0.35 categories wide).
            const double side = centre + 0.12;
            const QPoint top = r.pixelOf(side, mean, bars);
            EXPECT_GT(
                testing::countPixels(r.image, fill, 30, QRect(top + QPoint(-1, 3), QSize(3, 3))), 0)
                << "bar below its mean";
            EXPECT_EQ(
                testing::countPixels(r.image, fill, 30, QRect(top + QPoint(-1, -6), QSize(3, 3))),
                0)
                << "no bar above its mean";
            // The stem: dark at mean + sd and mean − sd, nothing dark a little beyond either end.
            const QPoint upper = r.pixelOf(centre, mean + sd, bars);
            const QPoint lower = r.pixelOf(centre, mean - sd, bars);
            EXPECT_GT(
                testing::countPixels(r.image, ink, 60, QRect(upper - QPoint(1, 1), QSize(3, 3))), 0)
                << "upper end";
            EXPECT_GT(
                testing::countPixels(r.image, ink, 60, QRect(lower - QPoint(1, 1), QSize(3, 3))), 0)
                << "lower end";
            EXPECT_EQ(
                testing::countPixels(r.image, ink, 60, QRect(upper + QPoint(-1, -7), QSize(3, 3))),
                0)
                << "above the top";
            EXPECT_GT(lower.y() - upper.y(), 10);
        }
    }
}

TEST_F(BarChartTest, ValueAxisStartsAtZeroAndCoversTheHighestErrorBar) {
    auto chart = charts::buildBarChart(testing::durationPanel());
    auto* y = qobject_cast<QValueAxis*>(chart->axes(Qt::Vertical).value(0));
    ASSERT_NE(y, nullptr);
    EXPECT_EQ(y->titleText(), "duration (ms)");
    EXPECT_DOUBLE_EQ(y->min(), 0.0);
    EXPECT_GE(y->max(), 270.0);
}

TEST_F(BarChartTest, NaNMeanHasNoBarAndNoErrorBar) {
    auto panel = testing::durationPanel();
    panel.groups[0].mean[1] = std::numeric_limits<double>::quiet_NaN();
    auto chart = charts::buildBarChart(panel);
    EXPECT_EQ(testing::seriesNamed(chart.get(), "errorbar:0:1"), nullptr);
    EXPECT_NE(testing::seriesNamed(chart.get(), "errorbar:0:0"), nullptr);
    EXPECT_DOUBLE_EQ(barsOf(chart.get())->barSets()[0]->at(1), 0.0);
}

TEST_F(BarChartTest, NegativeMeansGetAnAxisBelowZero) {
    charts::BarPanel panel;
    panel.yLabel = "JAW_IN (mm)";
    panel.categories = {"midpoint"};
    panel.groups = {{"AH0", {-2.0}, {0.5}, {}, {}}};
    auto chart = charts::buildBarChart(panel);
    auto* y = qobject_cast<QValueAxis*>(chart->axes(Qt::Vertical).value(0));
    EXPECT_LE(y->min(), -2.5);
    EXPECT_GE(y->max(), 0.0);
}

TEST_F(BarChartTest, ShortCategoryLabelsStandUpright) {
    auto chart = charts::buildBarChart(testing::durationPanel());
    EXPECT_EQ(chart->axes(Qt::Horizontal).value(0)->labelsAngle(), 0);
}

TEST_F(BarChartTest, CategoryLabelsAreNeverCutShort) {
    auto chart = charts::buildBarChart(testing::durationPanel());
    EXPECT_FALSE(chart->axes(Qt::Horizontal).value(0)->truncateLabels());
}

charts::BarPanel panelWith(const std::vector<std::string>& categories) {
    charts::BarPanel panel;
    panel.yLabel = "value (mm)";
    panel.groups = {{"AH0", {}, {}, {}, {}}};
    for (const std::string& c : categories) {
        panel.categories.push_back(c);
        panel.groups[0].mean.push_back(0.5);
    }
    return panel;
}

TEST_F(BarChartTest, LongCategoryLabelsAreSlanted) {
    auto chart = charts::buildBarChart(panelWith(
        {"lip_aperture:peak", "jaw_opening:mid", "mouth_width:peak", "lip_protrusion:mid"}));
    EXPECT_EQ(chart->axes(Qt::Horizontal).value(0)->labelsAngle(), -40);
}

TEST_F(BarChartTest, ManyCategoryLabelsStandVertical) {
    std::vector<std::string> names;
    for (int i = 0; i < 19; ++i) names.push_back("param:P" + std::to_string(i) + ":mid");
    charts::BarPanel panel = panelWith(names);
    panel.title = "parameters at the midpoint";
    auto chart = charts::buildBarChart(panel);
    EXPECT_EQ(chart->axes(Qt::Horizontal).value(0)->labelsAngle(), -90);
    // No room for an axis title under vertical labels: the shared part joins the chart title.
    EXPECT_EQ(chart->axes(Qt::Horizontal).value(0)->titleText(), "");
    EXPECT_EQ(chart->title(), "parameters at the midpoint (param:*:mid)");
}

TEST_F(BarChartTest, SharedPartsOfMeasureNamesBecomeTheAxisTitle) {
    auto chart = charts::buildBarChart(panelWith({"param:OPEN_JAW:mid", "param:JAW_IN:mid"}));
    auto* x = qobject_cast<QBarCategoryAxis*>(chart->axes(Qt::Horizontal).value(0));
    ASSERT_NE(x, nullptr);
    EXPECT_EQ(x->categories(), (QStringList{"OPEN_JAW", "JAW_IN"}));
    EXPECT_EQ(x->titleText(), "param:*:mid");
}

TEST(CategoryLabelsTest, SharedPrefixIsCutAtAColon) {
    const auto l = charts::categoryLabels({"f0:mean", "f0:peak"});
    EXPECT_EQ(l.labels, (std::vector<std::string>{"mean", "peak"}));
    EXPECT_EQ(l.title, "f0");
}

TEST(CategoryLabelsTest, SharedSuffixIsCutAtAColon) {
    const auto l = charts::categoryLabels({"jaw_opening:peak", "lip_aperture:peak"});
    EXPECT_EQ(l.labels, (std::vector<std::string>{"jaw_opening", "lip_aperture"}));
    EXPECT_EQ(l.title, "*:peak");
}

TEST(CategoryLabelsTest, NamesSharingNothingOrOnlyPartOfAWordStayWhole) {
    EXPECT_EQ(charts::categoryLabels({"vowel", "syllable"}).labels,
              (std::vector<std::string>{"vowel", "syllable"}));
    const auto l = charts::categoryLabels({"param:A:mid", "param_b:mid"});
    EXPECT_EQ(l.labels, (std::vector<std::string>{"param:A", "param_b"}));
    EXPECT_EQ(l.title, "*:mid");
    EXPECT_EQ(charts::categoryLabels({"duration"}).title, "");
}

TEST(CategoryLabelsTest, NameThatWouldVanishKeepsEveryNameWhole) {
    const auto l = charts::categoryLabels({"f0:mean", "f0:mean"});
    EXPECT_EQ(l.labels, (std::vector<std::string>{"f0:mean", "f0:mean"}));
    EXPECT_EQ(l.title, "");
}

TEST_F(BarChartTest, InvalidPanelIsRefused) {
    auto panel = testing::durationPanel();
    panel.groups[1].sd = {1.0};
    EXPECT_THROW(charts::buildBarChart(panel), schema::Error);
}

TEST_F(BarChartTest, NothingFlaggedAddsNoFlagSeries) {
    auto chart = charts::buildBarChart(testing::durationPanel());
    for (QAbstractSeries* s : chart->series()) EXPECT_NE(s->objectName(), "flags");
}

TEST_F(BarChartTest, FlagsOfTheWrongLengthAreRefused) {
    charts::BarPanel panel = testing::durationPanel();
    panel.groups[0].flagged = {true};
    EXPECT_THROW(charts::buildBarChart(panel), schema::Error);
}

}  // namespace
}  // namespace prosodb
