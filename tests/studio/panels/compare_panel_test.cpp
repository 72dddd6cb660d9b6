// tests/studio/panels/compare_panel_test.cpp: the compare view on a small corpus with a known F0
// difference: its choices, a background run, what its charts and table hold, and its exports.
#include "app/studio/panels/compare_panel.h"

#include <QImage>
#include <cmath>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "app/charts/comparison_view.h"
#include "app/studio/main_window.h"
#include "app/studio/panels/compare_panel_table.h"
#include "app/studio/panels/synthetic_banner.h"
#include "db/track_editor.h"
#include "schema/error.h"
#include "tests/app/analysis/track_corpus.h"
#include "tests/app/analysis/viseme_corpus.h"
#include "tests/studio/qt_app.h"

namespace prosodb::studio {
namespace {

// testing::buildF0GroupCorpus: a at 100 … 106 Hz, b at 110 … 116 Hz (tests/app/compare_test.cpp
// works the statistics out by hand: t = −5.4772, df = 6, d = −3.8730).
class ComparePanelTest : public ::testing::Test {
protected:
    void SetUp() override {
        testing::ensureQtApp();
        path = dir / "c.prosodb";
        testing::buildF0GroupCorpus(path);
    }

    // A panel on the corpus that has run "Phone == a" against "Phone == b".
    void runAB(ComparePanel& panel) {
        ASSERT_TRUE(panel.setCorpus(path)) << panel.statusText().toStdString();
        panel.setGroups({{"a", "Phone == a"}, {"b", "Phone == b"}});
        ASSERT_TRUE(panel.run()) << panel.statusText().toStdString();
        ASSERT_TRUE(panel.waitForResult(30000));
        ASSERT_TRUE(panel.hasResult()) << panel.statusText().toStdString();
    }

