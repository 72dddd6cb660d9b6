// tests/studio/dialogs/viseme_library_dialog_test.cpp: the viseme library dialog on a small
// synthesised corpus with perfect fits: its groups and their n, the trajectory preview, exports
// equal to what the pipeline (and so `prosodb visemes`) writes, and the synthetic mark of all
// three.
#include "app/studio/dialogs/viseme_library_dialog.h"

#include <QTableWidget>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "app/analysis/synthetic_mark.h"
#include "app/analysis/viseme_library_json.h"
#include "app/charts/comparison_view.h"
#include "app/studio/panels/synthetic_banner.h"
#include "schema/error.h"
#include "tests/app/analysis/viseme_corpus.h"
#include "tests/studio/qt_app.h"

namespace prosodb::studio {
namespace {

// Two sessions (normal, loud) of the six test words, and one session of them marked as
// synthesised, built once for the suite.
class VisemeLibraryDialogTest : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        dir = new testing::TempDir;
        path = new std::filesystem::path(*dir / "v.prosodb");
        testing::VisemeCorpusOptions options;
        options.conditions = {"normal", "loud"};
        testing::buildVisemeCorpus(*path, options);
        marked = new std::filesystem::path(*dir / "marked.prosodb");
        testing::VisemeCorpusOptions markedOptions;
        markedOptions.conditions = {"normal"};
        markedOptions.marked = true;
        testing::buildVisemeCorpus(*marked, markedOptions);
    }
    static void TearDownTestSuite() {
        delete marked;
        delete path;
        delete dir;
    }
    void SetUp() override { testing::ensureQtApp(); }

    // The dialog with a library built by stress.
    void buildByStress(VisemeLibraryDialog& dialog) {
        dialog.setCorpus(*path);
        analysis::VisemeLibraryOptions options;
        options.grouping = analysis::VisemeGrouping::kPhonemeStress;
        dialog.setOptions(options);
        ASSERT_TRUE(dialog.build()) << dialog.statusText().toStdString();
        ASSERT_TRUE(dialog.waitForResult(60000));
        ASSERT_TRUE(dialog.hasLibrary()) << dialog.statusText().toStdString();
    }

    static std::string read(const std::filesystem::path& file) {
        std::ifstream in(file, std::ios::binary);
        std::ostringstream s;
        s << in.rdbuf();
        return s.str();
    }

    // The dialog with a library of the marked corpus, by phoneme.
    void buildMarked(VisemeLibraryDialog& dialog) {
        dialog.setCorpus(*marked);
        ASSERT_TRUE(dialog.build()) << dialog.statusText().toStdString();
        ASSERT_TRUE(dialog.waitForResult(60000));
        ASSERT_TRUE(dialog.hasLibrary()) << dialog.statusText().toStdString();
    }

    // The cells of each line of a CSV without quoted cells.
    static std::vector<std::vector<std::string>> csvCells(const std::string& text) {
        std::vector<std::vector<std::string>> rows;
        std::istringstream lines(text);
        std::string line;
        while (std::getline(lines, line)) {
            std::vector<std::string>& row = rows.emplace_back();
            std::istringstream cells(line);
            std::string cell;
            while (std::getline(cells, cell, ',')) row.push_back(cell);
        }
        return rows;
    }

    // What the dialog's exports write to dir/<name>.json and .csv: the document and the cells.
    struct Exported {
        nlohmann::json json;
        std::vector<std::vector<std::string>> csv;
    };
    static Exported exportBoth(const VisemeLibraryDialog& dialog, const std::string& name) {
        dialog.exportJson(*dir / (name + ".json"));
        dialog.exportCsv(*dir / (name + ".csv"));
        return {nlohmann::json::parse(read(*dir / (name + ".json"))),
                csvCells(read(*dir / (name + ".csv")))};
    }

