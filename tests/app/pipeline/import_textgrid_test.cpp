// tests/app/pipeline/import_textgrid_test.cpp: the ae TextGrids into a corpus with the ae
// hierarchy.
#include "app/pipeline/import_textgrid.h"

#include <algorithm>
#include <fstream>

#include <gtest/gtest.h>

#include "app/pipeline/export_textgrid.h"
#include "app/pipeline/import_emudb.h"
#include "db/corpus.h"
#include "db/hierarchy_store.h"
#include "db/session_store.h"
#include "importers/emudb.h"
#include "importers/textgrid.h"
#include "schema/error.h"
#include "tests/support/signals.h"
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

// --create-levels: TextGrids of any shape into a corpus without levels for their tiers.
class TextGridShapesTest : public ::testing::Test {
protected:
    // A corpus with no levels, and the fixture copied beside 16 kHz silence of `seconds`.
    fs::path fixture(const std::string& name, double seconds) {
        fs::copy_file(fs::path(PROSODB_FIXTURES) / (name + ".TextGrid"),
                      dir / (name + ".TextGrid"));
        testing::writeAudio(dir / (name + ".wav"),
                            std::vector<float>(static_cast<std::size_t>(seconds * 16000), 0.0f),
                            16000, 1);
        return dir / (name + ".TextGrid");
    }
    db::Corpus emptyCorpus() {
        db::CreateOptions create;
        create.hierarchy = {};
        return db::Corpus::create(dir / "c.prosodb", create);
    }

    // Adjacent empty intervals read as one gap, which is how they come back; so does a gap
    // between two intervals (emuR's TextGrids, such as ae's, leave some).
    static std::vector<importers::TextGridInterval> merged(const importers::TextGridTier& t) {
        std::vector<importers::TextGridInterval> out;
        for (const auto& iv : t.intervals) {
            if (!out.empty() && iv.xmin > out.back().xmax) {
                if (out.back().text.empty()) {
                    out.back().xmax = iv.xmin;
                } else {
                    out.push_back({out.back().xmax, iv.xmin, ""});
                }
            }
            if (!out.empty() && out.back().text.empty() && iv.text.empty()) {
                out.back().xmax = iv.xmax;
            } else {
                out.push_back(iv);
            }
        }
        return out;
    }

    // Every tier of `source` is in `exported` under `names[i]`, the same within one sample.
    static void expectTiersCameBack(const importers::TextGrid& source,
                                    const importers::TextGrid& exported,
                                    const std::vector<std::string>& names,
                                    double rate) {
        const double tolerance = 1.0 / rate;
        ASSERT_EQ(names.size(), source.tiers.size());
        for (std::size_t i = 0; i < source.tiers.size(); ++i) {
            const importers::TextGridTier& in = source.tiers[i];
            const auto out = std::find_if(exported.tiers.begin(), exported.tiers.end(),
                                          [&](const auto& t) { return t.name == names[i]; });
            ASSERT_NE(out, exported.tiers.end()) << names[i];
            ASSERT_EQ(out->interval, in.interval) << names[i];
            const auto a = merged(in);
            const auto b = merged(*out);
            ASSERT_EQ(a.size(), b.size()) << in.name;
            for (std::size_t k = 0; k < a.size(); ++k) {
                EXPECT_NEAR(a[k].xmin, b[k].xmin, tolerance) << in.name << " interval " << k;
                EXPECT_NEAR(a[k].xmax, b[k].xmax, tolerance) << in.name << " interval " << k;
                EXPECT_EQ(a[k].text, b[k].text) << in.name << " interval " << k;
            }
            ASSERT_EQ(in.points.size(), out->points.size()) << in.name;
            for (std::size_t k = 0; k < in.points.size(); ++k) {
                EXPECT_NEAR(in.points[k].time, out->points[k].time, tolerance) << in.name;
                EXPECT_EQ(in.points[k].mark, out->points[k].mark) << in.name;
            }
        }
    }

    testing::TempDir dir;
};

TEST_F(TextGridShapesTest, TiersWithoutALevelAreAnErrorNamingThemAndTheFlagAndNothingComesIn) {
    const fs::path grid = fixture("tier_shapes", 1.5);
    db::Corpus corpus = emptyCorpus();
    try {
        pipeline::importTextGrids(corpus, {grid}, {});
        FAIL() << "expected a refusal";
    } catch (const schema::Error& e) {
        EXPECT_EQ(e.kind(), schema::ErrorKind::kInvalidArgument);
        const std::string m = e.what();
        EXPECT_NE(m.find("tiers \"phone\", \"tones\", \"Speaker 1\" match no level"),
                  std::string::npos)
            << m;
        EXPECT_NE(m.find("--create-levels"), std::string::npos) << m;
    }
    EXPECT_TRUE(corpus.sessions().bundles().empty());
    EXPECT_TRUE(corpus.hierarchy().definitions().levels.empty());
}

