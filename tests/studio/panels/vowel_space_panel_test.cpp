// tests/studio/panels/vowel_space_panel_test.cpp: Analyse › Vowel space… on a constructed corpus
// with fm tracks of known formants: the same groups as analysis::measureVowels for each option,
// the chart and table shown, the exports, and the error paths.
#include "app/studio/panels/vowel_space_panel.h"

#include <QAction>
#include <QImage>
#include <QMenu>
#include <QMenuBar>
#include <QTableWidget>
#include <fstream>
#include <optional>
#include <sstream>

#include <gtest/gtest.h>

#include "app/charts/comparison_view.h"
#include "app/studio/main_window.h"
#include "db/eql/query_engine.h"
#include "schema/error.h"
#include "tests/app/analysis/track_corpus.h"
#include "tests/studio/qt_app.h"

namespace prosodb::studio {
namespace {

using analysis::Normalisation;
using analysis::VowelGrouping;

// Speakers a and b (b's formants 1.2 × a's, condition loud), one bundle each with Phone
// segments i1, a1 and u0 over which the fm frames (100 Hz) hold the vowel's F1 and F2.
void buildVowelCorpus(const std::filesystem::path& path, bool withFormants = true) {
    db::CreateOptions create;
    create.hierarchy = testing::phoneToneHierarchy();
    db::Corpus corpus = db::Corpus::create(path, create);
    const double f1[3] = {300, 750, 320};
    const double f2[3] = {2300, 1300, 800};
    for (const auto& [speaker, factor] : {std::pair{"a", 1.0}, std::pair{"b", 1.2}}) {
        schema::Session session;
        session.name = std::string("s") + speaker;
        session.speakerName = speaker;
        session.condition = factor == 1.0 ? "normal" : "loud";
        const schema::RowId sessionId = corpus.sessions().addSession(session);
        const schema::RowId bundle =
            testing::addPhoneBundle(corpus, sessionId, "b", 20000,
                                    {{"i1", 2000, 2000}, {"a1", 8000, 2000}, {"u0", 14000, 2000}});
        std::vector<double> fm;
        for (int k = 0; k < 100; ++k) {
            const int vowel = k < 33 ? 0 : k < 66 ? 1 : 2;
            fm.push_back(factor * f1[vowel]);
            fm.push_back(factor * (f2[vowel] + (vowel == 1 ? 10.0 * (k - 45) : 0.0)));
        }
        testing::putTrack(corpus, bundle, withFormants ? "fm" : "f0", 0.0, 100, fm,
                          withFormants ? 2 : 1, "Hz");
    }
}

class VowelSpacePanelTest : public ::testing::Test {
protected:
    void SetUp() override {
        testing::ensureQtApp();
        path = dir / "v.prosodb";
        buildVowelCorpus(path);
    }

    static VowelSpaceRequest request(VowelGrouping by, Normalisation n = Normalisation::kNone) {
        VowelSpaceRequest r;
        r.queries = {"Phone =~ '^[ia]'", "Phone == u0"};
        r.options.grouping = by;
        r.options.normalisation = n;
        return r;
    }

    // The analysis itself on the same hits.
    analysis::VowelSpace expected(const VowelSpaceRequest& r) const {
        db::eql::QueryEngine engine(path);
        db::eql::ResultList rows;
        for (const QString& q : r.queries) {
            db::eql::ResultList hits = engine.query(q.toStdString());
            rows.insert(rows.end(), hits.begin(), hits.end());
        }
        db::Corpus corpus = db::Corpus::open(path, db::OpenMode::kReadOnly);
        analysis::TrackSource source(corpus);
        return analysis::measureVowels(corpus, source, rows, r.options);
    }

    static bool runPanel(VowelSpacePanel& panel) {
        if (!panel.run()) return false;
        return panel.waitForResult(30000);
    }

