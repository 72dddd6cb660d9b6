// tests/charts/comparison_figure_test.cpp: a group comparison turned into panels: a curve panel per
// track, a bar panel per unit, parameters at their midpoint and extreme apart.
#include "app/charts/comparison_figure.h"

#include <gtest/gtest.h>

namespace prosodb {
namespace {

// Two groups, one f0 curve of three points, and measures in ms, Hz and two parameter statistics.
analysis::Comparison twoGroups() {
    analysis::Comparison c;
    c.points = 3;
    c.groups = {{"AH0", "Phoneme == AH0", 12, {12, 60.0, 10.0}},
                {"AH1", "Phoneme == AH1", 9, {9, 95.0, 14.0}}};
    analysis::CurveBand f0;
    f0.track = "f0";
    f0.unit = "Hz";
    f0.x = {0.0, 0.5, 1.0};
    f0.groups = {{{12, 110, 5}, {12, 112, 5}, {12, 108, 5}},
                 {{9, 120, 6}, {9, 130, 6}, {9, 118, 6}}};
    c.curves.push_back(f0);
    auto measure = [&](const std::string& name, const std::string& unit, double a, double b) {
        analysis::MeasureComparison m;
        m.name = name;
        m.unit = unit;
        m.groups = {{12, a, 1.0}, {9, b, 2.0}};
        c.measures.push_back(m);
    };
    measure("duration", "ms", 60, 95);
    measure("f0:mean", "Hz", 110, 123);
    measure("param:OPEN_JAW:mid", "", 0.13, 0.2);
    measure("f0:peak", "Hz", 118, 131);
    measure("param:OPEN_JAW:extreme", "", 0.14, 0.21);
    return c;
}

TEST(ComparisonFigure, ACurvePanelPerTrackWithTimeInPercentAndTheGroupSizes) {
    const charts::ComparisonFigure figure = charts::comparisonFigure(twoGroups());
    const auto& f0 = std::get<charts::CurvePanel>(figure.panels.at(0));
    EXPECT_EQ(f0.yLabel, "f0 (Hz)");
    ASSERT_EQ(f0.series.size(), 2u);
    EXPECT_EQ(f0.series[1].name, "AH1 (n = 9)");
    EXPECT_EQ(f0.series[0].x, (std::vector<double>{0.0, 50.0, 100.0}));
    EXPECT_EQ(f0.series[1].mean[1], 130.0);
    EXPECT_EQ(f0.series[1].sd[1], 6.0);
}

TEST(ComparisonFigure, MeasuresShareABarPanelByUnitAndParametersByStatistic) {
    const charts::ComparisonFigure figure = charts::comparisonFigure(twoGroups());
    ASSERT_EQ(figure.panels.size(), 5u);  // f0 curve; ms; Hz; param mid; param extreme.
    const auto& hz = std::get<charts::BarPanel>(figure.panels[2]);
    EXPECT_EQ(hz.title, "F0 measures");
    EXPECT_EQ(hz.categories, (std::vector<std::string>{"f0:mean", "f0:peak"}));
    EXPECT_EQ(hz.groups[1].mean, (std::vector<double>{123.0, 131.0}));
    EXPECT_EQ(hz.groups[0].sd, (std::vector<double>{1.0, 1.0}));
    EXPECT_EQ(std::get<charts::BarPanel>(figure.panels[3]).title, "parameters at the midpoint");
    EXPECT_EQ(std::get<charts::BarPanel>(figure.panels[4]).title, "parameters at their extreme");
    EXPECT_NO_THROW(charts::validateFigure(figure));
}

TEST(ComparisonFigure, TheCaptionSaysWhatTheBandsAreAndTheContext) {
    analysis::Comparison c = twoGroups();
    EXPECT_EQ(charts::comparisonFigure(c).caption, "bands and error bars: ± 1 sd");
    c.contextSeconds = 0.25;
    EXPECT_EQ(charts::comparisonFigure(c).caption,
              "bands and error bars: ± 1 sd; curves include 0.25 s of context");
}

}  // namespace
}  // namespace prosodb
