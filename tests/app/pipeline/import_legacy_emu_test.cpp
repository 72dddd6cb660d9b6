// tests/app/pipeline/import_legacy_emu_test.cpp: the ae legacy EMU files against the ae emuDB item
// by item and query by query; the thesis's a01 files; lab import and export; refusals that leave
// the corpus as it was.
#include "app/pipeline/import_legacy_emu.h"

#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include <gtest/gtest.h>

#include "app/pipeline/export_lab.h"
#include "app/pipeline/import_audio.h"
#include "app/pipeline/import_emudb.h"
#include "app/pipeline/import_lab.h"
#include "db/corpus.h"
#include "db/eql/query_engine.h"
#include "db/hierarchy_store.h"
#include "db/session_store.h"
#include "db/track_store.h"
#include "importers/lab_file.h"
#include "schema/error.h"
#include "tests/support/cli_runner.h"
#include "tests/support/signals.h"
#include "tests/support/temp_dir.h"

namespace prosodb {
namespace {

namespace fs = std::filesystem;
using schema::Error;

const fs::path kFixtures = PROSODB_FIXTURES;

std::map<std::string, std::int64_t> itemCountsOf(db::Corpus& corpus) {
    std::map<std::string, std::int64_t> out;
    for (const auto& c : corpus.hierarchy().itemCounts()) out[c.level] = c.items;
    return out;
}

std::string readFileText(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

// Replaces the first occurrence of `from` in a file.
void edit(const fs::path& file, const std::string& from, const std::string& to) {
    std::string text = readFileText(file);
    const std::size_t at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
    testing::writeText(file, text);
}

// The 1-based line of the first line of a file that starts with `prefix`.
int lineOf(const fs::path& file, const std::string& prefix) {
    std::ifstream in(file);
    std::string line;
    for (int n = 1; std::getline(in, line); ++n) {
        if (line.rfind(prefix, 0) == 0) return n;
    }
    return -1;
}

class LegacyImportTest : public ::testing::Test {
protected:
    // The ae emuDB and its legacy files, both imported once per suite.
    static void SetUpTestSuite() {
        const fs::path data = testing::sharedData();
        if (data.empty() || !fs::exists(data / "emu-ae-legacy/ae.tpl") ||
            !fs::exists(data / "emu-ae/ae_emuDB"))
            return;
        s_dir = std::make_unique<testing::TempDir>();
        db::Corpus legacy = db::Corpus::create(*s_dir / "legacy.prosodb");
        pipeline::LegacyEmuImportOptions options;
        options.mediaDirs = {data / "emu-ae/ae_emuDB"};
        s_summary = pipeline::importLegacyEmu(legacy, data / "emu-ae-legacy/ae.tpl", options);
        db::Corpus emu = db::Corpus::create(*s_dir / "emu.prosodb");
        pipeline::importEmuDb(emu, data / "emu-ae/ae_emuDB");
    }
    static void TearDownTestSuite() { s_dir.reset(); }

    void requireAe() {
        if (!s_dir)
            GTEST_SKIP() << "needs ../shared/data/emu-ae-legacy and "
                            "../shared/data/emu-ae/ae_emuDB, which are not there";
    }
    static fs::path legacyFile() { return *s_dir / "legacy.prosodb"; }
    static fs::path emuFile() { return *s_dir / "emu.prosodb"; }

    // A writable copy of the legacy folder, for tests that damage it.
    fs::path copyOfLegacy() {
        const fs::path copy = dir / "legacy";
        fs::copy(testing::sharedData() / "emu-ae-legacy", copy, fs::copy_options::recursive);
        return copy;
    }
    pipeline::LegacyEmuImportOptions aeMedia() const {
        pipeline::LegacyEmuImportOptions options;
        options.mediaDirs = {testing::sharedData() / "emu-ae/ae_emuDB"};
        return options;
    }
    // Imports into a new corpus and expects a kParse at `where`, with nothing stored.
    void expectRefused(const fs::path& tpl, const std::string& where) {
        db::Corpus corpus = db::Corpus::create(dir / "refused.prosodb");
        const schema::HierarchyDef before = corpus.hierarchy().definitions();
        try {
            pipeline::importLegacyEmu(corpus, tpl, aeMedia());
            ADD_FAILURE() << "import did not fail";
        } catch (const Error& e) {
            EXPECT_EQ(e.where(), where) << e.what();
            EXPECT_EQ(e.kind(), schema::ErrorKind::kParse);
        }
        EXPECT_TRUE(corpus.sessions().bundles().empty());
        EXPECT_TRUE(corpus.sessions().sessions().empty());
        EXPECT_EQ(corpus.hierarchy().definitions().levels.size(), before.levels.size());
        EXPECT_EQ(corpus.hierarchy().definitions().levels[1].name, before.levels[1].name);
    }

    static inline std::unique_ptr<testing::TempDir> s_dir;
    static inline pipeline::LegacyEmuImportSummary s_summary;
    testing::TempDir dir;
};

TEST_F(LegacyImportTest, AeLegacyFilesGiveTheIssuesCountsAnd785Links) {
    requireAe();
    db::Corpus corpus = db::Corpus::open(legacyFile(), db::OpenMode::kReadOnly);
    const std::map<std::string, std::int64_t> expected{
        {"Utterance", 7}, {"Intonational", 7}, {"Intermediate", 18}, {"Word", 54}, {"Syllable", 83},
        {"Phoneme", 223}, {"Phonetic", 253},   {"Tone", 54},         {"Foot", 37}};
    EXPECT_EQ(itemCountsOf(corpus), expected);
    EXPECT_EQ(s_summary.bundles, 7u);  // msadb089.lab has no .hlb: not a bundle.
    EXPECT_EQ(s_summary.sessions, 1u);
    EXPECT_EQ(s_summary.links, 785u);
    EXPECT_EQ(s_summary.droppedLinks,
              3165u);  // Legacy EMU lists every dominated item (counted with a separate script).
    EXPECT_TRUE(s_summary.hierarchyReplaced);
    EXPECT_TRUE(s_summary.bundlesWithoutHlb.empty());
}

TEST_F(LegacyImportTest, AeLegacyTrackLinesGiveTheEmuDbsTracksValueForValue) {
    requireAe();
    db::Corpus legacy = db::Corpus::open(legacyFile(), db::OpenMode::kReadOnly);
    db::Corpus emu = db::Corpus::open(emuFile(), db::OpenMode::kReadOnly);
    std::map<std::string, schema::RowId> legacyBundles;
    for (const schema::Bundle& b : legacy.sessions().bundles()) legacyBundles[b.name] = b.id;
    std::size_t compared = 0;
    for (const schema::Bundle& b : emu.sessions().bundles()) {
        ASSERT_TRUE(legacyBundles.count(b.name)) << b.name;
        const auto emuTracks = emu.tracks().list(b.id);
        ASSERT_EQ(legacy.tracks().list(legacyBundles[b.name]).size(), emuTracks.size()) << b.name;
        for (const db::TrackSummary& summary : emuTracks) {
            const auto want = emu.tracks().find(b.id, summary.name);
            const auto got = legacy.tracks().find(legacyBundles[b.name], summary.name);
            ASSERT_TRUE(got) << b.name << " has no track " << summary.name;
            EXPECT_EQ(got->columns, want->columns);
            EXPECT_EQ(got->frameRate, want->frameRate);
            EXPECT_EQ(got->startTime, want->startTime);
            EXPECT_EQ(got->valueType, want->valueType);
            EXPECT_EQ(got->settings, want->settings);
            EXPECT_EQ(got->values, want->values) << b.name << " " << summary.name;
            ++compared;
        }
    }
    EXPECT_EQ(compared, 35u);  // 5 per bundle: the columns of its .dft and .fms files.
    EXPECT_EQ(s_summary.tracks, 35u);
}

TEST_F(LegacyImportTest, AeLegacyHierarchyDefinitionsEqualTheEmuDbs) {
    requireAe();
    db::Corpus a = db::Corpus::open(legacyFile(), db::OpenMode::kReadOnly);
    db::Corpus b = db::Corpus::open(emuFile(), db::OpenMode::kReadOnly);
    const schema::HierarchyDef x = a.hierarchy().definitions();
    const schema::HierarchyDef y = b.hierarchy().definitions();
    ASSERT_EQ(x.levels.size(), y.levels.size());
    for (std::size_t i = 0; i < x.levels.size(); ++i) {
        EXPECT_EQ(x.levels[i].name, y.levels[i].name);
        EXPECT_EQ(x.levels[i].type, y.levels[i].type) << x.levels[i].name;
        ASSERT_EQ(x.levels[i].attributes.size(), y.levels[i].attributes.size()) << x.levels[i].name;
        for (std::size_t k = 0; k < x.levels[i].attributes.size(); ++k) {
            const auto& p = x.levels[i].attributes[k];
            const auto& q = y.levels[i].attributes[k];
            EXPECT_EQ(p.name, q.name);
            ASSERT_EQ(p.labelGroups.size(), q.labelGroups.size()) << p.name;
            for (std::size_t g = 0; g < p.labelGroups.size(); ++g) {
                EXPECT_EQ(p.labelGroups[g].name, q.labelGroups[g].name);
                EXPECT_EQ(p.labelGroups[g].values, q.labelGroups[g].values);
            }
        }
    }
    std::set<std::tuple<std::string, std::string, schema::LinkType>> lx, ly;
    for (const auto& l : x.links) lx.insert({l.superLevel, l.subLevel, l.type});
    for (const auto& l : y.links) ly.insert({l.superLevel, l.subLevel, l.type});
    EXPECT_EQ(lx, ly);
}

// Item by item: ids, levels, sequence, sample positions (exact: both sources floor the same
// seconds, no tolerance needed), derived ITEM times, labels and links. The one difference in
// the sources: an hlb line "8" (Utterance) has no label where the annot.json has "" for it;
// both read as the empty label, so labels are compared with a missing attribute as "".
TEST_F(LegacyImportTest, AeLegacyBundlesEqualTheEmuDbItemByItem) {
    requireAe();
    db::Corpus a = db::Corpus::open(legacyFile(), db::OpenMode::kReadOnly);
    db::Corpus b = db::Corpus::open(emuFile(), db::OpenMode::kReadOnly);
    const auto bundles = b.sessions().bundles();
    ASSERT_EQ(a.sessions().bundles().size(), bundles.size());
    const schema::HierarchyDef def = b.hierarchy().definitions();
    std::size_t compared = 0;
    for (const schema::Bundle& emu : bundles) {
        const auto legacy = a.sessions().findBundle(emu.sessionName, emu.name);
        ASSERT_TRUE(legacy) << emu.name;
        EXPECT_EQ(legacy->sampleRate, emu.sampleRate);
        EXPECT_EQ(legacy->samples, emu.samples);
        EXPECT_EQ(legacy->media.sha256, emu.media.sha256);
        const schema::Annotation x = a.hierarchy().readAnnotation(legacy->id);
        const schema::Annotation y = b.hierarchy().readAnnotation(emu.id);
        ASSERT_EQ(x.items.size(), y.items.size()) << emu.name;
        for (std::size_t i = 0; i < x.items.size(); ++i) {
            const schema::Item& p = x.items[i];
            const schema::Item& q = y.items[i];
            const std::string at = emu.name + " id " + std::to_string(q.localId);
            EXPECT_EQ(p.localId, q.localId) << at;
            EXPECT_EQ(p.level, q.level) << at;
            EXPECT_EQ(p.seqIdx, q.seqIdx) << at;
            EXPECT_EQ(p.sampleStart, q.sampleStart) << at;
            EXPECT_EQ(p.sampleDur, q.sampleDur) << at;
            EXPECT_EQ(p.samplePoint, q.samplePoint) << at;
            EXPECT_EQ(p.derivedStart, q.derivedStart) << at;
            EXPECT_EQ(p.derivedEnd, q.derivedEnd) << at;
            for (const schema::AttributeDef& attr : def.findLevel(q.level)->attributes) {
                const std::string* lp = p.label(attr.name);
                const std::string* lq = q.label(attr.name);
                EXPECT_EQ(lp ? *lp : "", lq ? *lq : "") << at << " " << attr.name;
            }
            ++compared;
        }
        std::set<std::pair<std::int64_t, std::int64_t>> lx, ly;
        for (const auto& l : x.links) lx.insert({l.fromId, l.toId});
        for (const auto& l : y.links) ly.insert({l.fromId, l.toId});
        EXPECT_EQ(lx, ly) << emu.name;
        EXPECT_EQ(x.links.size(), y.links.size()) << emu.name;
    }
    EXPECT_EQ(compared, 736u);
}

TEST_F(LegacyImportTest, SameQueriesGiveTheSameRowsOnBothCorpora) {
    requireAe();
    db::eql::QueryEngine legacy(legacyFile());
    db::eql::QueryEngine emu(emuFile());
    const std::vector<std::pair<std::string, std::size_t>> queries{
        {"Phonetic == n", 12},
        {"Phonetic =~ '^d'", 8},
        {"Phoneme == vowel", 83},
        {"Text == amongst", 1},
        {"[[Phonetic == N -> Phonetic == s] -> Phonetic == t]", 0},
        {"[Syllable == S ^ #Phonetic == s]", 0},
        {"[Word =~ .* ^ #Phonetic == s]", 0},
        {"[Text == always & Accent == S]", 0},
        {"Num(Word, Syllable) >= 2", 0},
        {"Start(Word, Syllable) == 1", 0},
        {"Tone == H*", 0},
    };
    for (const auto& [eql, expected] : queries) {
        const db::eql::ResultList x = legacy.query(eql);
        const db::eql::ResultList y = emu.query(eql);
        if (expected > 0) {
            EXPECT_EQ(y.size(), expected) << eql;
        }
        EXPECT_FALSE(y.empty()) << eql;
        ASSERT_EQ(x.size(), y.size()) << eql;
        for (std::size_t i = 0; i < x.size(); ++i) {
            const std::string at = eql + " row " + std::to_string(i);
            EXPECT_EQ(x[i].labels, y[i].labels) << at;
            EXPECT_EQ(x[i].startMs, y[i].startMs) << at;
            EXPECT_EQ(x[i].endMs, y[i].endMs) << at;
            EXPECT_EQ(x[i].session, y[i].session) << at;
            EXPECT_EQ(x[i].bundle, y[i].bundle) << at;
            EXPECT_EQ(x[i].startItemId, y[i].startItemId) << at;
            EXPECT_EQ(x[i].endItemId, y[i].endItemId) << at;
            EXPECT_EQ(x[i].level, y[i].level) << at;
            EXPECT_EQ(x[i].attribute, y[i].attribute) << at;
            EXPECT_EQ(x[i].startItemSeqIdx, y[i].startItemSeqIdx) << at;
            EXPECT_EQ(x[i].endItemSeqIdx, y[i].endItemSeqIdx) << at;
            EXPECT_EQ(x[i].type, y[i].type) << at;
            EXPECT_EQ(x[i].sampleStart, y[i].sampleStart) << at;
            EXPECT_EQ(x[i].sampleEnd, y[i].sampleEnd) << at;
            EXPECT_EQ(x[i].sampleRate, y[i].sampleRate) << at;
        }
    }
}

TEST_F(LegacyImportTest, LinkToAMissingIdIsRefusedAtItsLineAndNothingIsStored) {
    requireAe();
    const fs::path copy = copyOfLegacy();
    edit(copy / "msajc012.hlb", "\n2 107 ", "\n2 9999 107 ");
    expectRefused(copy / "ae.tpl", (copy / "msajc012.hlb").string() + ":" +
                                       std::to_string(lineOf(copy / "msajc012.hlb", "2 9999")));
}

TEST_F(LegacyImportTest, TruncatedLabelFileIsRefusedAtItsHlbBlockAndNothingIsStored) {
    requireAe();
    const fs::path copy = copyOfLegacy();
    std::string lab = readFileText(copy / "msajc015.lab");
    testing::writeText(copy / "msajc015.lab", lab.substr(0, lab.find('\n', lab.size() / 2) + 1));
    // The lab lost segments, so its count no longer matches the hlb's Phonetic block.
    const fs::path hlb = copy / "msajc015.hlb";
    try {
        db::Corpus corpus = db::Corpus::create(dir / "t.prosodb");
        pipeline::importLegacyEmu(corpus, copy / "ae.tpl", aeMedia());
        FAIL() << "import did not fail";
    } catch (const Error& e) {
        EXPECT_EQ(e.where(), hlb.string() + ":" + std::to_string(lineOf(hlb, "Phonetic Phonetic")))
            << e.what();
    }
    db::Corpus corpus = db::Corpus::open(dir / "t.prosodb", db::OpenMode::kReadOnly);
    EXPECT_TRUE(corpus.sessions().bundles().empty());
}

TEST_F(LegacyImportTest, BadTimeInALabelFileIsRefusedAtItsLine) {
    requireAe();
    const fs::path copy = copyOfLegacy();
    edit(copy / "msajc057.lab", "125\tm", "125\tm\r\n\tx.5\t125\tm");
    const fs::path lab = copy / "msajc057.lab";
    int line = -1;
    {
        std::ifstream in(lab);
        std::string s;
        for (int n = 1; std::getline(in, s); ++n) {
            if (s.find("x.5") != std::string::npos) line = n;
        }
    }
    expectRefused(copy / "ae.tpl", lab.string() + ":" + std::to_string(line));
}

TEST_F(LegacyImportTest, MissingMediaNamesTheBundleAndStoresNothing) {
    requireAe();
    const fs::path copy = copyOfLegacy();
    db::Corpus corpus = db::Corpus::create(dir / "m.prosodb");
    try {
        pipeline::importLegacyEmu(corpus, copy / "ae.tpl");
        FAIL() << "import did not fail";
    } catch (const Error& e) {
        EXPECT_EQ(e.kind(), schema::ErrorKind::kNotFound);
        EXPECT_EQ(e.where(), "bundle 0000/msajc003");
    }
    EXPECT_TRUE(corpus.sessions().bundles().empty());
}

TEST_F(LegacyImportTest, ExportLabThenImportGivesThePhoneticAndToneLevelsBack) {
    requireAe();
    db::Corpus source = db::Corpus::open(legacyFile(), db::OpenMode::kReadOnly);
    EXPECT_EQ(pipeline::exportLabFiles(source, dir / "out"), 14u);
    ASSERT_TRUE(fs::exists(dir / "out" / "msajc003.lab"));
    ASSERT_TRUE(fs::exists(dir / "out" / "msajc003.tone"));
    // The exported times are not the original file's (they sit half a sample after each
    // boundary), but they floor to the same samples: re-import into a copy keeps every id.
    fs::copy_file(legacyFile(), dir / "copy.prosodb");
    db::Corpus copy = db::Corpus::open(dir / "copy.prosodb");
    std::vector<fs::path> files;
    for (const auto& b : copy.sessions().bundles()) {
        files.push_back(dir / "out" / (b.name + ".lab"));
        files.push_back(dir / "out" / (b.name + ".tone"));
    }
    const auto summary = pipeline::importLabFiles(copy, files, {});
    EXPECT_EQ(summary.files, 14u);
    EXPECT_EQ(summary.keptIds, 14u);
    EXPECT_EQ(summary.droppedLinks, 0u);
    for (const auto& b : copy.sessions().bundles()) {
        const auto before = source.hierarchy().readAnnotation(
            source.sessions().findBundle(b.sessionName, b.name)->id);
        const auto after = copy.hierarchy().readAnnotation(b.id);
        ASSERT_EQ(before.items.size(), after.items.size());
        for (std::size_t i = 0; i < before.items.size(); ++i) {
            EXPECT_EQ(before.items[i].localId, after.items[i].localId);
            EXPECT_EQ(before.items[i].sampleStart, after.items[i].sampleStart);
            EXPECT_EQ(before.items[i].sampleDur, after.items[i].sampleDur);
            EXPECT_EQ(before.items[i].samplePoint, after.items[i].samplePoint);
            EXPECT_EQ(before.items[i].derivedStart, after.items[i].derivedStart);
        }
        EXPECT_EQ(before.links.size(), after.links.size());
    }
}

class A01Test : public ::testing::Test {
protected:
    // The thesis's a01 files with a 19 s, 16 kHz recording made up for them (the thesis has none).
    void SetUp() override {
        for (const char* f : {"a01.lab", "a01.hlb", "a01.tpl"})
            fs::copy_file(kFixtures / f, dir / f);
        fs::create_directories(dir / "audio");
        testing::writeAudio(dir / "audio" / "a01.wav", testing::sine(150, 16000, 19 * 16000), 16000,
                            1);
    }
    testing::TempDir dir;
};

TEST_F(A01Test, ThesisFilesImportWithItsHierarchyAndTimes) {
    db::Corpus corpus = db::Corpus::create(dir / "c.prosodb");
    pipeline::LegacyEmuImportOptions options;
    options.mediaDirs = {dir / "audio"};
    options.session = "S1";
    const auto summary = pipeline::importLegacyEmu(corpus, dir / "a01.tpl", options);
    EXPECT_EQ(summary.bundles, 1u);
    const std::map<std::string, std::int64_t> expected{{"Utterance", 16}, {"Phrase", 17},
                                                       {"Word", 16},      {"Syllable", 24},
                                                       {"Phoneme", 47},   {"Phonetic", 47}};
    EXPECT_EQ(itemCountsOf(corpus), expected);
    const auto bundle = corpus.sessions().findBundle("S1", "a01");
    ASSERT_TRUE(bundle);
    const auto words = corpus.hierarchy().items(bundle->id, "Word");
    ASSERT_EQ(words.size(), 16u);
    EXPECT_EQ(*words[2].label("Text"), "judgment");
    EXPECT_EQ(*words[2].label("Accent"), "n");
    // judgment = jh ah jh m ah n t: from the end of pau (4.303340 s) to t's end (4.910000 s).
    EXPECT_EQ(words[2].derivedStart, 68853);  // floor(4.303340 × 16000)
    EXPECT_EQ(words[2].derivedEnd, 78559);    // floor(4.910000 × 16000) − 1
    const auto syllables = corpus.hierarchy().items(bundle->id, "Syllable");
    EXPECT_EQ(syllables[0].localId, 0);
    EXPECT_EQ(*syllables[0].label("Pitch_Accent"), "y");
    EXPECT_EQ(corpus.hierarchy().descendants(bundle->id, 1, "Phonetic"),
              (std::vector<std::int64_t>{94, 95, 96, 97}));
}

TEST_F(A01Test, ImportLabFillsTheThesisPhoneticLevelOfAnAudioBundle) {
    db::Corpus corpus = db::Corpus::create(dir / "c.prosodb");  // The thesis's hierarchy.
    pipeline::AudioImportOptions audio;
    pipeline::importAudio(corpus, {dir / "audio" / "a01.wav"}, audio);
    const auto summary = pipeline::importLabFiles(corpus, {dir / "a01.lab"}, {});
    EXPECT_EQ(summary.items, 47u);
    EXPECT_EQ(summary.keptIds, 0u);
    const auto bundle = corpus.sessions().findBundle("0000", "a01");
    const auto phones = corpus.hierarchy().items(bundle->id, "Phonetic");
    ASSERT_EQ(phones.size(), 47u);
    EXPECT_EQ(*phones[1].label("Phonetic"), "eh");
    EXPECT_EQ(phones[1].sampleStart, 35756);  // floor(2.234768 × 16000 = 35756.3)
    EXPECT_EQ(phones[1].sampleDur, 1062);     // floor(2.301221 × 16000) − 35756 − 1
}

TEST_F(A01Test, SecondBadFileLeavesTheFirstUnimported) {
    db::Corpus corpus = db::Corpus::create(dir / "c.prosodb");
    pipeline::importAudio(corpus, {dir / "audio" / "a01.wav"}, {});
    testing::writeAudio(dir / "audio" / "b.wav", testing::sine(150, 16000, 16000), 16000, 1);
    pipeline::importAudio(corpus, {dir / "audio" / "b.wav"}, {});
    testing::writeText(dir / "b.lab", "signal b\nnfields 1\n#\n0.1 125 H#\n0.3 125 a\n0.2 125 b\n");
    try {
        pipeline::importLabFiles(corpus, {dir / "a01.lab", dir / "b.lab"}, {});
        FAIL() << "import did not fail";
    } catch (const Error& e) {
        EXPECT_EQ(e.where(), (dir / "b.lab").string() + ":6");
    }
    EXPECT_EQ(itemCountsOf(corpus)["Phonetic"], 0);
}

TEST_F(A01Test, LabelFileOnAnItemLevelIsRefused) {
    db::Corpus corpus = db::Corpus::create(dir / "c.prosodb");
    pipeline::importAudio(corpus, {dir / "audio" / "a01.wav"}, {});
    pipeline::LabImportOptions options;
    options.level = "Word";
    EXPECT_THROW(pipeline::importLabFiles(corpus, {dir / "a01.lab"}, options), Error);
    options.level = "Nope";
    EXPECT_THROW(pipeline::importLabFiles(corpus, {dir / "a01.lab"}, options), Error);
}

TEST_F(A01Test, CliImportsExportsAndInspectsLegacyFiles) {
    const std::string corpus = (dir / "c.prosodb").string();
    ASSERT_EQ(testing::runCli({"init", corpus}).exitCode, 0);
    const auto imported =
        testing::runCli({"import", "legacy-emu", corpus, (dir / "a01.tpl").string(), "--media-dir",
                         (dir / "audio").string()});
    EXPECT_EQ(imported.exitCode, 0) << imported.err;
    EXPECT_NE(imported.err.find("imported 1 bundles"), std::string::npos) << imported.err;
    const auto exported =
        testing::runCli({"export", "lab", corpus, (dir / "out").string(), "--bundle", "^a0"});
    EXPECT_EQ(exported.exitCode, 0) << exported.err;
    const importers::LabFile back = importers::readLabFile(dir / "out" / "a01.lab");
    EXPECT_EQ(back.lines.size(), 48u);  // H# and 47 phones, as in the thesis's file.
    const auto inspected = testing::runCli({"inspect", (dir / "a01.hlb").string()});
    EXPECT_EQ(inspected.exitCode, 0) << inspected.err;
    EXPECT_NE(inspected.out.find("emu-hlb"), std::string::npos) << inspected.out;
    const auto tpl = testing::runCli({"inspect", (dir / "a01.tpl").string()});
    EXPECT_NE(tpl.out.find("Phoneme->Phonetic MANY_TO_MANY"), std::string::npos) << tpl.out;
    const auto lab = testing::runCli({"inspect", (dir / "a01.lab").string()});
    EXPECT_NE(lab.out.find("xlabel"), std::string::npos) << lab.out;
}

TEST_F(A01Test, CliReportsABadHlbLineAndExitsWithOne) {
    const std::string corpus = (dir / "c.prosodb").string();
    ASSERT_EQ(testing::runCli({"init", corpus}).exitCode, 0);
    edit(dir / "a01.hlb", "\n48 EH1\n", "\n48 EH1\n48 twice\n");
    const auto r = testing::runCli({"import", "legacy-emu", corpus, (dir / "a01.tpl").string(),
                                    "--media-dir", (dir / "audio").string()});
    EXPECT_EQ(r.exitCode, 1);
    const std::string where =
        (dir / "a01.hlb").string() + ":" + std::to_string(lineOf(dir / "a01.hlb", "48 twice"));
    EXPECT_NE(r.err.find("prosodb: error: " + where + ": item id 48 is used twice"),
              std::string::npos)
        << r.err;
    const auto info = testing::runCli({"import", "lab", corpus, (dir / "a01.lab").string()});
    EXPECT_EQ(info.exitCode, 1);  // The corpus has no bundle a01 (the failed import left none) and
                                  // no a01.wav beside the file.
}

}  // namespace
}  // namespace prosodb