    testing::TempDir dir;
    std::filesystem::path path;
};

TEST_F(ComparePanelTest, TheCorpusTracksAndMeasuresAreListedWithF0Chosen) {
    ComparePanel panel;
    ASSERT_TRUE(panel.setCorpus(path));
    EXPECT_EQ(panel.availableTracks(), QStringList{"f0"});
    EXPECT_EQ(panel.chosenTracks(), QStringList{"f0"});
    EXPECT_EQ(panel.availableMeasures(), (QStringList{"duration", "f0:mean", "f0:peak", "f0:min"}));
    EXPECT_EQ(panel.chosenMeasures(), (QStringList{"duration", "f0:mean", "f0:peak"}));
}

TEST_F(ComparePanelTest, ARunShowsEachGroupWithItsNumberOfHits) {
    ComparePanel panel;
    runAB(panel);
    const analysis::Comparison& c = panel.comparison();
    ASSERT_EQ(c.groups.size(), 2u);
    EXPECT_EQ(c.groups[0].label, "a");
    EXPECT_EQ(c.groups[0].n, 4u);
    EXPECT_EQ(c.groups[1].n, 4u);
    // One curve panel (f0) and two bar panels (ms: duration; Hz: f0 mean and peak).
    ASSERT_EQ(panel.view()->chartViews().size(), 3u);
    const auto& curves = std::get<charts::CurvePanel>(panel.view()->figure().panels[0]);
    ASSERT_EQ(curves.series.size(), 2u);
    EXPECT_EQ(curves.series[0].name, "a (n = 4)");
    EXPECT_EQ(curves.series[1].name, "b (n = 4)");
    EXPECT_NEAR(curves.series[1].mean[10], 113.0, 1e-9);
}

// Frame 20 of b0 moved from 100 to 300 Hz: b0's f0 mean over its 20 frames is 110 Hz, a's 105.5.
TEST_F(ComparePanelTest, ACorrectedTrackChangesTheFiguresAndIsNamed) {
    {
        db::Corpus c = db::Corpus::open(path);
        const schema::Bundle b0 = *c.sessions().findBundle("s1", "b0");
        db::TrackEditor(c, "tester").setValue(b0.id, "f0", 0.2, 300);
    }
    ComparePanel panel;
    runAB(panel);
    bool found = false;
    for (const auto& m : panel.comparison().measures) {
        if (m.name != "f0:mean") continue;
        found = true;
        EXPECT_NEAR(m.groups[0].mean, 105.5, 1e-9);
    }
    EXPECT_TRUE(found) << "no f0:mean";
    EXPECT_TRUE(panel.summaryText().contains("hand-corrected tracks: f0 of s1/b0 (version 1)"))
        << panel.summaryText().toStdString();
}

TEST_F(ComparePanelTest, TheTableHoldsThePipelinesStatistics) {
    ComparePanel panel;
    runAB(panel);
    const analysis::Comparison expected =
        analysis::compareGroups(path, {{"a", "Phone == a"}, {"b", "Phone == b"}}, panel.options());
    const ComparisonTableModel& table = *panel.table();
    ASSERT_EQ(table.rowCount(), static_cast<int>(expected.measures.size()));
    auto value = [&](int row, int column) {
        return table.data(table.index(row, column), ComparisonTableModel::kValueRole);
    };
    for (int r = 0; r < table.rowCount(); ++r) {
        const analysis::MeasureComparison& m = expected.measures[static_cast<std::size_t>(r)];
        EXPECT_EQ(value(r, ComparisonTableModel::kMeasure).toString().toStdString(), m.name);
        EXPECT_EQ(value(r, ComparisonTableModel::kNA).toULongLong(), m.groups[0].n);
        EXPECT_DOUBLE_EQ(value(r, ComparisonTableModel::kMeanB).toDouble(), m.groups[1].mean);
        EXPECT_DOUBLE_EQ(value(r, ComparisonTableModel::kT).toDouble(), m.pairs[0].welch.t);
        EXPECT_DOUBLE_EQ(value(r, ComparisonTableModel::kP).toDouble(), m.pairs[0].welch.p);
    }
    // f0:mean, worked out by hand.
    EXPECT_NEAR(value(1, ComparisonTableModel::kT).toDouble(), -10.0 / std::sqrt(10.0 / 3.0), 1e-9);
    EXPECT_NEAR(value(1, ComparisonTableModel::kDf).toDouble(), 6.0, 1e-9);
    EXPECT_NEAR(value(1, ComparisonTableModel::kD).toDouble(), -10.0 / std::sqrt(20.0 / 3.0), 1e-9);
    EXPECT_EQ(table.data(table.index(1, ComparisonTableModel::kT)).toString(), "-5.477");
}

TEST_F(ComparePanelTest, ChartsExportAsPngAndSvgAndTheTableAsCsv) {
    ComparePanel panel;
    runAB(panel);
    // Small: what is tested is that the files are written and hold the charts.
    panel.exportChart(0, dir / "f0.png", {400, 300, 96});
    panel.exportChart(-1, dir / "all.svg", {900, 400, 96});
    panel.exportTable(dir / "table.csv");
    const QImage png(QString::fromStdString((dir / "f0.png").string()));
    EXPECT_FALSE(png.isNull());
    std::ifstream svgFile(dir / "all.svg");
    const std::string svg((std::istreambuf_iterator<char>(svgFile)),
                          std::istreambuf_iterator<char>());
    EXPECT_NE(svg.find("<svg"), std::string::npos);
    EXPECT_NE(svg.find("a (n = 4)"), std::string::npos);

    std::ifstream csv(dir / "table.csv");
    std::string header;
    std::string line;
    std::getline(csv, header);
    EXPECT_EQ(
        header,
        "measure,unit,group_a,n_a,mean_a,sd_a,group_b,n_b,mean_b,sd_b,t,df,p,cohens_d,status");
    std::vector<std::string> rows;
    while (std::getline(csv, line)) rows.push_back(line);
    ASSERT_EQ(rows.size(), 3u);
    std::vector<std::string> cells;
    std::stringstream fields(rows[1]);
    for (std::string cell; std::getline(fields, cell, ',');) cells.push_back(cell);
    ASSERT_EQ(cells.size(), 15u);
    EXPECT_EQ(cells[0], "f0:mean");
    EXPECT_EQ(std::stod(cells[4]), panel.comparison().measures[1].groups[0].mean);
    EXPECT_EQ(std::stod(cells[10]), panel.comparison().measures[1].pairs[0].welch.t);
    EXPECT_EQ(cells[14], "ok");
}

TEST_F(ComparePanelTest, OneGroupIsRefusedWithAReason) {
    ComparePanel panel;
    ASSERT_TRUE(panel.setCorpus(path));
    panel.setGroups({{"", "Phone == a"}});
    EXPECT_FALSE(panel.run());
    EXPECT_TRUE(panel.statusText().contains("two"));
    EXPECT_FALSE(panel.hasResult());
}

TEST_F(ComparePanelTest, ABadQueryFailsNamingItsGroup) {
    ComparePanel panel;
    ASSERT_TRUE(panel.setCorpus(path));
    panel.setGroups({{"good", "Phone == a"}, {"bad", "Phon == b"}});
    ASSERT_TRUE(panel.run());
    ASSERT_TRUE(panel.waitForResult(30000));
    EXPECT_FALSE(panel.hasResult());
    EXPECT_TRUE(panel.statusText().contains("group 'bad'")) << panel.statusText().toStdString();
    EXPECT_THROW(panel.exportTable(dir / "none.csv"), schema::Error);
}

TEST_F(ComparePanelTest, OpeningACorpusInTheWindowGivesTheCompareViewItsTracks) {
    MainWindow w;
    ASSERT_TRUE(w.openCorpus(path, false));
    EXPECT_EQ(w.comparePanel()->availableTracks(), QStringList{"f0"});
}

// The six test words of one session, once with takes marked synthetic (as imported from
// prosodb synth-mocap) and once unmarked (as a capture would be), each with its fits.
class ComparePanelSyntheticTest : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        dir = new testing::TempDir;
        testing::VisemeCorpusOptions options;
        options.conditions = {"normal"};
        options.marked = true;
        testing::buildVisemeCorpus(*dir / "marked.prosodb", options);
        options.marked = false;
        testing::buildVisemeCorpus(*dir / "captured.prosodb", options);
    }
    static void TearDownTestSuite() { delete dir; }
    void SetUp() override { testing::ensureQtApp(); }