    // The CSV's last column is "synthetic", `value` on every data row.
    static void expectSyntheticColumn(const std::vector<std::vector<std::string>>& rows,
                                      const std::string& value) {
        ASSERT_GT(rows.size(), 1u);
        EXPECT_EQ(rows.front().back(), "synthetic");
        for (std::size_t r = 1; r < rows.size(); ++r)
            EXPECT_EQ(rows[r].back(), value) << "line " << r + 1;
    }

    static testing::TempDir* dir;
    static std::filesystem::path* path;
    static std::filesystem::path* marked;
};

testing::TempDir* VisemeLibraryDialogTest::dir = nullptr;
std::filesystem::path* VisemeLibraryDialogTest::path = nullptr;
std::filesystem::path* VisemeLibraryDialogTest::marked = nullptr;

TEST_F(VisemeLibraryDialogTest, TheTableListsEachGroupWithItsNumberOfHits) {
    VisemeLibraryDialog dialog;
    buildByStress(dialog);
    const QTableWidget* table = dialog.groupsTable();
    const auto& groups = dialog.library().groups;
    ASSERT_EQ(table->rowCount(), static_cast<int>(groups.size()));
    // AH1 is in above, become, butter and judgment: 4 words × 2 sessions.
    int ah1 = -1;
    for (int r = 0; r < table->rowCount(); ++r) {
        if (table->item(r, 0)->text() == "AH1") ah1 = r;
    }
    ASSERT_GE(ah1, 0);
    EXPECT_EQ(table->item(ah1, 1)->data(Qt::UserRole).toULongLong(), 8u);
    EXPECT_DOUBLE_EQ(table->item(ah1, 3)->data(Qt::UserRole).toDouble(),
                     groups[static_cast<std::size_t>(ah1)].midpoint[0].mean);
}

TEST_F(VisemeLibraryDialogTest, ThePreviewDrawsTheSelectedGroupsMeanTrajectory) {
    VisemeLibraryDialog dialog;
    buildByStress(dialog);
    dialog.previewGroups({0, 1}, 0);
    ASSERT_EQ(dialog.preview()->chartViews().size(), 1u);
    const auto& panel = std::get<charts::CurvePanel>(dialog.preview()->figure().panels[0]);
    EXPECT_EQ(panel.title, "OPEN_JAW trajectory");
    ASSERT_EQ(panel.series.size(), 2u);
    const analysis::VisemeGroup& first = dialog.library().groups[0];
    EXPECT_EQ(panel.series[0].name, first.key + " (n = " + std::to_string(first.n) + ")");
    ASSERT_EQ(panel.series[0].mean.size(), 11u);
    EXPECT_DOUBLE_EQ(panel.series[0].mean[5], first.trajectory[5][0].mean);
    EXPECT_DOUBLE_EQ(panel.series[0].x.back(), 100.0);
}

TEST_F(VisemeLibraryDialogTest, ExportsAreThePipelinesJsonAndCsv) {
    VisemeLibraryDialog dialog;
    buildByStress(dialog);
    dialog.exportJson(*dir / "v.json");
    dialog.exportCsv(*dir / "v.csv");
    const nlohmann::json json = nlohmann::json::parse(read(*dir / "v.json"));
    EXPECT_EQ(json.at("format"), analysis::kVisemeLibraryFormat);
    EXPECT_EQ(json.at("grouping"), "phoneme+stress");
    EXPECT_EQ(json.at("groups").size(), dialog.library().groups.size());
    // The CSV is the pipeline's rows with the synthetic column, as the CLI writes them.
    analysis::VisemeLibraryOptions options;
    options.grouping = analysis::VisemeGrouping::kPhonemeStress;
    const auto rows = analysis::withSyntheticColumn(
        analysis::visemeLibraryCsvRows(analysis::buildVisemeLibrary(*path, options)), false);
    std::istringstream csv(read(*dir / "v.csv"));
    std::string line;
    std::size_t lines = 0;
    while (std::getline(csv, line)) {
        ASSERT_LT(lines, rows.size());
        std::string expected;
        for (std::size_t c = 0; c < rows[lines].size(); ++c)
            expected += (c ? "," : "") + rows[lines][c];
        EXPECT_EQ(line, expected) << "line " << lines + 1;
        ++lines;
    }
    EXPECT_EQ(lines, rows.size());
}

