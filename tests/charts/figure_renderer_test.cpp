// tests/charts/figure_renderer_test.cpp: figures written offscreen as PNG and SVG files.
#include "app/charts/figure_renderer.h"

#include <QFile>
#include <QImage>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include <gtest/gtest.h>

#include "app/charts/chart_style.h"
#include "app/charts/plot_file.h"
#include "schema/error.h"
#include "tests/charts/qt_app.h"
#include "tests/support/temp_dir.h"

namespace prosodb {
namespace {

class FigureRendererTest : public ::testing::Test {
protected:
    void SetUp() override { testing::ensureChartsApp(); }
    testing::TempDir m_dir;
};

std::string slurp(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

// The most `element`s any <g> whose attributes contain `attribute` holds, as QSvgGenerator
// writes a group per pen and brush and the shapes drawn with them inside it.
std::size_t mostElementsInGroup(const std::string& svg,
                                const std::string& attribute,
                                const std::string& element) {
    std::size_t most = 0;
    for (std::size_t g = svg.find("<g "); g != std::string::npos; g = svg.find("<g ", g + 1)) {
        const std::size_t open = svg.find('>', g);
        const std::size_t close = svg.find("</g>", open);
        if (open == std::string::npos || close == std::string::npos) break;
        if (svg.substr(g, open - g).find(attribute) == std::string::npos) continue;
        std::size_t n = 0;
        for (std::size_t e = svg.find(element, open); e != std::string::npos && e < close;
             e = svg.find(element, e + 1))
            ++n;
        most = std::max(most, n);
    }
    return most;
}

// The error writeFigure throws, or an Error of kind kCorrupt saying it threw none.
schema::Error writeError(const charts::ComparisonFigure& figure,
                         const std::filesystem::path& path,
                         const charts::PlotSize& size = {}) {
    try {
        charts::writeFigure(figure, path, size);
    } catch (const schema::Error& e) {
        return e;
    }
    return schema::Error(schema::ErrorKind::kCorrupt, "test", "no error");
}

TEST_F(FigureRendererTest, PngHasTheRequestedSizeAndResolution) {
    const auto path = m_dir / "plot.png";
    charts::writeFigure(testing::twoGroupFigure(), path, {1200, 700, 150.0});
    QImage image;
    ASSERT_TRUE(image.load(QString::fromStdString(path.string())));
    EXPECT_EQ(image.width(), 1200);
    EXPECT_EQ(image.height(), 700);
    EXPECT_NEAR(image.dotsPerMeterX() * 0.0254, 150.0, 0.5);
}

TEST_F(FigureRendererTest, PngShowsBothGroupsColoursAndTheirBands) {
    const auto path = m_dir / "plot.png";
    charts::writeFigure(testing::twoGroupFigure(), path, {1200, 700, 150.0});
    QImage image;
    ASSERT_TRUE(image.load(QString::fromStdString(path.string())));
    const QColor a = charts::seriesColour({}, 0);
    const QColor b = charts::seriesColour({}, 1);
    // Lines 2 px wide at 150/96 scale over 20 % of 1200 px, and bars: hundreds of pixels each.
    EXPECT_GT(testing::countPixels(image, a, 12), 500);
    EXPECT_GT(testing::countPixels(image, b, 12), 500);
    // Where only one band lies, its colour over white shows.
    EXPECT_GT(testing::countPixels(image, testing::overWhite(a, charts::kBandOpacity), 6), 500);
    EXPECT_GT(testing::countPixels(image, testing::overWhite(b, charts::kBandOpacity), 6), 500);
    // The F0 panel is on the left, the bars on the right: both groups appear in both halves.
    const QRect left(0, 0, 600, 700);
    const QRect right(600, 0, 600, 700);
    EXPECT_GT(testing::countPixels(image, a, 12, left), 100);
    EXPECT_GT(testing::countPixels(image, b, 12, right), 100);
}

TEST_F(FigureRendererTest, AutomaticSizeIsFourByThreeInchesPerPanelPlusTitleAndCaption) {
    // Two panels in one row, a title (0.3 in) and a caption (0.2 in), at 300 dpi.
    const QImage image = charts::renderFigureImage(testing::twoGroupFigure(), {0, 0, 300.0});
    EXPECT_EQ(image.width(), 2400);
    EXPECT_EQ(image.height(), 1050);
    auto four = testing::twoGroupFigure();
    four.panels.push_back(testing::f0Panel());
    four.panels.push_back(testing::durationPanel());
    four.title.clear();
    four.caption.clear();
    const charts::PlotSize resolved = charts::resolvePlotSize(four, {0, 0, 100.0});
    EXPECT_EQ(resolved.widthPx, 800);
    EXPECT_EQ(resolved.heightPx, 600);
}

TEST_F(FigureRendererTest, ImageScalesWithDpiNotLayout) {
    // The same figure at twice the pixels and twice the dpi is the same drawing, twice as fine.
    const QImage small = charts::renderFigureImage(testing::twoGroupFigure(), {600, 400, 96.0});
    const QImage large = charts::renderFigureImage(testing::twoGroupFigure(), {1200, 800, 192.0});
    const QColor b = charts::seriesColour({}, 1);
    const double ratio = static_cast<double>(testing::countPixels(large, b, 12)) /
                         testing::countPixels(small, b, 12);
    EXPECT_NEAR(ratio, 4.0, 0.8);
}

TEST_F(FigureRendererTest, SvgHasAxisTitlesWithUnitsLegendNamesAndCurvePaths) {
    const auto path = m_dir / "plot.svg";
    charts::writeFigure(testing::twoGroupFigure(), path, {1200, 700, 150.0});
    const std::string svg = slurp(path);
    ASSERT_NE(svg.find("<svg"), std::string::npos);
    for (const char* text : {"F0 (Hz)", "normalised time (%)", "duration (ms)", "AH0 (n = 12)",
                             "AH1 (n = 9)", "AH0 vs AH1", "vowel", "syllable"})
        EXPECT_NE(svg.find(text), std::string::npos) << text;
    // Text names the generic family, which every SVG viewer resolves to a sans-serif face.
    EXPECT_NE(svg.find("font-family=\"sans-serif\""), std::string::npos);
    // Each mean line: a group stroked in its colour holding its 20 segments; each band: a
    // translucent fill of that colour around a path through its 2 × 21 points.
    for (const char* colour : {"#0072b2", "#d55e00"}) {
        EXPECT_GE(mostElementsInGroup(svg, std::string("stroke=\"") + colour + "\"", "<polyline"),
                  20u)
            << colour;
        EXPECT_EQ(mostElementsInGroup(
                      svg, std::string("fill=\"") + colour + "\" fill-opacity=\"0.22", "<path"),
                  1u)
            << colour;
    }
}

TEST_F(FigureRendererTest, SvgIsSizedInInchesAsThePng) {
    const auto path = m_dir / "plot.svg";
    charts::writeFigure(testing::twoGroupFigure(), path, {1500, 900, 300.0});
    const std::string svg = slurp(path);
    // 1500 px at 300 dpi is 5 inches, 127 mm; 900 px is 3 inches, 76.2 mm.
    std::smatch m;
    ASSERT_TRUE(
        std::regex_search(svg, m, std::regex("width=\"([0-9.]+)mm\" height=\"([0-9.]+)mm\"")))
        << svg.substr(0, 400);
    EXPECT_NEAR(std::stod(m[1]), 127.0, 0.6);
    EXPECT_NEAR(std::stod(m[2]), 76.2, 0.6);
}

TEST_F(FigureRendererTest, ExtensionIsCaseInsensitive) {
    const auto path = m_dir / "PLOT.PNG";
    charts::writeFigure(testing::twoGroupFigure(), path, {400, 300, 96.0});
    QImage image;
    EXPECT_TRUE(image.load(QString::fromStdString(path.string()), "png"));
}

TEST_F(FigureRendererTest, UnwritablePathIsAnIoErrorNamingIt) {
    const auto path = m_dir / "no-such-folder" / "plot.png";
    const schema::Error e = writeError(testing::twoGroupFigure(), path);
    EXPECT_EQ(e.kind(), schema::ErrorKind::kIo);
    EXPECT_EQ(e.where(), path.string());
    EXPECT_FALSE(std::filesystem::exists(path));
}

TEST_F(FigureRendererTest, UnwritableSvgPathIsAnIoError) {
    const auto path = m_dir / "no-such-folder" / "plot.svg";
    EXPECT_EQ(writeError(testing::twoGroupFigure(), path).kind(), schema::ErrorKind::kIo);
}

TEST_F(FigureRendererTest, OtherExtensionIsRefused) {
    const auto path = m_dir / "plot.pdf";
    const schema::Error e = writeError(testing::twoGroupFigure(), path);
    EXPECT_EQ(e.kind(), schema::ErrorKind::kInvalidArgument);
    EXPECT_NE(e.message().find("'.pdf'"), std::string::npos) << e.message();
    EXPECT_FALSE(std::filesystem::exists(path));
}

TEST_F(FigureRendererTest, EmptyFigureIsRefusedNamingThePath) {
    const auto path = m_dir / "plot.svg";
    const schema::Error e = writeError(charts::ComparisonFigure{}, path);
    EXPECT_EQ(e.kind(), schema::ErrorKind::kInvalidArgument);
    EXPECT_NE(e.where().find(path.string()), std::string::npos) << e.where();
    EXPECT_NE(e.message().find("no panels"), std::string::npos);
    EXPECT_FALSE(std::filesystem::exists(path));
}

TEST_F(FigureRendererTest, HugeSizeIsRefusedBeforeAnyAllocation) {
    const schema::Error e =
        writeError(testing::twoGroupFigure(), m_dir / "plot.png", {100000, 100000, 300.0});
    EXPECT_EQ(e.kind(), schema::ErrorKind::kInvalidArgument);
    EXPECT_NE(e.message().find("width 100000 px"), std::string::npos) << e.message();
}

TEST_F(FigureRendererTest, ZeroDpiIsRefused) {
    EXPECT_EQ(writeError(testing::twoGroupFigure(), m_dir / "plot.png", {800, 600, 0.0}).kind(),
              schema::ErrorKind::kInvalidArgument);
}

TEST_F(FigureRendererTest, ExistingFileIsReplaced) {
    const auto path = m_dir / "plot.svg";
    std::ofstream(path) << "old contents that are not an SVG";
    charts::writeFigure(testing::twoGroupFigure(), path, {400, 300, 96.0});
    EXPECT_EQ(slurp(path).find("old contents"), std::string::npos);
}

}  // namespace
}  // namespace prosodb
