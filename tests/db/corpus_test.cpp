// tests/db/corpus_test.cpp: creating, opening, refusing and migrating corpus files.
#include "db/corpus.h"

#include <filesystem>
#include <fstream>
#include <iterator>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <sqlite3.h>

#include "db/bundle_list_store.h"
#include "db/hierarchy_store.h"
#include "db/session_store.h"
#include "db/track_editor.h"
#include "db/track_store.h"
#include "schema/error.h"
#include "schema/migrations.h"
#include "tests/db/corpus_fixture.h"
#include "tests/support/signals.h"
#include "tests/support/temp_dir.h"

namespace prosodb::db {
namespace {

using schema::ErrorKind;
namespace fs = std::filesystem;

void runSql(const fs::path& path, const std::string& sql) {
    sqlite3* db = nullptr;
    ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
    ASSERT_EQ(sqlite3_exec(db, sql.c_str(), nullptr, nullptr, nullptr), SQLITE_OK)
        << sqlite3_errmsg(db);
    sqlite3_close(db);
}

// SQL that takes a corpus of schema version v back to v - 1, for kUndoMigration[v - 2]: what
// corpora written by older prosodb builds look like.
const char* const kUndoMigration[] = {
    "ALTER TABLE item DROP COLUMN confidence; ALTER TABLE bundle DROP COLUMN prompt;",
    "DROP TABLE bundle_comment; ALTER TABLE bundle DROP COLUMN annotator; "
    "ALTER TABLE bundle DROP COLUMN status;",
    "DROP TABLE track_version;",
};

// Rewrites a corpus of this build's schema as one of schema version `version` (>= 1).
void downgrade(const fs::path& path, int version) {
    ASSERT_EQ(static_cast<int>(std::size(kUndoMigration)) + 1, schema::currentSchemaVersion())
        << "a migration was added without its undo in kUndoMigration";
    std::string sql;
    for (int v = schema::currentSchemaVersion(); v > version; --v) sql += kUndoMigration[v - 2];
    sql += fmt::format("PRAGMA user_version = {};", version);
    runSql(path, sql);
}

// Adds session 0000 and its bundle b1 (1000 samples at 16 kHz) with `prompt`; returns its id.
schema::RowId addBundleB1(Corpus& corpus, const std::string& prompt = "") {
    schema::Bundle b;
    b.sessionId = corpus.sessions().addSession({0, "0000", {}, "", "normal", 1, "{}"});
    b.name = "b1";
    b.sampleRate = 16000;
    b.samples = 1000;
    b.media = {"b1.wav", false, "WAV", 2044, std::string(64, 'a')};
    b.prompt = prompt;
    return corpus.sessions().addBundle(b);
}

std::string errorMessage(const fs::path& path) {
    try {
        Corpus::open(path);
    } catch (const schema::Error& e) {
        return e.what();
    }
    return "";
}

TEST(CorpusTest, CreatedCorpusHasMetaSchemaVersionAndTheThesisHierarchy) {
    testing::TempDir dir;
    Corpus corpus = Corpus::create(dir / "study.prosodb");
    const CorpusMeta meta = corpus.meta();
    EXPECT_EQ(meta.name, "study");
    EXPECT_EQ(meta.uuid.size(), 36u);
    EXPECT_EQ(meta.schemaVersion, schema::currentSchemaVersion());
    EXPECT_FALSE(meta.created.empty());
    const schema::HierarchyDef def = corpus.hierarchy().definitions();
    ASSERT_EQ(def.levels.size(), 6u);
    EXPECT_EQ(def.levels[2].name, "Word");
    EXPECT_EQ(def.links[4].type, schema::LinkType::kManyToMany);
}

TEST(CorpusTest, CreatedCorpusUsesWalAndReopensWithTheSameUuid) {
    testing::TempDir dir;
    std::string uuid;
    {
        Corpus corpus = Corpus::create(dir / "c.prosodb");
        uuid = corpus.meta().uuid;
    }
    Corpus again = Corpus::open(dir / "c.prosodb");
    EXPECT_EQ(again.meta().uuid, uuid);
    sqlite3* db = nullptr;
    ASSERT_EQ(sqlite3_open((dir / "c.prosodb").c_str(), &db), SQLITE_OK);
    sqlite3_stmt* q = nullptr;
    sqlite3_prepare_v2(db, "PRAGMA journal_mode", -1, &q, nullptr);
    ASSERT_EQ(sqlite3_step(q), SQLITE_ROW);
    EXPECT_STREQ(reinterpret_cast<const char*>(sqlite3_column_text(q, 0)), "wal");
    sqlite3_finalize(q);
    sqlite3_close(db);
}

TEST(CorpusTest, CreateRefusesAnExistingFile) {
    testing::TempDir dir;
    testing::writeText(dir / "c.prosodb", "precious");
    EXPECT_EQ(errorKindOf([&] { Corpus::create(dir / "c.prosodb"); }), ErrorKind::kConflict);
    std::ifstream in(dir / "c.prosodb");
    std::string text;
    in >> text;
    EXPECT_EQ(text, "precious");
}

TEST(CorpusTest, CreateWithABadHierarchyLeavesNoFile) {
    testing::TempDir dir;
    CreateOptions options;
    options.hierarchy.levels.push_back({"Word", schema::LevelType::kItem, {{"Text", {}, {}}}});
    EXPECT_EQ(errorKindOf([&] { Corpus::create(dir / "c.prosodb", options); }),
              ErrorKind::kInvalidArgument);
    EXPECT_FALSE(fs::exists(dir / "c.prosodb"));
}

TEST(CorpusTest, OpenRefusesAMissingFile) {
    testing::TempDir dir;
    EXPECT_EQ(errorKindOf([&] { Corpus::open(dir / "none.prosodb"); }), ErrorKind::kNotFound);
}

TEST(CorpusTest, OpenRefusesAFileThatIsNotADatabase) {
    testing::TempDir dir;
    testing::writeText(dir / "notes.prosodb", std::string(4096, 'x'));
    EXPECT_EQ(errorKindOf([&] { Corpus::open(dir / "notes.prosodb"); }), ErrorKind::kCorrupt);
    EXPECT_NE(errorMessage(dir / "notes.prosodb").find("not a prosodb corpus"), std::string::npos);
}

TEST(CorpusTest, OpenRefusesAnotherApplicationsSqliteDatabase) {
    testing::TempDir dir;
    runSql(dir / "other.db", "CREATE TABLE t (x); INSERT INTO t VALUES (1);");
    EXPECT_EQ(errorKindOf([&] { Corpus::open(dir / "other.db"); }), ErrorKind::kCorrupt);
    EXPECT_NE(errorMessage(dir / "other.db").find("application id"), std::string::npos);
}

TEST(CorpusTest, OpenRefusesACorpusFromANewerProsodb) {
    testing::TempDir dir;
    Corpus::create(dir / "c.prosodb");
    runSql(dir / "c.prosodb", "PRAGMA user_version = 999");
    EXPECT_EQ(errorKindOf([&] { Corpus::open(dir / "c.prosodb"); }), ErrorKind::kUnsupported);
    EXPECT_NE(errorMessage(dir / "c.prosodb").find("newer prosodb"), std::string::npos);
}

TEST(CorpusTest, OpenRefusesADamagedCorpus) {
    testing::TempDir dir;
    {
        Corpus corpus = Corpus::create(dir / "c.prosodb");
        corpus.sessions().addSession({0, "0000", {}, "", "normal", 1, "{}"});
    }
    runSql(dir / "c.prosodb", "PRAGMA wal_checkpoint(TRUNCATE)");
    // Overwrite everything after the header page: the schema and the tables are gone.
    std::fstream f(dir / "c.prosodb", std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(4096);
    const std::string junk(8192, '\x5a');
    f.write(junk.data(), static_cast<std::streamsize>(junk.size()));
    f.close();
    const auto kind = errorKindOf([&] {
        Corpus corpus = Corpus::open(dir / "c.prosodb");
        corpus.sessions().sessions();
    });
    EXPECT_EQ(kind, ErrorKind::kCorrupt);
}

TEST(CorpusTest, OpenMigratesAVersionZeroCorpusForward) {
    testing::TempDir dir;
    // A file with prosodb's application id at schema version 0: every migration is pending.
    runSql(dir / "c.prosodb", "PRAGMA application_id = " + std::to_string(kApplicationId));
    Corpus corpus = Corpus::open(dir / "c.prosodb");
    EXPECT_EQ(corpus.meta().schemaVersion, schema::currentSchemaVersion());
    EXPECT_EQ(corpus.meta().uuid.size(), 36u);
    EXPECT_TRUE(corpus.sessions().sessions().empty());
    EXPECT_NO_THROW(corpus.sessions().addSession({0, "0000", {}, "", "normal", 1, "{}"}));
}

TEST(CorpusTest, OpenMigratesASchemaVersionOneCorpusKeepingItsAnnotation) {
    testing::TempDir dir;
    {
        Corpus corpus = Corpus::create(dir / "c.prosodb");
        const schema::RowId bundle = addBundleB1(corpus);
        schema::Item phone;
        phone.localId = 1;
        phone.level = "Phonetic";
        phone.sampleStart = 0;
        phone.sampleDur = 499;
        phone.labels = {{"Phonetic", "ax"}};
        corpus.hierarchy().writeAnnotation(bundle, {{phone}, {}});
    }
    // What a corpus of schema version 1 (before segmentation) looks like.
    downgrade(dir / "c.prosodb", 1);
    EXPECT_EQ(errorKindOf([&] { Corpus::open(dir / "c.prosodb", OpenMode::kReadOnly); }),
              ErrorKind::kUnsupported);
    Corpus corpus = Corpus::open(dir / "c.prosodb");
    EXPECT_EQ(corpus.meta().schemaVersion, schema::currentSchemaVersion());
    const schema::Bundle b = *corpus.sessions().findBundle("0000", "b1");
    EXPECT_EQ(b.prompt, "");
    const auto phones = corpus.hierarchy().items(b.id, "Phonetic");
    ASSERT_EQ(phones.size(), 1u);
    EXPECT_EQ(*phones[0].label("Phonetic"), "ax");
    EXPECT_FALSE(phones[0].confidence.has_value());
    corpus.sessions().setPrompt(b.id, "a");
    EXPECT_EQ(corpus.sessions().bundle(b.id).prompt, "a");
}

TEST(CorpusTest, OpenMigratesASchemaVersionTwoCorpusToBundlesOfNobodyStillToDo) {
    testing::TempDir dir;
    {
        Corpus corpus = Corpus::create(dir / "c.prosodb");
        addBundleB1(corpus, "a");
    }
    downgrade(dir / "c.prosodb", 2);
    Corpus corpus = Corpus::open(dir / "c.prosodb");
    EXPECT_EQ(corpus.meta().schemaVersion, schema::currentSchemaVersion());
    const schema::Bundle b = *corpus.sessions().findBundle("0000", "b1");
    EXPECT_EQ(b.prompt, "a");
    const schema::BundleWork w = corpus.bundleLists().work(b.id);
    EXPECT_EQ(w.annotator, "");
    EXPECT_EQ(w.status, schema::BundleStatus::kTodo);
    EXPECT_EQ(w.comments, 0);
}

TEST(CorpusTest, OpenMigratesASchemaVersionThreeCorpusKeepingItsTracks) {
    testing::TempDir dir;
    {
        Corpus corpus = Corpus::create(dir / "c.prosodb");
        schema::Track f0;
        f0.bundleId = addBundleB1(corpus);
        f0.name = "f0";
        f0.values = {0, 120, 121};
        corpus.tracks().put(f0);
    }
    // What a corpus of schema version 3 (before track corrections) looks like.
    downgrade(dir / "c.prosodb", 3);
    Corpus corpus = Corpus::open(dir / "c.prosodb");
    EXPECT_EQ(corpus.meta().schemaVersion, schema::currentSchemaVersion());
    const schema::Bundle b = *corpus.sessions().findBundle("0000", "b1");
    const auto f0 = corpus.tracks().find(b.id, "f0");
    ASSERT_TRUE(f0.has_value());
    EXPECT_EQ(f0->version, 0);
    EXPECT_EQ(f0->values, (std::vector<double>{0, 120, 121}));
    TrackEditor(corpus, "tester").setValue(b.id, "f0", 0.0, 118);
    EXPECT_EQ(corpus.tracks().find(b.id, "f0")->values[0], 118);
}

TEST(CorpusTest, ReadOnlyCorpusRefusesWrites) {
    testing::TempDir dir;
    Corpus::create(dir / "c.prosodb");
    Corpus corpus = Corpus::open(dir / "c.prosodb", OpenMode::kReadOnly);
    EXPECT_EQ(errorKindOf([&] {
                  corpus.sessions().addSession({0, "s", {}, "", "normal", 1, "{}"});
              }),
              ErrorKind::kIo);
}

}  // namespace
}  // namespace prosodb::db