    // AH0 against AH1 with the jaw's curve, the durations and the jaw at the midpoint.
    static void runAh(ComparePanel& panel,
                      const std::string& corpus,
                      const QStringList& tracks,
                      const QStringList& measures) {
        ASSERT_TRUE(panel.setCorpus(*dir / corpus)) << panel.statusText().toStdString();
        panel.setGroups({{"AH0", "Phoneme == AH0"}, {"AH1", "Phoneme == AH1"}});
        EXPECT_TRUE(panel.chooseTracks(tracks).isEmpty());
        EXPECT_TRUE(panel.chooseMeasures(measures).isEmpty());
        ASSERT_TRUE(panel.run()) << panel.statusText().toStdString();
        ASSERT_TRUE(panel.waitForResult(30000));
        ASSERT_TRUE(panel.hasResult()) << panel.statusText().toStdString();
    }

    static std::string read(const std::filesystem::path& file) {
        std::ifstream in(file, std::ios::binary);
        return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    }
    static std::string title(const charts::Panel& panel) {
        return std::visit([](const auto& p) { return p.title; }, panel);
    }

    static testing::TempDir* dir;
};

testing::TempDir* ComparePanelSyntheticTest::dir = nullptr;

TEST_F(ComparePanelSyntheticTest,
       FittedCurvesOfSynthesisedTakesAreMarkedInTheTitleCaptionAndTheirPanels) {
    ComparePanel panel;
    runAh(panel, "marked.prosodb", {"param:OPEN_JAW"}, {"duration", "param:OPEN_JAW:mid"});
    ASSERT_TRUE(panel.synthetic());
    EXPECT_EQ(panel.synthetic()->curves, std::vector<std::string>{"param:OPEN_JAW"});
    EXPECT_EQ(panel.synthetic()->measures, std::vector<std::string>{"param:OPEN_JAW:mid"});
    const charts::ComparisonFigure& figure = panel.view()->figure();
    EXPECT_EQ(figure.title.rfind(kSyntheticMarker, 0), 0u) << figure.title;
    EXPECT_NE(figure.title.find("prosodb synth-mocap"), std::string::npos) << figure.title;
    ASSERT_EQ(figure.panels.size(),
              3u);  // The curve, the durations, the parameters at the midpoint.
    EXPECT_NE(title(figure.panels[0]).find(kSyntheticMarker), std::string::npos)
        << title(figure.panels[0]);
    EXPECT_EQ(title(figure.panels[1]), "duration");
    EXPECT_NE(title(figure.panels[2]).find(kSyntheticMarker), std::string::npos)
        << title(figure.panels[2]);
}

TEST_F(ComparePanelSyntheticTest, ExportedFiguresAndPanelsOfSynthesisedTakesCarryTheMarker) {
    ComparePanel panel;
    runAh(panel, "marked.prosodb", {"param:OPEN_JAW"}, {"duration"});
    panel.exportChart(-1, *dir / "all.svg", {700, 300, 96});
    panel.exportChart(0, *dir / "jaw.svg", {400, 300, 96});
    panel.exportChart(1, *dir / "duration.svg", {400, 300, 96});
    panel.exportChart(-1, *dir / "all.png", {700, 300, 96});
    EXPECT_NE(read(*dir / "all.svg").find(kSyntheticMarker), std::string::npos);
    // A panel exported alone has its own title: the jaw's says it, the durations' (from the audio's
    // annotation) do not.
    EXPECT_NE(read(*dir / "jaw.svg").find(kSyntheticMarker), std::string::npos);
    EXPECT_EQ(read(*dir / "duration.svg").find("SYNTHETIC"), std::string::npos);
    EXPECT_FALSE(QImage(QString::fromStdString((*dir / "all.png").string())).isNull());
}

TEST_F(ComparePanelSyntheticTest, TheSameCurvesOfUnmarkedTakesAreNotMarked) {
    ComparePanel panel;
    runAh(panel, "captured.prosodb", {"param:OPEN_JAW"}, {"duration", "param:OPEN_JAW:mid"});
    EXPECT_FALSE(panel.synthetic());
    const charts::ComparisonFigure& figure = panel.view()->figure();
    EXPECT_TRUE(figure.title.empty()) << figure.title;
    for (const charts::Panel& p : figure.panels)
        EXPECT_EQ(title(p).find("SYNTHETIC"), std::string::npos) << title(p);
    panel.exportChart(-1, *dir / "captured.svg", {700, 300, 96});
    EXPECT_EQ(read(*dir / "captured.svg").find("SYNTHETIC"), std::string::npos);
}

TEST_F(ComparePanelSyntheticTest, DurationsAloneOfSynthesisedTakesAreNotMarked) {
    ComparePanel panel;
    runAh(panel, "marked.prosodb", {}, {"duration"});
    EXPECT_FALSE(panel.synthetic());
    EXPECT_TRUE(panel.view()->figure().title.empty());
}

}  // namespace
}  // namespace prosodb::studio
