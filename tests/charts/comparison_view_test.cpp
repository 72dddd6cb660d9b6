// tests/charts/comparison_view_test.cpp: the studio's on-screen figure, drawn by the same builders.
#include "app/charts/comparison_view.h"

#include <QChartView>
#include <QGridLayout>
#include <QImage>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <gtest/gtest.h>

#include "schema/error.h"
#include "tests/charts/qt_app.h"
#include "tests/support/temp_dir.h"

namespace prosodb {
namespace {

class ComparisonViewTest : public ::testing::Test {
protected:
    void SetUp() override { testing::ensureChartsApp(); }
};

TEST_F(ComparisonViewTest, ShowsOneChartViewPerPanelWithThePanelTitles) {
    charts::ComparisonView view;
    view.setFigure(testing::twoGroupFigure());
    ASSERT_EQ(view.chartViews().size(), 2u);
    EXPECT_EQ(view.chartViews()[0]->chart()->title(), "F0");
    EXPECT_EQ(view.chartViews()[1]->chart()->title(), "Duration");
}

TEST_F(ComparisonViewTest, PanelsFillTheGridRowByRow) {
    charts::ComparisonView view;
    auto figure = testing::twoGroupFigure();
    figure.panels.push_back(testing::f0Panel());
    view.setFigure(figure);
    ASSERT_EQ(view.chartViews().size(), 3u);
    view.resize(900, 700);
    view.show();
    QCoreApplication::processEvents();
    const QRect first = view.chartViews()[0]->geometry();
    const QRect second = view.chartViews()[1]->geometry();
    const QRect third = view.chartViews()[2]->geometry();
    EXPECT_EQ(first.top(), second.top());
    EXPECT_LT(first.left(), second.left());
    EXPECT_GT(third.top(), first.top());
    EXPECT_EQ(third.left(), first.left());
    // The last panel takes the rest of its row.
    EXPECT_EQ(third.right(), second.right());
}

TEST_F(ComparisonViewTest, ChartsCarryTheSameSeriesAsTheOffscreenPlot) {
    charts::ComparisonView view;
    view.setFigure(testing::twoGroupFigure());
    QStringList names;
    for (QAbstractSeries* s : view.chartViews()[0]->chart()->series()) names << s->objectName();
    EXPECT_EQ(names, (QStringList{"band:0", "band:1", "mean:0", "mean:1"}));
}

TEST_F(ComparisonViewTest, InvalidFigureIsRefusedAndTheShownOneStays) {
    charts::ComparisonView view;
    view.setFigure(testing::twoGroupFigure());
    auto bad = testing::twoGroupFigure();
    std::get<charts::CurvePanel>(bad.panels[0]).series[0].sd.pop_back();
    EXPECT_THROW(view.setFigure(bad), schema::Error);
    EXPECT_EQ(view.chartViews().size(), 2u);
    EXPECT_EQ(view.figure().title, "AH0 vs AH1");
}

TEST_F(ComparisonViewTest, ClearRemovesTheCharts) {
    charts::ComparisonView view;
    view.setFigure(testing::twoGroupFigure());
    view.clear();
    EXPECT_TRUE(view.chartViews().empty());
    EXPECT_TRUE(view.figure().panels.empty());
}

TEST_F(ComparisonViewTest, ExportWritesTheShownFigure) {
    testing::TempDir dir;
    charts::ComparisonView view;
    view.setFigure(testing::twoGroupFigure());
    view.exportFigure(dir / "shown.png", {640, 400, 96.0});
    QImage image;
    ASSERT_TRUE(image.load(QString::fromStdString((dir / "shown.png").string())));
    EXPECT_EQ(image.size(), QSize(640, 400));
}

TEST_F(ComparisonViewTest, ExportOfOnePanelDrawsThatPanelAlone) {
    testing::TempDir dir;
    charts::ComparisonView view;
    view.setFigure(testing::twoGroupFigure());
    view.exportPanel(1, dir / "bars.svg", {800, 600, 96.0});
    std::ifstream in(dir / "bars.svg");
    const std::string svg((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_NE(svg.find("duration (ms)"), std::string::npos);
    EXPECT_EQ(svg.find("F0 (Hz)"), std::string::npos);
    EXPECT_THROW(view.exportPanel(2, dir / "none.svg"), schema::Error);
}

TEST_F(ComparisonViewTest, ExportOfAnEmptyViewIsRefused) {
    testing::TempDir dir;
    charts::ComparisonView view;
    EXPECT_THROW(view.exportFigure(dir / "nothing.svg"), schema::Error);
    EXPECT_FALSE(std::filesystem::exists(dir / "nothing.svg"));
}

}  // namespace
}  // namespace prosodb
