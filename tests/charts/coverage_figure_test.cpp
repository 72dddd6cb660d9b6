// tests/charts/coverage_figure_test.cpp: phoneme counts as bars, phonemes and vowel-stress pairs
// without a token flagged and named in the caption.
#include "app/charts/coverage_figure.h"

#include <QScatterSeries>

#include <gtest/gtest.h>

#include "app/analysis/label_coverage.h"
#include "app/charts/bar_chart.h"
#include "tests/charts/qt_app.h"

namespace prosodb {
namespace {

// Every phoneme once, every vowel once with each stress, except: no ZH at all, no AH2.
analysis::PhonemeCoverage almostComplete() {
    std::vector<std::string> labels;
    for (const auto& name : importers::arpabetPhonemes()) {
        const std::string p(name);
        if (p == "ZH") continue;
        if (importers::arpabetIndex(p) < static_cast<int>(importers::kArpabetVowels)) {
            for (int s = 0; s < 3; ++s) {
                if (p != "AH" || s != 2) labels.push_back(p + std::to_string(s));
            }
        } else {
            labels.push_back(p);
        }
    }
    return analysis::labelCoverage(labels);
}

TEST(CoverageFigure, ThirtyNinePhonemesAndFifteenVowelsByStress) {
    const charts::ComparisonFigure figure = charts::coverageFigure(almostComplete(), "corpus");
    ASSERT_EQ(figure.panels.size(), 2u);
    const auto& phonemes = std::get<charts::BarPanel>(figure.panels[0]);
    ASSERT_EQ(phonemes.categories.size(), 39u);
    EXPECT_EQ(phonemes.categories.front(), "AA");
    EXPECT_EQ(phonemes.groups[0].mean.front(), 3.0);  // AA0, AA1, AA2.
    EXPECT_EQ(phonemes.groups[0].mean[2], 2.0);       // AH: AH0, AH1.
    const auto& vowels = std::get<charts::BarPanel>(figure.panels[1]);
    ASSERT_EQ(vowels.categories.size(), 15u);
    ASSERT_EQ(vowels.groups.size(), 3u);
    EXPECT_EQ(vowels.groups[2].name, "stress 2");
    EXPECT_EQ(vowels.groups[2].mean[2], 0.0);
    EXPECT_NO_THROW(charts::validateFigure(figure));
}

TEST(CoverageFigure, BarsWithoutATokenAreFlaggedAndNamed) {
    const charts::ComparisonFigure figure = charts::coverageFigure(almostComplete(), "corpus");
    const auto& phonemes = std::get<charts::BarPanel>(figure.panels[0]);
    for (std::size_t i = 0; i < 39; ++i)
        EXPECT_EQ(phonemes.groups[0].flagged[i], phonemes.categories[i] == "ZH") << i;
    const auto& vowels = std::get<charts::BarPanel>(figure.panels[1]);
    EXPECT_TRUE(vowels.groups[2].flagged[2]);
    EXPECT_FALSE(vowels.groups[1].flagged[2]);
    EXPECT_EQ(figure.caption, "no token (▲): 1 phoneme: ZH; 1 vowel-stress pair: AH2");
}

TEST(CoverageFigure, AFullCoverageSaysSo) {
    std::vector<std::string> labels;
    for (const auto& name : importers::arpabetPhonemes()) {
        const std::string p(name);
        if (importers::arpabetIndex(p) < static_cast<int>(importers::kArpabetVowels)) {
            for (int s = 0; s < 3; ++s) labels.push_back(p + std::to_string(s));
        } else {
            labels.push_back(p);
        }
    }
    EXPECT_EQ(charts::coverageFigure(analysis::labelCoverage(labels), "").caption,
              "every phoneme and vowel-stress pair has a token");
}

TEST(CoverageFigure, FlagsAreDrawnAsOneScatterSeriesAtTheFlaggedBars) {
    testing::ensureChartsApp();
    const charts::ComparisonFigure figure = charts::coverageFigure(almostComplete(), "corpus");
    auto chart = charts::buildBarChart(std::get<charts::BarPanel>(figure.panels[1]));
    QScatterSeries* flags = nullptr;
    for (QAbstractSeries* s : chart->series()) {
        if (s->objectName() == "flags") flags = qobject_cast<QScatterSeries*>(s);
    }
    ASSERT_NE(flags, nullptr);
    EXPECT_EQ(flags->name(), "no token");
    ASSERT_EQ(flags->count(), 1);
    EXPECT_DOUBLE_EQ(flags->at(0).x(), charts::barCentre(2, 2, 3));  // AH, stress 2.
    EXPECT_GT(flags->at(0).y(), 0.0);
}

}  // namespace
}  // namespace prosodb