TEST_F(TextGridShapesTest, CreateLevelsMakesASegmentOrEventLevelPerTierWithUniqueNames) {
    const fs::path grid = fixture("tier_shapes", 1.5);
    db::Corpus corpus = emptyCorpus();
    pipeline::TextGridImportOptions options;
    options.createLevels = true;
    const auto summary = pipeline::importTextGrids(corpus, {grid}, options);
    const schema::HierarchyDef def = corpus.hierarchy().definitions();
    ASSERT_EQ(def.levels.size(), 4u);
    EXPECT_EQ(summary.createdLevels.size(), 4u);
    const std::vector<std::pair<std::string, schema::LevelType>> expected{
        {"phone", schema::LevelType::kSegment},
        {"tones", schema::LevelType::kEvent},
        {"phone_2", schema::LevelType::kSegment},
        {"Speaker_1", schema::LevelType::kSegment}};
    for (std::size_t i = 0; i < expected.size(); ++i) {
        EXPECT_EQ(def.levels[i].name, expected[i].first);
        EXPECT_EQ(def.levels[i].type, expected[i].second);
    }
    const auto bundle = corpus.sessions().findBundle("0000", "tier_shapes");
    ASSERT_TRUE(bundle);
    const auto phones = corpus.hierarchy().items(bundle->id, "phone");
    ASSERT_EQ(phones.size(), 4u);
    EXPECT_EQ(*phones[0].sampleStart, 1600);  // 0.1 s at 16 kHz.
    EXPECT_EQ(*phones[0].sampleDur, 4000 - 1600 - 1);
    EXPECT_EQ(corpus.hierarchy().items(bundle->id, "tones").size(), 2u);
    EXPECT_EQ(*corpus.hierarchy().items(bundle->id, "phone_2")[1].label("phone_2"), "l@U");
    // A second import finds the levels the first made; no new ones.
    const auto again = pipeline::importTextGrids(corpus, {grid}, {});
    EXPECT_TRUE(again.createdLevels.empty());
    EXPECT_EQ(again.items, summary.items);
}

TEST_F(TextGridShapesTest, AnExportedTextGridIsTierByTierTheOneThatCameIn) {
    const fs::path shapes = fixture("tier_shapes", 1.5);
    const fs::path elan = fixture("elan_export", 2.0);
    db::Corpus corpus = emptyCorpus();
    pipeline::TextGridImportOptions options;
    options.createLevels = true;
    pipeline::importTextGrids(corpus, {shapes, elan}, options);
    ASSERT_EQ(pipeline::exportTextGrids(corpus, dir / "out"), 2u);
    expectTiersCameBack(importers::readTextGrid(shapes),
                        importers::readTextGrid(dir / "out" / "tier_shapes.TextGrid"),
                        {"phone", "tones", "phone_2", "Speaker_1"}, 16000);
    expectTiersCameBack(importers::readTextGrid(elan),
                        importers::readTextGrid(dir / "out" / "elan_export.TextGrid"),
                        {"utterance@S1", "words@S1", "gloss"}, 16000);
}

TEST_F(TextGridShapesTest, TheAeTextGridsComeBackTierByTierThroughLevelsOfTheirOwn) {
    PROSODB_SHARED_FILE(ae, "emu-ae/ae_emuDB");
    PROSODB_SHARED_FILE(legacy, "emu-ae-legacy");
    db::Corpus corpus = emptyCorpus();
    pipeline::TextGridImportOptions options;
    options.createLevels = true;
    std::vector<fs::path> grids;
    for (const char* b : kBundles) {
        grids.push_back(legacy / (std::string(b) + ".TextGrid"));
        options.audio.push_back(ae / "0000_ses" / (std::string(b) + "_bndl") /
                                (std::string(b) + ".wav"));
    }
    const auto summary = pipeline::importTextGrids(corpus, grids, options);
    EXPECT_EQ(summary.bundles, 7u);
    const schema::HierarchyDef def = corpus.hierarchy().definitions();
    const schema::LevelDef* tone = def.findLevel("Tone");
    ASSERT_TRUE(tone);
    EXPECT_EQ(tone->type, schema::LevelType::kEvent);
    ASSERT_EQ(pipeline::exportTextGrids(corpus, dir / "out"), 7u);
    for (const fs::path& g : grids) {
        const importers::TextGrid source = importers::readTextGrid(g);
        std::vector<std::string> names;
        for (const auto& t : source.tiers) names.push_back(t.name);
        SCOPED_TRACE(g.string());
        expectTiersCameBack(source, importers::readTextGrid(dir / "out" / g.filename()), names,
                            20000);
    }
}

}  // namespace
}  // namespace prosodb
