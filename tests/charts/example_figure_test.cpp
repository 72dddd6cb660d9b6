// tests/charts/example_figure_test.cpp: the documentation's example plot (docs/screenshots/
// compare-plot-example.png), drawn from illustrative values shaped like an AH0 vs AH1 comparison.
// Set PROSODB_CHARTS_EXAMPLE=FILE.png to keep a copy of the figure.
#include <QImage>
#include <cmath>
#include <cstdlib>
#include <filesystem>

#include <gtest/gtest.h>

#include "app/charts/chart_style.h"
#include "app/charts/plot_file.h"
#include "tests/charts/qt_app.h"
#include "tests/support/temp_dir.h"

namespace prosodb {
namespace {

// A smooth bump of height 1 centred at `centre` (0–1) with width `width`.
double bump(double t, double centre, double width) {
    return std::exp(-0.5 * std::pow((t - centre) / width, 2.0));
}

charts::ComparisonFigure exampleFigure() {
    charts::CurvePanel f0{"F0", "normalised time (%)", "F0 (Hz)", {}};
    charts::CurvePanel intensity{"Intensity", "normalised time (%)", "intensity (dB)", {}};
    charts::CurveSeries f0a{"AH0 (n = 38)", {}, {}, {}, {}};
    charts::CurveSeries f0b{"AH1 (n = 41)", {}, {}, {}, {}};
    charts::CurveSeries ia{"AH0 (n = 38)", {}, {}, {}, {}};
    charts::CurveSeries ib{"AH1 (n = 41)", {}, {}, {}, {}};
    for (int i = 0; i <= 20; ++i) {
        const double t = i / 20.0;
        for (charts::CurveSeries* s : {&f0a, &f0b, &ia, &ib}) s->x.push_back(100.0 * t);
        // Unstressed: a gentle declination; stressed: an accent peak after the vowel's middle.
        f0a.mean.push_back(118.0 - 9.0 * t);
        f0a.sd.push_back(9.0 + 2.0 * t);
        f0b.mean.push_back(122.0 + 34.0 * bump(t, 0.58, 0.22) - 6.0 * t);
        f0b.sd.push_back(12.0 + 6.0 * bump(t, 0.58, 0.25));
        ia.mean.push_back(62.0 + 6.0 * bump(t, 0.45, 0.3));
        ia.sd.push_back(3.5);
        ib.mean.push_back(64.0 + 10.0 * bump(t, 0.5, 0.3));
        ib.sd.push_back(4.0);
    }
    f0.series = {f0a, f0b};
    intensity.series = {ia, ib};
    charts::BarPanel f0Bars{"F0 measures",
                            "F0 (Hz)",
                            {"mean", "peak"},
                            {{"AH0", {113.5, 124.0}, {10.5, 12.0}, {}, {}},
                             {"AH1", {138.0, 158.0}, {14.0, 17.5}, {}, {}}},
                            {}};
    charts::BarPanel duration{"Duration",
                              "duration (ms)",
                              {"vowel", "syllable"},
                              {{"AH0", {58.0, 172.0}, {14.0, 38.0}, {}, {}},
                               {"AH1", {96.0, 231.0}, {21.0, 44.0}, {}, {}}},
                              {}};
    charts::ComparisonFigure figure;
    figure.title = "AH0 vs AH1";
    figure.caption =
        "illustrative values; lines and bars: group means; bands and error bars: ± 1 sd";
    figure.panels = {f0, intensity, f0Bars, duration};
    return figure;
}

TEST(ExampleFigureTest, TwoByTwoFigureAtTheAutomaticSizeShowsBothGroups) {
    testing::ensureChartsApp();
    testing::TempDir dir;
    const auto path = dir / "compare-plot-example.png";
    charts::writeFigure(exampleFigure(), path, {0, 0, 200.0});
    QImage image;
    ASSERT_TRUE(image.load(QString::fromStdString(path.string())));
    // Two columns of 4 in and two rows of 3 in, plus 0.5 in for title and caption, at 200 dpi.
    EXPECT_EQ(image.size(), QSize(1600, 1300));
    const int half = image.width() / 2;
    for (const QRect quarter : {QRect(0, 0, half, 650), QRect(half, 0, half, 650),
                                QRect(0, 650, half, 650), QRect(half, 650, half, 650)}) {
        EXPECT_GT(testing::countPixels(image, charts::seriesColour({}, 0), 12, quarter), 200);
        EXPECT_GT(testing::countPixels(image, charts::seriesColour({}, 1), 12, quarter), 200);
    }
    if (const char* keep = std::getenv("PROSODB_CHARTS_EXAMPLE"))
        std::filesystem::copy_file(path, keep, std::filesystem::copy_options::overwrite_existing);
}

}  // namespace
}  // namespace prosodb
