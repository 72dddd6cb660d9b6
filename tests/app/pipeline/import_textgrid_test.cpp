// tests/app/pipeline/import_textgrid_test.cpp: the ae TextGrids into a corpus with the ae
// hierarchy.
#include "app/pipeline/import_textgrid.h"

#include <fstream>

#include <gtest/gtest.h>

#include "app/pipeline/export_textgrid.h"
#include "app/pipeline/import_emudb.h"
#include "db/corpus.h"
#include "db/hierarchy_store.h"
#include "db/session_store.h"
#include "importers/emudb.h"
#include "schema/error.h"
#include "tests/support/temp_dir.h"

namespace prosodb {
namespace {

namespace fs = std::filesystem;

const char* kBundles[] = {"msajc003", "msajc010", "msajc012", "msajc015",
                          "msajc022", "msajc023", "msajc057"};

class TextGridImportTest : public ::testing::Test {
protected:
    db::Corpus aeCorpus(const fs::path& ae) {
        db::CreateOptions create;
        create.hierarchy = importers::readEmuDbConfig(ae / "ae_DBconfig.json").hierarchy;
        return db::Corpus::create(dir / "c.prosodb", create);
    }
    pipeline::TextGridImportOptions withAudio(const fs::path& ae) {
        pipeline::TextGridImportOptions options;
        for (const char* b : kBundles)
            options.audio.push_back(ae / "0000_ses" / (std::string(b) + "_bndl") /
                                    (std::string(b) + ".wav"));
        return options;
    }
    testing::TempDir dir;
};

TEST_F(TextGridImportTest, AeTextGridsGiveTheEmuDbsPhoneticSegments) {
    PROSODB_SHARED_FILE(ae, "emu-ae/ae_emuDB");
    PROSODB_SHARED_FILE(legacy, "emu-ae-legacy");
    db::Corpus corpus = aeCorpus(ae);
    std::vector<fs::path> grids;
    for (const char* b : kBundles) grids.push_back(legacy / (std::string(b) + ".TextGrid"));
    const auto summary = pipeline::importTextGrids(corpus, grids, withAudio(ae));
    EXPECT_EQ(summary.bundles, 7u);
    const schema::HierarchyDef def = corpus.hierarchy().definitions();
    std::size_t compared = 0;
    for (const char* b : kBundles) {
        const auto bundle = corpus.sessions().findBundle("0000", b);
        ASSERT_TRUE(bundle);
        const auto mine = corpus.hierarchy().items(bundle->id, "Phonetic");
        const auto emu = importers::readEmuAnnotation(
            ae / "0000_ses" / (std::string(b) + "_bndl") / (std::string(b) + "_annot.json"), def);
        std::vector<const schema::Item*> theirs;
        for (const auto& item : emu.annotation.items) {
            if (item.level == "Phonetic") theirs.push_back(&item);
        }
        ASSERT_EQ(mine.size(), theirs.size()) << b;
        for (std::size_t i = 0; i < mine.size(); ++i, ++compared) {
            EXPECT_EQ(mine[i].sampleStart, theirs[i]->sampleStart) << b << " segment " << i;
            EXPECT_EQ(mine[i].sampleDur, theirs[i]->sampleDur) << b << " segment " << i;
            EXPECT_EQ(*mine[i].label("Phonetic"), *theirs[i]->label("Phonetic"))
                << b << " segment " << i;
        }
    }
    EXPECT_EQ(compared, 253u);
}

TEST_F(TextGridImportTest, PhonesAreLinkedToTheWordContainingTheirMidpoint) {
    PROSODB_SHARED_FILE(ae, "emu-ae/ae_emuDB");
    PROSODB_SHARED_FILE(grid, "emu-ae-legacy/msajc003.TextGrid");
    db::Corpus corpus = aeCorpus(ae);
    pipeline::importTextGrids(corpus, {grid}, withAudio(ae));
    const auto bundle = corpus.sessions().findBundle("0000", "msajc003");
    const auto words = corpus.hierarchy().items(bundle->id, "Word");
    ASSERT_FALSE(words.empty());
    EXPECT_EQ(*words[0].label("Text"), "amongst");
    EXPECT_EQ(*words[0].label("Accent"), "S");
    const auto phonemes = corpus.hierarchy().descendants(bundle->id, words[0].localId, "Phoneme");
    std::string labels;
    for (const auto& p : corpus.hierarchy().items(bundle->id, "Phoneme")) {
        for (auto id : phonemes) {
            if (id == p.localId) labels += *p.label("Phoneme") + " ";
        }
    }
    EXPECT_EQ(labels, "V m V N s t ");
    EXPECT_EQ(words[0].derivedStart, 3749);
}

TEST_F(TextGridImportTest, OverlappingTextGridLeavesTheCorpusUnchanged) {
    PROSODB_SHARED_FILE(ae, "emu-ae/ae_emuDB");
    PROSODB_SHARED_FILE(legacy, "emu-ae-legacy");
    db::Corpus corpus = aeCorpus(ae);
    std::ifstream in(legacy / "msajc010.TextGrid");
    std::string text((std::istreambuf_iterator<char>(in)), {});
    const std::size_t second = text.find("intervals [2]:");
    ASSERT_NE(second, std::string::npos);
    const std::size_t xmin = text.find("xmin = ", second);
    // The first tier's second interval now starts before the first one ends.
    text.replace(xmin, text.find('\n', xmin) - xmin, "xmin = 0.0001 ");
    std::ofstream(dir / "msajc010.TextGrid") << text;
    EXPECT_THROW(
        pipeline::importTextGrids(corpus, {legacy / "msajc003.TextGrid", dir / "msajc010.TextGrid"},
                                  withAudio(ae)),
        schema::Error);
    EXPECT_TRUE(corpus.sessions().bundles().empty());
}

TEST_F(TextGridImportTest, ProgressIsToldOfEachFileAndWhatItThrowsRollsTheImportBack) {
    PROSODB_SHARED_FILE(ae, "emu-ae/ae_emuDB");
    PROSODB_SHARED_FILE(legacy, "emu-ae-legacy");
    db::Corpus corpus = aeCorpus(ae);
    const std::vector<fs::path> files{legacy / "msajc003.TextGrid", legacy / "msajc010.TextGrid"};
    std::vector<std::size_t> done;
    struct Stop {};
    EXPECT_THROW(
        pipeline::importTextGrids(corpus, files, withAudio(ae),
                                  [&](std::size_t n, std::size_t total, const std::string& file) {
                                      EXPECT_EQ(total, 2u);
                                      EXPECT_EQ(file, files[n - 1].string());
                                      done.push_back(n);
                                      if (n == 2) throw Stop{};
                                  }),
        Stop);
    EXPECT_EQ(done, (std::vector<std::size_t>{1, 2}));
    EXPECT_TRUE(corpus.sessions().bundles().empty());
}

TEST_F(TextGridImportTest, TierMappedToAnUnknownLevelIsRefused) {
    PROSODB_SHARED_FILE(ae, "emu-ae/ae_emuDB");
    PROSODB_SHARED_FILE(grid, "emu-ae-legacy/msajc003.TextGrid");
    db::Corpus corpus = aeCorpus(ae);
    auto options = withAudio(ae);
    options.tierMap = {"Phonetic=Phones"};
    EXPECT_THROW(pipeline::importTextGrids(corpus, {grid}, options), schema::Error);
}

// Word times are not compared: words sharing a phone (MANY_TO_MANY) are clipped apart in a tier.
TEST_F(TextGridImportTest, ExportedTextGridsReimportWithTheSameSegmentsEventsAndWordLabels) {
    PROSODB_SHARED_FILE(ae, "emu-ae/ae_emuDB");
    db::Corpus source = db::Corpus::create(dir / "src.prosodb");
    pipeline::importEmuDb(source, ae, {false, false});
    EXPECT_EQ(pipeline::exportTextGrids(source, dir / "grids"), 7u);
    db::Corpus target = aeCorpus(ae);
    std::vector<fs::path> grids;
    for (const char* b : kBundles) grids.push_back(dir / "grids" / (std::string(b) + ".TextGrid"));
    pipeline::importTextGrids(target, grids, withAudio(ae));
    for (const char* b : kBundles) {
        const auto x = source.sessions().findBundle("0000", b);
        const auto y = target.sessions().findBundle("0000", b);
        for (const char* level : {"Phonetic", "Tone", "Word"}) {
            const auto a = source.hierarchy().items(x->id, level);
            const auto c = target.hierarchy().items(y->id, level);
            ASSERT_EQ(a.size(), c.size()) << b << " " << level;
            for (std::size_t i = 0; i < a.size(); ++i) {
                EXPECT_EQ(a[i].sampleStart, c[i].sampleStart) << b << " " << level << " " << i;
                EXPECT_EQ(a[i].sampleDur, c[i].sampleDur) << b << " " << level << " " << i;
                EXPECT_EQ(a[i].samplePoint, c[i].samplePoint) << b << " " << level << " " << i;
                EXPECT_EQ(*a[i].label(level), *c[i].label(level)) << b << " " << level << " " << i;
            }
        }
    }
}

}  // namespace
}  // namespace prosodb
