// tests/app/pipeline/import_emudb_test.cpp: the ae emuDB into a corpus, out again and back, and
// refusals.
#include "app/pipeline/import_emudb.h"

#include <filesystem>
#include <fstream>
#include <map>

#include <gtest/gtest.h>

#include "app/pipeline/export_emudb.h"
#include "db/corpus.h"
#include "db/hierarchy_store.h"
#include "db/session_store.h"
#include "db/track_store.h"
#include "schema/error.h"
#include "tests/support/cli_runner.h"
#include "tests/support/temp_dir.h"

namespace prosodb {
namespace {

namespace fs = std::filesystem;
using schema::Error;

const char* kAe = "emu-ae/ae_emuDB";

class EmuDbImportTest : public ::testing::Test {
protected:
    db::Corpus newCorpus(const std::string& name) { return db::Corpus::create(dir / name); }
    // A writable copy of the ae emuDB, for tests that damage it.
    fs::path copyOfAe(const fs::path& ae) {
        const fs::path copy = dir / "copy" / "ae_emuDB";
        fs::create_directories(copy.parent_path());
        fs::copy(ae, copy, fs::copy_options::recursive);
        return copy;
    }
    static std::size_t linkCount(db::Corpus& corpus) {
        std::size_t n = 0;
        for (const auto& b : corpus.sessions().bundles())
            n += corpus.hierarchy().readAnnotation(b.id).links.size();
        return n;
    }

