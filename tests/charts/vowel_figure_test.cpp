// tests/charts/vowel_figure_test.cpp: the vowel chart: reversed F2 and F1 axes, a 2-sd ellipse,
// points and a labelled centre per group, and the file it is written to.
#include "app/charts/vowel_figure.h"

#include <QFile>
#include <QImage>
#include <QLegend>
#include <QLineSeries>
#include <QScatterSeries>
#include <QValueAxis>
#include <cmath>

#include <gtest/gtest.h>

#include "app/charts/palette.h"
#include "app/charts/plot_file.h"
#include "app/charts/scatter_chart.h"
#include "schema/error.h"
#include "tests/charts/chart_render.h"
#include "tests/support/temp_dir.h"

namespace prosodb {
namespace {

// Two groups: "i" of three tokens around (F2 2300, F1 300), "a" of two around (1300, 750).
analysis::VowelSpace twoVowels() {
    analysis::VowelSpace s;
    s.unit = "Hz";
    s.tokens = {{0, "i", 290, 2250},
                {1, "i", 300, 2300},
                {2, "i", 310, 2350},
                {3, "a", 700, 1250},
                {4, "a", 800, 1350}};
    s.groups = analysis::groupStatistics(s.tokens);
    return s;
}

class VowelFigureTest : public ::testing::Test {
protected:
    void SetUp() override { testing::ensureChartsApp(); }
};

TEST_F(VowelFigureTest, OnePanelWithReversedAxesAndAGroupPerVowel) {
    const auto figure = charts::vowelFigure(twoVowels());
    ASSERT_EQ(figure.panels.size(), 1u);
    const auto& panel = std::get<charts::ScatterPanel>(figure.panels[0]);
    EXPECT_TRUE(panel.reverseX);
    EXPECT_TRUE(panel.reverseY);
    EXPECT_EQ(panel.xLabel, "F2 (Hz)");
    EXPECT_EQ(panel.yLabel, "F1 (Hz)");
    ASSERT_EQ(panel.groups.size(), 2u);
    EXPECT_EQ(panel.groups[0].name, "a (n = 2)");
    EXPECT_EQ(panel.groups[1].x.size(), 3u);
    EXPECT_DOUBLE_EQ(panel.groups[1].centreX, 2300);
    EXPECT_DOUBLE_EQ(panel.groups[1].centreY, 300);
    ASSERT_EQ(panel.groups[1].outlines.size(), 1u);
    EXPECT_NE(figure.caption.find("normalisation: none"), std::string::npos);
}

TEST_F(VowelFigureTest, TheEllipseOutlineLiesAtTwoSdFromTheMean) {
    // i: sd 50 in F2 and 10 in F1, perfectly correlated.
    const auto figure = charts::vowelFigure(twoVowels());
    const auto& i = std::get<charts::ScatterPanel>(figure.panels[0]).groups[1];
    const auto group = twoVowels().groups[1];
    const auto e = analysis::sdEllipse(group);
    double farthest = 0;
    for (std::size_t k = 0; k < i.outlines[0].x.size(); ++k)
        farthest =
            std::max(farthest, std::hypot(i.outlines[0].x[k] - 2300, i.outlines[0].y[k] - 300));
    EXPECT_NEAR(farthest, 2 * std::hypot(50.0, 10.0), 1e-6);
    EXPECT_NEAR(e.semiAxis2, 0.0, 1e-6);
}

TEST_F(VowelFigureTest, ConfidenceEllipsesAreDashedAndPointsCanBeLeftOut) {
    charts::VowelFigureOptions o;
    o.confidenceEllipses = true;
    o.points = false;
    const auto figure = charts::vowelFigure(twoVowels(), o);
    const auto& i = std::get<charts::ScatterPanel>(figure.panels[0]).groups[1];
    ASSERT_EQ(i.outlines.size(), 2u);
    EXPECT_TRUE(i.outlines[1].dashed);
    EXPECT_TRUE(i.x.empty());
}

TEST_F(VowelFigureTest, ManyGroupsGoWithoutLegendAndWithDistinctColours) {
    analysis::VowelSpace s;
    s.unit = "Hz";
    for (int g = 0; g < 9; ++g) s.tokens.push_back({0, std::string(1, 'a' + g), 500, 1500});
    s.groups = analysis::groupStatistics(s.tokens);
    const auto figure = charts::vowelFigure(s);
    const auto& panel = std::get<charts::ScatterPanel>(figure.panels[0]);
    EXPECT_FALSE(panel.legend);
    EXPECT_EQ(panel.groups[0].label, "a (1)");
    ASSERT_TRUE(panel.groups[8].colour.has_value());
    EXPECT_NE(*panel.groups[8].colour, charts::paletteColour(0));
}

TEST_F(VowelFigureTest, TheChartRunsF2AndF1ReversedWithALabelledCentre) {
    const auto figure = charts::vowelFigure(twoVowels());
    const auto& panel = std::get<charts::ScatterPanel>(figure.panels[0]);
    auto chart = charts::buildScatterChart(panel);
    auto* centre = qobject_cast<QScatterSeries*>(testing::seriesNamed(chart.get(), "centre:1"));
    ASSERT_NE(centre, nullptr);
    EXPECT_EQ(centre->pointLabelsFormat(), QStringLiteral("i"));
    EXPECT_TRUE(centre->pointLabelsVisible());
    EXPECT_NE(testing::seriesNamed(chart.get(), "points:0"), nullptr);
    EXPECT_NE(testing::seriesNamed(chart.get(), "outline:0:0"), nullptr);
    for (QAbstractAxis* axis : chart->axes()) EXPECT_TRUE(axis->isReverse());

    const testing::RenderedPanel drawn = testing::renderPanel(panel);
    QAbstractSeries* any = testing::seriesNamed(drawn.chart(), "centre:1");
    // Front vowels to the left, open vowels low.
    EXPECT_LT(drawn.pixelOf(2300, 300, any).x(), drawn.pixelOf(1300, 750, any).x());
    EXPECT_LT(drawn.pixelOf(2300, 300, any).y(), drawn.pixelOf(1300, 750, any).y());
    const QColor at = drawn.image.pixelColor(drawn.pixelOf(2300, 300, any));
    const charts::Rgb colour = charts::paletteColour(1);
    EXPECT_NEAR(at.red(), colour.r, 30);
    EXPECT_NEAR(at.green(), colour.g, 30);
    EXPECT_NEAR(at.blue(), colour.b, 30);
}

TEST_F(VowelFigureTest, PngAndSvgFilesAreWritten) {
    testing::TempDir dir;
    charts::writeFigure(charts::vowelFigure(twoVowels()), dir / "v.png", {900, 750, 150});
    const QImage image(QString::fromStdString((dir / "v.png").string()));
    EXPECT_EQ(image.width(), 900);
    EXPECT_EQ(image.height(), 750);
    charts::writeFigure(charts::vowelFigure(twoVowels()), dir / "v.svg");
    QFile svg(QString::fromStdString((dir / "v.svg").string()));
    ASSERT_TRUE(svg.open(QIODevice::ReadOnly));
    const QByteArray text = svg.readAll();
    EXPECT_TRUE(text.contains("F2 (Hz)"));
    EXPECT_TRUE(text.contains("a (n = 2)"));
}

TEST_F(VowelFigureTest, AScatterWithUnevenPointsIsRefused) {
    charts::ScatterPanel panel;
    charts::ScatterGroup g;
    g.x = {1, 2};
    g.y = {1};
    panel.groups.push_back(g);
    EXPECT_THROW(charts::buildScatterChart(panel), schema::Error);
    EXPECT_THROW(charts::buildScatterChart(charts::ScatterPanel{}), schema::Error);
}

}  // namespace
}  // namespace prosodb