    testing::TempDir dir;
    std::filesystem::path path;
};

TEST_F(VowelSpacePanelTest, EachOptionGivesTheGroupsOfTheVowelSpaceAnalysis) {
    VowelSpacePanel panel;
    panel.setCorpus(path);
    for (const VowelSpaceRequest& r :
         {request(VowelGrouping::kPhoneme), request(VowelGrouping::kPhonemeStress),
          request(VowelGrouping::kSpeaker, Normalisation::kLobanov),
          request(VowelGrouping::kCondition, Normalisation::kNearey),
          request(VowelGrouping::kPhoneme, Normalisation::kBark)}) {
        panel.setRequest(r);
        ASSERT_TRUE(runPanel(panel)) << panel.statusText().toStdString();
        ASSERT_TRUE(panel.hasResult()) << panel.statusText().toStdString();
        const analysis::VowelSpace want = expected(r);
        const analysis::VowelSpace& got = panel.space();
        EXPECT_EQ(got.unit, want.unit);
        EXPECT_EQ(got.tokens.size(), 6u);
        ASSERT_EQ(got.groups.size(), want.groups.size());
        for (std::size_t g = 0; g < want.groups.size(); ++g) {
            EXPECT_EQ(got.groups[g].label, want.groups[g].label);
            EXPECT_EQ(got.groups[g].n, want.groups[g].n);
            EXPECT_DOUBLE_EQ(got.groups[g].meanF1, want.groups[g].meanF1);
            EXPECT_DOUBLE_EQ(got.groups[g].meanF2, want.groups[g].meanF2);
        }
    }
}

TEST_F(VowelSpacePanelTest, TheTableAndTheChartShowTheGroupsMeans) {
    VowelSpacePanel panel;
    panel.setCorpus(path);
    panel.setRequest(request(VowelGrouping::kPhoneme));
    ASSERT_TRUE(runPanel(panel));
    ASSERT_TRUE(panel.hasResult()) << panel.statusText().toStdString();
    // Groups a, i, u; a's F1 is (750 + 900) / 2 Hz; i's F2 (2300 + 2760) / 2 Hz.
    const QTableWidget& table = *panel.table();
    ASSERT_EQ(table.rowCount(), 3);
    EXPECT_EQ(table.item(0, 0)->text(), "a");
    EXPECT_EQ(table.item(0, 1)->text(), "2");
    EXPECT_NEAR(table.item(0, 2)->text().toDouble(), 825, 1e-9);
    EXPECT_EQ(table.item(1, 0)->text(), "i");
    EXPECT_NEAR(table.item(1, 4)->text().toDouble(), 2530, 1e-9);
    EXPECT_EQ(table.horizontalHeaderItem(2)->text(), "F1 mean (Hz)");
    const charts::ComparisonFigure& figure = panel.view()->figure();
    ASSERT_EQ(figure.panels.size(), 1u);
    const auto& scatter = std::get<charts::ScatterPanel>(figure.panels[0]);
    EXPECT_TRUE(scatter.reverseX);
    EXPECT_TRUE(scatter.reverseY);
    ASSERT_EQ(scatter.groups.size(), 3u);
    EXPECT_DOUBLE_EQ(scatter.groups[0].centreY, 825);  // F1 on y.
    EXPECT_EQ(scatter.groups[0].x.size(), 2u);         // The tokens drawn.
    EXPECT_EQ(figure.title, "Vowel space of " + db::Corpus::open(path).meta().name);
}

TEST_F(VowelSpacePanelTest, EllipsesAndPointsFollowTheControls) {
    VowelSpacePanel panel;
    panel.setCorpus(path);
    VowelSpaceRequest r = request(VowelGrouping::kPhoneme);
    r.ellipses = VowelEllipses::kSdAndConfidence;
    r.points = false;
    panel.setRequest(r);
    ASSERT_TRUE(runPanel(panel));
    ASSERT_TRUE(panel.hasResult()) << panel.statusText().toStdString();
    const auto& group = std::get<charts::ScatterPanel>(panel.view()->figure().panels[0]).groups[0];
    ASSERT_EQ(group.outlines.size(), 2u);
    EXPECT_FALSE(group.outlines[0].dashed);
    EXPECT_TRUE(group.outlines[1].dashed);
    EXPECT_TRUE(group.x.empty());
    r.ellipses = VowelEllipses::kNone;
    panel.setRequest(r);
    ASSERT_TRUE(runPanel(panel));
    EXPECT_TRUE(std::get<charts::ScatterPanel>(panel.view()->figure().panels[0])
                    .groups[0]
                    .outlines.empty());
}

TEST_F(VowelSpacePanelTest, TheChartExportsAsPngAndSvgAndTheTableAsCsv) {
    VowelSpacePanel panel;
    panel.setCorpus(path);
    EXPECT_THROW(panel.exportChart(dir / "none.png"), schema::Error);
    panel.setRequest(request(VowelGrouping::kPhoneme));
    ASSERT_TRUE(runPanel(panel));
    ASSERT_TRUE(panel.hasResult()) << panel.statusText().toStdString();
    panel.exportChart(dir / "v.png");
    const QImage png(QString::fromStdString((dir / "v.png").string()), "PNG");
    ASSERT_FALSE(png.isNull());
    EXPECT_EQ(png.size(), QSize(kVowelPlotSize.widthPx, kVowelPlotSize.heightPx));
    panel.exportChart(dir / "v.svg");
    std::ifstream svgFile(dir / "v.svg");
    std::stringstream svg;
    svg << svgFile.rdbuf();
    EXPECT_NE(svg.str().find("<svg"), std::string::npos);
    EXPECT_NE(svg.str().find("</svg>"), std::string::npos);
    EXPECT_NE(svg.str().find("(n = 2)"), std::string::npos);  // The legend's text.
    panel.exportTable(dir / "v.csv");
    std::ifstream csvFile(dir / "v.csv");
    std::string header, first;
    std::getline(csvFile, header);
    std::getline(csvFile, first);
    EXPECT_EQ(header, "group,n,F1_mean,F1_sd,F2_mean,F2_sd,unit,normalisation,at");
    EXPECT_EQ(first.substr(0, 8), "a,2,825,");
    EXPECT_THROW(panel.exportChart(dir / "v.gif"), schema::Error);
}

TEST_F(VowelSpacePanelTest, ACorpusWithoutFormantsSaysToAnalyseThemFirst) {
    const std::filesystem::path bare = dir / "bare.prosodb";
    buildVowelCorpus(bare, false);
    VowelSpacePanel panel;
    panel.setCorpus(bare);
    panel.setRequest(request(VowelGrouping::kPhoneme));
    bool ok = true;
    QObject::connect(&panel, &VowelSpacePanel::finished, [&](bool o) { ok = o; });
    ASSERT_TRUE(runPanel(panel));
    EXPECT_FALSE(ok);
    EXPECT_FALSE(panel.hasResult());
    EXPECT_TRUE(panel.statusText().contains("run Analyse › F0, intensity and formants first"))
        << panel.statusText().toStdString();
    EXPECT_TRUE(panel.view()->chartViews().empty());
}

TEST_F(VowelSpacePanelTest, ABadQueryFailsNamingItAndClearsTheChart) {
    VowelSpacePanel panel;
    panel.setCorpus(path);
    panel.setRequest(request(VowelGrouping::kPhoneme));
    ASSERT_TRUE(runPanel(panel));
    ASSERT_TRUE(panel.hasResult());
    VowelSpaceRequest r = request(VowelGrouping::kPhoneme);
    r.queries = {"Phone == a1", "Phone == == u0"};
    panel.setRequest(r);
    ASSERT_TRUE(runPanel(panel));
    EXPECT_FALSE(panel.hasResult());
    EXPECT_TRUE(panel.statusText().contains("query 2 (Phone == == u0)"))
        << panel.statusText().toStdString();
    EXPECT_EQ(panel.table()->rowCount(), 0);
}

TEST_F(VowelSpacePanelTest, HitsWithoutFormantsAreRefusedWhenNoneHasThem) {
    VowelSpacePanel panel;
    panel.setCorpus(path);
    VowelSpaceRequest r = request(VowelGrouping::kPhoneme);
    r.queries = {"Phone == nothing"};
    panel.setRequest(r);
    ASSERT_TRUE(runPanel(panel));
    EXPECT_FALSE(panel.hasResult());
    EXPECT_TRUE(panel.statusText().contains("none of the 0 hits has F1 and F2"))
        << panel.statusText().toStdString();
}

TEST_F(VowelSpacePanelTest, WithoutACorpusOrAQueryNothingRuns) {
    VowelSpacePanel panel;
    panel.setRequest(request(VowelGrouping::kPhoneme));
    EXPECT_FALSE(panel.run());
    EXPECT_EQ(panel.statusText(), "No corpus is open.");
    panel.setCorpus(path);
    panel.setRequest({});
    EXPECT_FALSE(panel.run());
    EXPECT_TRUE(panel.statusText().startsWith("Write a query")) << panel.statusText().toStdString();
}

TEST_F(VowelSpacePanelTest, TheAnalyseMenuOpensItOnTheWindowsCorpus) {
    MainWindow w;
    ASSERT_TRUE(w.openCorpus(path, false));
    QAction* action = nullptr;
    for (QAction* menu : w.menuBar()->actions()) {
        if (menu->text() != "&Analyse") continue;
        for (QAction* a : menu->menu()->actions())
            if (a->text() == "Vowel &space…") action = a;
    }
    ASSERT_NE(action, nullptr);
    action->trigger();
    auto* panel = w.findChild<VowelSpacePanel*>(QStringLiteral("vowelSpace"));
    ASSERT_NE(panel, nullptr);
    EXPECT_TRUE(panel->isVisible());
    panel->setRequest(request(VowelGrouping::kPhoneme));
    ASSERT_TRUE(runPanel(*panel)) << panel->statusText().toStdString();
    EXPECT_TRUE(panel->hasResult()) << panel->statusText().toStdString();
}

}  // namespace
}  // namespace prosodb::studio