TEST_F(VisemeLibraryDialogTest, WithoutALibraryThereIsNothingToExport) {
    VisemeLibraryDialog dialog;
    EXPECT_FALSE(dialog.build());
    EXPECT_THROW(dialog.exportJson(*dir / "none.json"), schema::Error);
}

TEST_F(VisemeLibraryDialogTest, AQueryWithoutFittedHitsReportsWhy) {
    VisemeLibraryDialog dialog;
    dialog.setCorpus(*path);
    analysis::VisemeLibraryOptions options;
    options.query = "Phoneme == ZH";
    dialog.setOptions(options);
    ASSERT_TRUE(dialog.build());
    ASSERT_TRUE(dialog.waitForResult(60000));
    EXPECT_FALSE(dialog.hasLibrary());
    EXPECT_TRUE(dialog.statusText().contains("Phoneme == ZH")) << dialog.statusText().toStdString();
}

TEST_F(VisemeLibraryDialogTest, ALibraryOfUnmarkedTakesHasNoSyntheticBanner) {
    VisemeLibraryDialog dialog;
    buildByStress(dialog);
    EXPECT_TRUE(dialog.syntheticBanner().isEmpty()) << dialog.syntheticBanner().toStdString();
    dialog.previewGroups({0}, 0);
    EXPECT_TRUE(dialog.preview()->figure().title.empty());
    EXPECT_EQ(std::get<charts::CurvePanel>(dialog.preview()->figure().panels[0]).title,
              "OPEN_JAW trajectory");
}

TEST_F(VisemeLibraryDialogTest, ALibraryOfSynthesisedTakesSaysSoInItsBannerAndPreview) {
    VisemeLibraryDialog dialog;
    buildMarked(dialog);
    EXPECT_TRUE(dialog.syntheticBanner().startsWith(kSyntheticMarker))
        << dialog.syntheticBanner().toStdString();
    EXPECT_TRUE(dialog.syntheticBanner().contains("prosodb synth-mocap"))
        << dialog.syntheticBanner().toStdString();
    dialog.previewGroups({0}, 0);
    const charts::ComparisonFigure& figure = dialog.preview()->figure();
    EXPECT_EQ(figure.title.rfind(kSyntheticMarker, 0), 0u) << figure.title;
    EXPECT_NE(std::get<charts::CurvePanel>(figure.panels[0]).title.find(kSyntheticMarker),
              std::string::npos);
    // Opening another corpus forgets the banner with the library.
    dialog.setCorpus(*path);
    EXPECT_TRUE(dialog.syntheticBanner().isEmpty());
}

TEST_F(VisemeLibraryDialogTest, ExportsOfALibraryOfSynthesisedTakesCarryTheCliSyntheticMark) {
    VisemeLibraryDialog dialog;
    buildMarked(dialog);
    const Exported exported = exportBoth(dialog, "marked");
    ASSERT_TRUE(exported.json.at("synthetic_note").is_string())
        << exported.json.at("synthetic_note").dump();
    const std::string note = exported.json.at("synthetic_note").get<std::string>();
    EXPECT_EQ(note.rfind(analysis::kSyntheticDataMarker, 0), 0u) << note;
    EXPECT_NE(note.find("prosodb synth-mocap"), std::string::npos) << note;
    expectSyntheticColumn(exported.csv, "true");
}

TEST_F(VisemeLibraryDialogTest, ExportsOfALibraryOfUnmarkedTakesSayTheyAreNotSynthetic) {
    VisemeLibraryDialog dialog;
    buildByStress(dialog);
    const Exported exported = exportBoth(dialog, "unmarked");
    ASSERT_TRUE(exported.json.contains("synthetic_note"));
    EXPECT_TRUE(exported.json.at("synthetic_note").is_null())
        << exported.json.at("synthetic_note").dump();
    expectSyntheticColumn(exported.csv, "false");
}

}  // namespace
}  // namespace prosodb::studio