    testing::TempDir dir;
};

std::map<std::string, std::int64_t> countsOf(db::Corpus& corpus) {
    std::map<std::string, std::int64_t> out;
    for (const auto& c : corpus.hierarchy().itemCounts()) out[c.level] = c.items;
    return out;
}

void expectSameAnnotation(const schema::Annotation& a,
                          const schema::Annotation& b,
                          const std::string& bundle) {
    ASSERT_EQ(a.items.size(), b.items.size()) << bundle;
    for (std::size_t i = 0; i < a.items.size(); ++i) {
        const schema::Item& x = a.items[i];
        const schema::Item& y = b.items[i];
        EXPECT_EQ(x.localId, y.localId) << bundle;
        EXPECT_EQ(x.level, y.level) << bundle;
        EXPECT_EQ(x.seqIdx, y.seqIdx) << bundle;
        EXPECT_EQ(x.sampleStart, y.sampleStart) << bundle << " id " << x.localId;
        EXPECT_EQ(x.sampleDur, y.sampleDur) << bundle << " id " << x.localId;
        EXPECT_EQ(x.samplePoint, y.samplePoint) << bundle << " id " << x.localId;
        EXPECT_EQ(x.derivedStart, y.derivedStart) << bundle << " id " << x.localId;
        EXPECT_EQ(x.derivedEnd, y.derivedEnd) << bundle << " id " << x.localId;
        ASSERT_EQ(x.labels.size(), y.labels.size()) << bundle << " id " << x.localId;
        for (std::size_t k = 0; k < x.labels.size(); ++k) {
            EXPECT_EQ(x.labels[k].attribute, y.labels[k].attribute);
            EXPECT_EQ(x.labels[k].value, y.labels[k].value);
        }
    }
    ASSERT_EQ(a.links.size(), b.links.size()) << bundle;
    for (std::size_t i = 0; i < a.links.size(); ++i) {
        EXPECT_EQ(a.links[i].fromId, b.links[i].fromId);
        EXPECT_EQ(a.links[i].toId, b.links[i].toId);
    }
}

TEST_F(EmuDbImportTest, AeGivesOneSessionSevenBundlesAndTheIssuesCounts) {
    PROSODB_SHARED_FILE(ae, kAe);
    db::Corpus corpus = newCorpus("c.prosodb");
    const auto summary = pipeline::importEmuDb(corpus, ae);
    EXPECT_TRUE(summary.hierarchyReplaced);
    EXPECT_EQ(corpus.sessions().sessions().size(), 1u);
    EXPECT_EQ(corpus.sessions().bundles().size(), 7u);
    const std::map<std::string, std::int64_t> expected{
        {"Utterance", 7}, {"Intonational", 7}, {"Intermediate", 18}, {"Word", 54}, {"Syllable", 83},
        {"Phoneme", 223}, {"Phonetic", 253},   {"Tone", 54},         {"Foot", 37}};
    EXPECT_EQ(countsOf(corpus), expected);
    EXPECT_EQ(linkCount(corpus), 785u);
    EXPECT_EQ(summary.links, 785u);
}

TEST_F(EmuDbImportTest, ItemsKeepTheirIdsLabelsAndSamplePositions) {
    PROSODB_SHARED_FILE(ae, kAe);
    db::Corpus corpus = newCorpus("c.prosodb");
    pipeline::importEmuDb(corpus, ae);
    const auto bundle = corpus.sessions().findBundle("0000", "msajc003");
    ASSERT_TRUE(bundle);
    const auto phones = corpus.hierarchy().items(bundle->id, "Phonetic");
    ASSERT_FALSE(phones.empty());
    EXPECT_EQ(phones[0].localId, 147);
    EXPECT_EQ(phones[0].sampleStart, 3749);
    EXPECT_EQ(phones[0].sampleDur, 1389);
    EXPECT_EQ(*phones[0].label("Phonetic"), "V");
    const auto words = corpus.hierarchy().items(bundle->id, "Word");
    EXPECT_EQ(*words[0].label("Text"), "amongst");
    EXPECT_EQ(words[0].derivedStart, 3749);
    const auto phonemes = corpus.hierarchy().descendants(bundle->id, 2, "Phoneme");
    EXPECT_EQ(phonemes, (std::vector<std::int64_t>{114, 115, 116, 117, 118, 119}));
}

TEST_F(EmuDbImportTest, EmptyCorpusTakesTheEmuDbHierarchyWithLabelGroups) {
    PROSODB_SHARED_FILE(ae, kAe);
    db::Corpus corpus = newCorpus("c.prosodb");
    pipeline::importEmuDb(corpus, ae);
    const schema::HierarchyDef def = corpus.hierarchy().definitions();
    ASSERT_EQ(def.levels.size(), 9u);
    EXPECT_EQ(def.links.size(), 9u);
    const schema::LevelDef* phonetic = def.findLevel("Phonetic");
    ASSERT_NE(phonetic, nullptr);
    EXPECT_EQ(phonetic->attributes[0].labelGroups.size(), 6u);
    EXPECT_EQ(def.findLevel("Phrase"), nullptr);
}

TEST_F(EmuDbImportTest, SsffFilesBecomeTracksWithTheirValues) {
    PROSODB_SHARED_FILE(ae, kAe);
    db::Corpus corpus = newCorpus("c.prosodb");
    const auto summary = pipeline::importEmuDb(corpus, ae);
    EXPECT_EQ(summary.tracks, 35u);  // 7 bundles × (dft + fms's rms, gain, fm, bw).
    const auto bundle = corpus.sessions().findBundle("0000", "msajc003");
    const auto fm = corpus.tracks().find(bundle->id, "fm");
    ASSERT_TRUE(fm);
    EXPECT_EQ(fm->frames(), 581);
    EXPECT_EQ(fm->columns, 4);
    EXPECT_DOUBLE_EQ(fm->frameRate, 200.0);
    EXPECT_DOUBLE_EQ(fm->startTime, 0.0025);
    EXPECT_DOUBLE_EQ(fm->values[1], 1042.0);
    EXPECT_TRUE(corpus.tracks().find(bundle->id, "fms.rms"));
}

TEST_F(EmuDbImportTest, ExportThenReimportGivesTheSameCorpusItemForItem) {
    PROSODB_SHARED_FILE(ae, kAe);
    db::Corpus first = newCorpus("a.prosodb");
    pipeline::importEmuDb(first, ae);
    const auto exported = pipeline::exportEmuDb(first, dir / "out" / "ae_emuDB");
    EXPECT_EQ(exported.bundles, 7u);
    db::Corpus second = newCorpus("b.prosodb");
    pipeline::importEmuDb(second, exported.folder);
    EXPECT_EQ(countsOf(first), countsOf(second));
    const auto bundlesA = first.sessions().bundles();
    const auto bundlesB = second.sessions().bundles();
    ASSERT_EQ(bundlesA.size(), bundlesB.size());
    for (std::size_t i = 0; i < bundlesA.size(); ++i) {
        EXPECT_EQ(bundlesA[i].name, bundlesB[i].name);
        EXPECT_EQ(bundlesA[i].media.sha256, bundlesB[i].media.sha256);
        expectSameAnnotation(first.hierarchy().readAnnotation(bundlesA[i].id),
                             second.hierarchy().readAnnotation(bundlesB[i].id), bundlesA[i].name);
        const auto tracksA = first.tracks().list(bundlesA[i].id);
        ASSERT_EQ(tracksA.size(), second.tracks().list(bundlesB[i].id).size());
        for (const auto& t : tracksA) {
            const auto a = first.tracks().find(bundlesA[i].id, t.name);
            const auto b = second.tracks().find(bundlesB[i].id, t.name);
            ASSERT_TRUE(b) << t.name;
            EXPECT_EQ(a->values, b->values) << t.name;
            EXPECT_EQ(a->valueType, b->valueType) << t.name;
        }
    }
}

TEST_F(EmuDbImportTest, ExportedSsffFileKeepsTheOriginalRecords) {
    PROSODB_SHARED_FILE(ae, kAe);
    db::Corpus corpus = newCorpus("a.prosodb");
    pipeline::importEmuDb(corpus, ae);
    const auto exported = pipeline::exportEmuDb(corpus, dir / "out");
    EXPECT_EQ(exported.folder.filename(), "a_emuDB");
    auto bytes = [](const fs::path& p) {
        std::ifstream in(p, std::ios::binary);
        return std::vector<char>((std::istreambuf_iterator<char>(in)), {});
    };
    const auto original = bytes(ae / "0000_ses/msajc003_bndl/msajc003.fms");
    const auto written = bytes(exported.folder / "0000_ses/msajc003_bndl/msajc003.fms");
    const std::size_t data = 581u * 10u * 8u;
    ASSERT_GE(written.size(), data);
    EXPECT_TRUE(std::equal(written.end() - data, written.end(), original.end() - data));
    EXPECT_TRUE(fs::exists(exported.folder / "a_DBconfig.json"));
}

TEST_F(EmuDbImportTest, ExportIntoAFolderThatIsNotEmptyIsRefused) {
    PROSODB_SHARED_FILE(ae, kAe);
    db::Corpus corpus = newCorpus("a.prosodb");
    fs::create_directories(dir / "x_emuDB");
    std::ofstream(dir / "x_emuDB" / "keep.txt") << "x";
    EXPECT_THROW(pipeline::exportEmuDb(corpus, dir / "x_emuDB"), Error);
}

TEST_F(EmuDbImportTest, LinkToAMissingIdLeavesTheCorpusUnchanged) {
    PROSODB_SHARED_FILE(ae, kAe);
    const fs::path copy = copyOfAe(ae);
    const fs::path annot = copy / "0000_ses/msajc057_bndl/msajc057_annot.json";
    std::ifstream in(annot);
    std::string text((std::istreambuf_iterator<char>(in)), {});
    in.close();
    const std::size_t at = text.find("\"toID\":");
    ASSERT_NE(at, std::string::npos);
    const std::size_t end = text.find_first_of(",}", at);
    text.replace(at, end - at, "\"toID\": 999999");
    std::ofstream(annot, std::ios::trunc) << text;

    db::Corpus corpus = newCorpus("c.prosodb");
    try {
        pipeline::importEmuDb(corpus, copy);
        FAIL() << "import succeeded";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("msajc057_annot.json: links[0]: links to id 999999"),
                  std::string::npos)
            << e.what();
    }
    EXPECT_TRUE(corpus.sessions().bundles().empty());
    EXPECT_TRUE(corpus.sessions().sessions().empty());
    EXPECT_NE(corpus.hierarchy().definitions().findLevel("Phrase"),
              nullptr);  // Still the thesis's hierarchy.
}

TEST_F(EmuDbImportTest, ImportingTheSameEmuDbTwiceIsRefusedAndChangesNothing) {
    PROSODB_SHARED_FILE(ae, kAe);
    db::Corpus corpus = newCorpus("c.prosodb");
    pipeline::importEmuDb(corpus, ae);
    EXPECT_THROW(pipeline::importEmuDb(corpus, ae), Error);
    EXPECT_EQ(corpus.sessions().bundles().size(), 7u);
    EXPECT_EQ(countsOf(corpus).at("Phonetic"), 253);
}

TEST_F(EmuDbImportTest, CorpusWithItemsOfAnotherHierarchyRefusesTheEmuDb) {
    PROSODB_SHARED_FILE(ae, kAe);
    db::Corpus corpus = newCorpus("c.prosodb");
    pipeline::importEmuDb(corpus, ae);
    const fs::path copy = copyOfAe(ae);
    const fs::path config = copy / "ae_DBconfig.json";
    std::ifstream in(config);
    std::string text((std::istreambuf_iterator<char>(in)), {});
    in.close();
    for (std::size_t at = text.find("\"Tone\""); at != std::string::npos;
         at = text.find("\"Tone\"", at)) {
        text.replace(at, 6, "\"Tones\"");
    }
    std::ofstream(config, std::ios::trunc) << text;
    try {
        pipeline::importEmuDb(corpus, copy);
        FAIL() << "import succeeded";
    } catch (const Error& e) {
        EXPECT_EQ(e.kind(), schema::ErrorKind::kConflict) << e.what();
    }
}

TEST_F(EmuDbImportTest, CliImportsAeAndReportsTheCounts) {
    PROSODB_SHARED_FILE(ae, kAe);
    const std::string corpus = (dir / "c.prosodb").string();
    ASSERT_EQ(testing::runCli({"init", corpus}).exitCode, 0);
    const auto r = testing::runCli({"import", "emudb", corpus, ae.string()});
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.err.find("imported 7 bundles in 1 sessions: 736 items, 785 links, 35 tracks"),
              std::string::npos)
        << r.err;
}

