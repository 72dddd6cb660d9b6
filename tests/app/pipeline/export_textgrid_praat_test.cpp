// tests/app/pipeline/export_textgrid_praat_test.cpp: TextGrids we export, opened and saved again by
// Praat, re-import identically.
#include <gtest/gtest.h>

#include "app/pipeline/export_textgrid.h"
#include "app/pipeline/import_emudb.h"
#include "app/pipeline/import_textgrid.h"
#include "db/corpus.h"
#include "db/hierarchy_store.h"
#include "db/session_store.h"
#include "importers/emudb.h"
#include "tests/support/praat.h"
#include "tests/support/temp_dir.h"

namespace prosodb {
namespace {

namespace fs = std::filesystem;

const char* kPraatBundles[] = {"msajc003", "msajc010", "msajc012", "msajc015",
                               "msajc022", "msajc023", "msajc057"};

// Everything an import stores for a bundle, in a form gtest can compare and print.
std::vector<std::string> describe(db::Corpus& corpus, const std::string& bundle) {
    const auto b = corpus.sessions().findBundle("0000", bundle);
    std::vector<std::string> out;
    if (!b) return {"no bundle " + bundle};
    const schema::Annotation a = corpus.hierarchy().readAnnotation(b->id);
    auto opt = [](const std::optional<std::int64_t>& v) {
        return v ? std::to_string(*v) : std::string("-");
    };
    for (const auto& item : a.items) {
        std::string line = item.level + " #" + std::to_string(item.localId) + " seq " +
                           std::to_string(item.seqIdx) + " @" + opt(item.sampleStart) + "+" +
                           opt(item.sampleDur) + " ^" + opt(item.samplePoint);
        for (const auto& l : item.labels) line += " " + l.attribute + "=" + l.value;
        out.push_back(line);
    }
    for (const auto& link : a.links)
        out.push_back("link " + std::to_string(link.fromId) + "->" + std::to_string(link.toId));
    return out;
}

TEST(TextGridPraatTest, PraatsResavedTextGridsReimportIdentically) {
    PROSODB_REQUIRE_PRAAT(praat);
    PROSODB_SHARED_FILE(ae, "emu-ae/ae_emuDB");
    testing::TempDir dir;
    {
        db::Corpus source = db::Corpus::create(dir / "src.prosodb");
        pipeline::importEmuDb(source, ae, {false, false});
        ASSERT_EQ(pipeline::exportTextGrids(source, dir / "ours"), 7u);
    }
    fs::create_directories(dir / "praat");
    std::string script;
    for (const char* b : kPraatBundles) {
        const std::string name = std::string(b) + ".TextGrid";
        script += "Read from file: " + testing::praatQuoted(dir / "ours" / name) + "\n";
        script += "Save as text file: " + testing::praatQuoted(dir / "praat" / name) + "\nRemove\n";
    }
    script += "writeFileLine: out$, \"7\"\n";
    ASSERT_EQ(testing::runPraatTable(praat, script, dir.path()),
              (std::vector<std::vector<double>>{{7}}));

    auto reimport = [&](const std::string& folder) {
        db::CreateOptions create;
        create.hierarchy = importers::readEmuDbConfig(ae / "ae_DBconfig.json").hierarchy;
        db::Corpus corpus = db::Corpus::create(dir / (folder + ".prosodb"), create);
        pipeline::TextGridImportOptions options;
        std::vector<fs::path> grids;
        for (const char* b : kPraatBundles) {
            options.audio.push_back(ae / "0000_ses" / (std::string(b) + "_bndl") /
                                    (std::string(b) + ".wav"));
            grids.push_back(dir / folder / (std::string(b) + ".TextGrid"));
        }
        pipeline::importTextGrids(corpus, grids, options);
        return corpus;
    };
    db::Corpus ours = reimport("ours");
    db::Corpus praats = reimport("praat");
    std::size_t lines = 0;
    for (const char* b : kPraatBundles) {
        const auto expected = describe(ours, b);
        EXPECT_EQ(describe(praats, b), expected) << b;
        lines += expected.size();
    }
    EXPECT_GT(lines, 1000u);  // Items and links of all seven bundles were compared.
}

}  // namespace
}  // namespace prosodb
