// tests/charts/figure_test.cpp: which figures can be drawn, checked before any Qt object exists.
#include "app/charts/figure.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "app/charts/palette.h"
#include "schema/error.h"
#include "tests/charts/qt_app.h"

namespace {

using prosodb::charts::ComparisonFigure;
using prosodb::charts::validateFigure;
using prosodb::schema::Error;
using prosodb::schema::ErrorKind;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The message validateFigure gives for `figure`, or "" when it accepts it.
std::string refusal(const ComparisonFigure& figure) {
    try {
        validateFigure(figure);
    } catch (const Error& e) {
        EXPECT_EQ(e.kind(), ErrorKind::kInvalidArgument);
        EXPECT_EQ(e.where(), "figure");
        return e.message();
    }
    return {};
}

ComparisonFigure withPanel(prosodb::charts::Panel panel) {
    ComparisonFigure f;
    f.panels.push_back(std::move(panel));
    return f;
}

TEST(FigureTest, TwoGroupFigureIsAccepted) {
    EXPECT_EQ(refusal(prosodb::testing::twoGroupFigure()), "");
}

TEST(FigureTest, FigureWithoutPanelsIsRefused) {
    EXPECT_NE(refusal(ComparisonFigure{}).find("no panels"), std::string::npos);
}

TEST(FigureTest, SeriesWithFewerMeansThanPointsIsRefusedNamingPanelAndSeries) {
    auto panel = prosodb::testing::f0Panel();
    panel.series[1].mean.pop_back();
    const std::string message = refusal(withPanel(panel));
    EXPECT_NE(message.find("panel 1 'F0'"), std::string::npos) << message;
    EXPECT_NE(message.find("series 'AH1 (n = 9)' has 21 x values but 20 means"), std::string::npos)
        << message;
}

TEST(FigureTest, NegativeSdIsRefusedWithItsPoint) {
    auto panel = prosodb::testing::f0Panel();
    panel.series[0].sd[4] = -1.0;
    EXPECT_NE(refusal(withPanel(panel)).find("sd -1 at point 4"), std::string::npos);
}

TEST(FigureTest, NonFiniteXIsRefused) {
    auto panel = prosodb::testing::f0Panel();
    panel.series[0].x[3] = kNaN;
    EXPECT_NE(refusal(withPanel(panel)).find("x value nan at point 3 is not finite"),
              std::string::npos);
}

TEST(FigureTest, NaNMeansAndSdsAreGapsNotErrors) {
    auto panel = prosodb::testing::f0Panel();
    panel.series[0].mean[5] = kNaN;
    panel.series[1].sd[7] = kNaN;
    EXPECT_EQ(refusal(withPanel(panel)), "");
}

TEST(FigureTest, PanelWithOnlyNaNMeansIsValidButHasNoData) {
    auto panel = prosodb::testing::f0Panel();
    for (auto& s : panel.series)
        for (double& m : s.mean) m = kNaN;
    EXPECT_EQ(refusal(withPanel(panel)), "");
    EXPECT_FALSE(prosodb::charts::panelHasData(panel));
    EXPECT_TRUE(prosodb::charts::panelHasData(prosodb::testing::f0Panel()));
}

TEST(FigureTest, BarPanelWithOnlyNaNMeansHasNoData) {
    auto panel = prosodb::testing::durationPanel();
    for (auto& g : panel.groups) g.mean = {kNaN, kNaN};
    EXPECT_EQ(refusal(withPanel(panel)), "");
    EXPECT_FALSE(prosodb::charts::panelHasData(panel));
}

TEST(FigureTest, BarGroupWithWrongNumberOfMeansIsRefused) {
    auto panel = prosodb::testing::durationPanel();
    panel.groups[0].mean.push_back(1.0);
    panel.title.clear();
    const std::string message = refusal(withPanel(panel));
    EXPECT_NE(message.find("panel 1: group 'AH0 (n = 12)' has 3 means for 2 categories"),
              std::string::npos)
        << message;
}

TEST(FigureTest, BarPanelWithoutCategoriesIsRefused) {
    auto panel = prosodb::testing::durationPanel();
    panel.categories.clear();
    EXPECT_NE(refusal(withPanel(panel)).find("no categories"), std::string::npos);
}

TEST(FigureTest, NegativeColumnsAreRefused) {
    auto figure = prosodb::testing::twoGroupFigure();
    figure.columns = -1;
    EXPECT_NE(refusal(figure).find("-1 columns"), std::string::npos);
}

TEST(FigureTest, AutomaticColumnsAreOneTwoThenThree) {
    ComparisonFigure f;
    for (int n = 1; n <= 6; ++n) {
        f.panels.push_back(prosodb::testing::durationPanel());
        EXPECT_EQ(prosodb::charts::figureColumns(f), n == 1 ? 1 : n <= 4 ? 2 : 3) << n << " panels";
    }
    f.columns = 10;
    EXPECT_EQ(prosodb::charts::figureColumns(f), 6);
}

TEST(PaletteTest, EightDistinctColoursThenRepeats) {
    for (std::size_t i = 0; i < prosodb::charts::kPaletteSize; ++i) {
        for (std::size_t j = i + 1; j < prosodb::charts::kPaletteSize; ++j)
            EXPECT_FALSE(prosodb::charts::paletteColour(i) == prosodb::charts::paletteColour(j))
                << i << ", " << j;
    }
    EXPECT_EQ(prosodb::charts::paletteColour(8), prosodb::charts::paletteColour(0));
}

}  // namespace