TEST_F(EmuDbImportTest, CliRefusesAFolderThatIsNotAnEmuDbWithExitOne) {
    const std::string corpus = (dir / "c.prosodb").string();
    ASSERT_EQ(testing::runCli({"init", corpus}).exitCode, 0);
    fs::create_directories(dir / "empty");
    const auto r = testing::runCli({"import", "emudb", corpus, (dir / "empty").string()});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("prosodb: error: "), std::string::npos);
    EXPECT_NE(r.err.find("not an emuDB"), std::string::npos) << r.err;
}

TEST_F(EmuDbImportTest, CliExportWritesAnEmuDbFolder) {
    PROSODB_SHARED_FILE(ae, kAe);
    const std::string corpus = (dir / "c.prosodb").string();
    ASSERT_EQ(testing::runCli({"init", corpus}).exitCode, 0);
    ASSERT_EQ(testing::runCli({"import", "emudb", corpus, ae.string()}).exitCode, 0);
    const auto r = testing::runCli({"export", "emudb", corpus, (dir / "ae_emuDB").string()});
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_TRUE(fs::exists(dir / "ae_emuDB" / "ae_DBconfig.json"));
    EXPECT_TRUE(
        fs::exists(dir / "ae_emuDB" / "0000_ses" / "msajc010_bndl" / "msajc010_annot.json"));
}

}  // namespace
}  // namespace prosodb
