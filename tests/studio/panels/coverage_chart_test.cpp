// tests/studio/panels/coverage_chart_test.cpp: the coverage chart from a corpus level and from a
// word list, its flags, and its export.
#include "app/studio/panels/coverage_chart.h"

#include <QImage>
#include <fstream>

#include <gtest/gtest.h>

#include "app/charts/comparison_view.h"
#include "schema/error.h"
#include "tests/app/analysis/track_corpus.h"
#include "tests/studio/qt_app.h"

namespace prosodb::studio {
namespace {

class CoverageChartTest : public ::testing::Test {
protected:
    void SetUp() override {
        testing::ensureQtApp();
        path = dir / "c.prosodb";
        schema::RowId session = 0;
        db::Corpus corpus = testing::createPhoneToneCorpus(path, session);
        testing::addPhoneBundle(
            corpus, session, "x", 10000,
            {{"AH0", 0, 999}, {"AH1", 1000, 999}, {"B", 2000, 999}, {"pau", 3000, 999}});
    }

    testing::TempDir dir;
    std::filesystem::path path;
};

TEST_F(CoverageChartTest, TheCorpusLevelsAreOfferedAndCounted) {
    CoverageChart chart;
    ASSERT_TRUE(chart.setCorpus(path));
    EXPECT_EQ(chart.levels(), (QStringList{"Phone", "Tone"}));
    ASSERT_TRUE(chart.showLevel("Phone")) << chart.statusText().toStdString();
    EXPECT_EQ(chart.coverage().tokens, 4u);
    EXPECT_EQ(chart.coverage().found, 3u);
    ASSERT_EQ(chart.view()->chartViews().size(), 2u);
    const auto& phonemes = std::get<charts::BarPanel>(chart.view()->figure().panels[0]);
    EXPECT_EQ(phonemes.groups[0].mean[2], 2.0);  // AH.
    EXPECT_FALSE(phonemes.groups[0].flagged[2]);
    EXPECT_TRUE(phonemes.groups[0].flagged[0]);  // AA: no token.
    EXPECT_TRUE(chart.statusText().contains("37 of 39 phonemes"))
        << chart.statusText().toStdString();
}

TEST_F(CoverageChartTest, AnUnknownLevelIsReported) {
    CoverageChart chart;
    ASSERT_TRUE(chart.setCorpus(path));
    EXPECT_FALSE(chart.showLevel("Phoneme"));
    EXPECT_FALSE(chart.hasCoverage());
}

TEST_F(CoverageChartTest, AWordListIsCountedThroughTheDictionary) {
    const std::filesystem::path dictionary = dir / "cmu.dict";
    std::ofstream(dictionary) << "ABOUT  AH0 B AW1 T\nBOOK  B UH1 K\n";
    std::ofstream(dir / "words.txt") << "About a book.\n";
    CoverageChart chart;
    ASSERT_TRUE(chart.showWordList(dir / "words.txt", dictionary))
        << chart.statusText().toStdString();
    EXPECT_EQ(chart.coverage().tokens, 3u);
    EXPECT_EQ(chart.coverage().found, 2u);
    EXPECT_EQ(chart.coverage().outOfDictionary, std::vector<std::string>{"a"});
    EXPECT_FALSE(chart.showWordList(dir / "none.txt", dictionary));
    EXPECT_TRUE(chart.statusText().contains("none.txt"));
}

TEST_F(CoverageChartTest, TheChartExportsAsPngAndSvg) {
    CoverageChart chart;
    EXPECT_THROW(chart.exportChart(dir / "empty.png"), schema::Error);
    ASSERT_TRUE(chart.setCorpus(path));
    ASSERT_TRUE(chart.showLevel("Phone"));
    // Small: what is tested is that the files are written and hold the chart, not their size.
    const charts::PlotSize small{800, 320, 96};
    chart.exportChart(dir / "c.png", small);
    chart.exportChart(dir / "c.svg", small);
    EXPECT_FALSE(QImage(QString::fromStdString((dir / "c.png").string())).isNull());
    std::ifstream svg(dir / "c.svg");
    const std::string text((std::istreambuf_iterator<char>(svg)), std::istreambuf_iterator<char>());
    EXPECT_NE(text.find("no token"), std::string::npos);
}

}  // namespace
}  // namespace prosodb::studio
