// tests/charts/curve_chart_test.cpp: mean lines over ± sd bands, their axes and their legend.
#include "app/charts/curve_chart.h"

#include <QAreaSeries>
#include <QLegend>
#include <QLegendMarker>
#include <QLineSeries>
#include <QValueAxis>
#include <limits>

#include <gtest/gtest.h>

#include "app/charts/chart_style.h"
#include "app/charts/palette.h"
#include "schema/error.h"
#include "tests/charts/chart_render.h"

namespace prosodb {
namespace {

class CurveChartTest : public ::testing::Test {
protected:
    void SetUp() override { testing::ensureChartsApp(); }
};

QStringList visibleLegend(QChart& chart) {
    QStringList names;
    for (QLegendMarker* m : chart.legend()->markers())
        if (m->isVisible()) names << m->label();
    return names;
}

int countNamed(QChart& chart, const QString& name) {
    int n = 0;
    for (QAbstractSeries* s : chart.series()) n += s->objectName() == name;
    return n;
}

TEST_F(CurveChartTest, EachGroupHasOneBandAndOneMeanLine) {
    auto chart = charts::buildCurveChart(testing::f0Panel());
    EXPECT_EQ(countNamed(*chart, "band:0"), 1);
    EXPECT_EQ(countNamed(*chart, "band:1"), 1);
    EXPECT_EQ(countNamed(*chart, "mean:0"), 1);
    EXPECT_EQ(countNamed(*chart, "mean:1"), 1);
    EXPECT_EQ(chart->series().size(), 4);
}

TEST_F(CurveChartTest, BandSpansMeanMinusSdToMeanPlusSd) {
    auto chart = charts::buildCurveChart(testing::f0Panel());
    auto* band = qobject_cast<QAreaSeries*>(testing::seriesNamed(chart.get(), "band:1"));
    ASSERT_NE(band, nullptr);
    ASSERT_EQ(band->upperSeries()->count(), 21);
    ASSERT_EQ(band->lowerSeries()->count(), 21);
    // Group B at 50 %: mean 140 Hz, sd 10 Hz.
    EXPECT_DOUBLE_EQ(band->upperSeries()->at(10).y(), 150.0);
    EXPECT_DOUBLE_EQ(band->lowerSeries()->at(10).y(), 130.0);
    EXPECT_DOUBLE_EQ(band->upperSeries()->at(10).x(), 50.0);
}

TEST_F(CurveChartTest, LegendListsEveryGroupOnceByName) {
    const testing::RenderedPanel r = testing::renderPanel(testing::f0Panel());
    EXPECT_EQ(visibleLegend(*r.chart()), (QStringList{"AH0 (n = 12)", "AH1 (n = 9)"}));
}

TEST_F(CurveChartTest, NaNMeanBreaksTheLineButNotTheLegend) {
    auto panel = testing::f0Panel();
    panel.series[0].mean[8] = std::numeric_limits<double>::quiet_NaN();
    const testing::RenderedPanel r = testing::renderPanel(panel);
    QChart* chart = r.chart();
    EXPECT_EQ(countNamed(*chart, "mean:0"), 2);
    EXPECT_EQ(countNamed(*chart, "band:0"), 2);
    EXPECT_EQ(visibleLegend(*chart), (QStringList{"AH0 (n = 12)", "AH1 (n = 9)"}));
    int points = 0;
    for (QAbstractSeries* s : chart->series())
        if (s->objectName() == "mean:0") points += static_cast<QLineSeries*>(s)->count();
    EXPECT_EQ(points, 20);
}

TEST_F(CurveChartTest, SeriesWithoutSdHasNoBand) {
    auto panel = testing::f0Panel();
    panel.series[1].sd.clear();
    auto chart = charts::buildCurveChart(panel);
    EXPECT_EQ(countNamed(*chart, "band:1"), 0);
    EXPECT_EQ(countNamed(*chart, "mean:1"), 1);
}

TEST_F(CurveChartTest, AxesAreTitledWithUnitsAndCoverEveryBand) {
    auto chart = charts::buildCurveChart(testing::f0Panel());
    auto* x = qobject_cast<QValueAxis*>(chart->axes(Qt::Horizontal).value(0));
    auto* y = qobject_cast<QValueAxis*>(chart->axes(Qt::Vertical).value(0));
    ASSERT_NE(x, nullptr);
    ASSERT_NE(y, nullptr);
    EXPECT_EQ(x->titleText(), "normalised time (%)");
    EXPECT_EQ(y->titleText(), "F0 (Hz)");
    EXPECT_LE(x->min(), 0.0);
    EXPECT_GE(x->max(), 100.0);
    // Lowest: B's 100 − 10 Hz at 0 %; highest: B's 180 + 10 Hz at 100 %.
    EXPECT_LE(y->min(), 90.0);
    EXPECT_GE(y->max(), 190.0);
    EXPECT_GT(y->min(), 50.0);
    EXPECT_LT(y->max(), 250.0);
}

TEST_F(CurveChartTest, SeriesUsesItsOwnColourWhenGiven) {
    auto panel = testing::f0Panel();
    panel.series[0].colour = charts::Rgb{10, 200, 30};
    auto chart = charts::buildCurveChart(panel);
    auto* mean0 = qobject_cast<QLineSeries*>(testing::seriesNamed(chart.get(), "mean:0"));
    auto* mean1 = qobject_cast<QLineSeries*>(testing::seriesNamed(chart.get(), "mean:1"));
    ASSERT_NE(mean0, nullptr);
    ASSERT_NE(mean1, nullptr);
    EXPECT_EQ(mean0->pen().color(), QColor(10, 200, 30));
    const charts::Rgb second = charts::paletteColour(1);
    EXPECT_EQ(mean1->pen().color(), QColor(second.r, second.g, second.b));
}

TEST_F(CurveChartTest, MeanLinesAndBandsAreDrawnWhereTheirValuesMap) {
    const testing::RenderedPanel r = testing::renderPanel(testing::f0Panel());
    QAbstractSeries* mean0 = testing::seriesNamed(r.chart(), "mean:0");
    const QColor a = charts::seriesColour({}, 0);
    const QColor b = charts::seriesColour({}, 1);
    // At 50 %: A's mean 120 Hz, B's 140 Hz; A's band 114–126 Hz, B's 130–150 Hz.
    const QPoint onA = r.pixelOf(50.0, 120.0, mean0);
    const QPoint onB = r.pixelOf(50.0, 140.0, mean0);
    EXPECT_GT(testing::countPixels(r.image, a, 40, QRect(onA - QPoint(2, 2), QSize(5, 5))), 0);
    EXPECT_GT(testing::countPixels(r.image, b, 40, QRect(onB - QPoint(2, 2), QSize(5, 5))), 0);
    const QColor bandA = testing::overWhite(a, charts::kBandOpacity);
    const QPoint inBandA = r.pixelOf(50.0, 123.5, mean0);
    EXPECT_GT(testing::countPixels(r.image, bandA, 8, QRect(inBandA - QPoint(1, 1), QSize(3, 3))),
              0);
    // Above both bands the plot is white (or a grey grid line).
    const QColor above = r.image.pixelColor(r.pixelOf(50.0, 170.0, mean0) + QPoint(3, 0));
    EXPECT_EQ(above.red(), above.blue()) << above.name().toStdString();
}

TEST_F(CurveChartTest, PanelWithoutDataIsDrawnTitledNoData) {
    auto panel = testing::f0Panel();
    for (auto& s : panel.series)
        for (double& m : s.mean) m = std::numeric_limits<double>::quiet_NaN();
    const testing::RenderedPanel r = testing::renderPanel(panel);
    EXPECT_EQ(r.chart()->title(), "F0 (no data)");
    EXPECT_EQ(visibleLegend(*r.chart()), (QStringList{"AH0 (n = 12)", "AH1 (n = 9)"}));
}

TEST_F(CurveChartTest, InvalidPanelIsRefused) {
    auto panel = testing::f0Panel();
    panel.series[0].x.pop_back();
    EXPECT_THROW(charts::buildCurveChart(panel), schema::Error);
}

}  // namespace
}  // namespace prosodb
