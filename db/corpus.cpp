// db/corpus.cpp: creating, opening and migrating corpus files.
#include "db/corpus.h"

#include <random>
#include <system_error>

#include <fmt/format.h>

#include "db/bulk_load.h"
#include "db/bundle_list_store.h"
#include "db/corpus_checker.h"
#include "db/edit_log.h"
#include "db/fit_store.h"
#include "db/hierarchy_store.h"
#include "db/internal/sqlite.h"
#include "db/rig_store.h"
#include "db/session_store.h"
#include "db/take_store.h"
#include "db/track_store.h"
#include "db/transaction.h"
#include "schema/error.h"
#include "schema/migrations.h"
#include "schema/version.h"

namespace prosodb::db {

namespace fs = std::filesystem;
using internal::Statement;
using schema::Error;
using schema::ErrorKind;

struct Corpus::Impl {
    Impl(const fs::path& file, int flags)
        : path(file),
          db(file.string(), flags, "corpus " + file.filename().string()),
          sessions(db),
          hierarchy(db),
          tracks(db),
          takes(db),
          rigs(db),
          fits(db),
          editLog(db),
          bundleLists(db),
          checker(db, hierarchy) {}

    fs::path path;
    internal::Database db;
    SessionStore sessions;
    HierarchyStore hierarchy;
    TrackStore tracks;
    TakeStore takes;
    RigStore rigs;
    FitStore fits;
    EditLog editLog;
    BundleListStore bundleLists;
    CorpusChecker checker;
};

namespace {

// WAL with synchronous NORMAL cannot corrupt the file; a power cut may lose only the last
// commits. The page cache (64 MiB) keeps large imports off the disk until commit.
constexpr const char* kConnectionPragmas =
    "PRAGMA synchronous = NORMAL; PRAGMA cache_size = -65536;";

// 16 KiB pages instead of SQLite's 4 KiB: the item table's b-tree is one level shallower, and a
// query's seeks by item id (one per hit) were a quarter of a label query's time
// (docs/benchmarks.md).
constexpr int kPageSize = 16384;

std::string newUuid() {
    std::random_device device;
    std::mt19937_64 random((static_cast<std::uint64_t>(device()) << 32) ^ device());
    const std::uint64_t hi = (random() & 0xffffffffffff0fffULL) | 0x0000000000004000ULL;
    const std::uint64_t lo = (random() & 0x3fffffffffffffffULL) | 0x8000000000000000ULL;
    return fmt::format("{:08x}-{:04x}-{:04x}-{:04x}-{:012x}", hi >> 32, (hi >> 16) & 0xffff,
                       hi & 0xffff, lo >> 48, lo & 0xffffffffffffULL);
}

std::int64_t pragmaValue(internal::Database& db, const char* name) {
    Statement q(db, fmt::format("PRAGMA {}", name));
    return q.step() ? q.int64(0) : 0;
}

void migrate(internal::Database& db, int from) {
    for (const schema::Migration& m : schema::migrations()) {
        if (m.version <= from) continue;
        internal::Scope scope(db);
        db.exec(m.sql);
        db.exec(fmt::format("PRAGMA user_version = {}", m.version));
        scope.commit();
    }
}

void setMeta(internal::Database& db, const std::string& key, const std::string& value) {
    Statement q(db, "INSERT OR REPLACE INTO corpus_meta (key, value) VALUES (?, ?)");
    q.bind(1, key).bind(2, value).run();
}

// Refuses files that are not corpora, or come from a newer prosodb; returns the file's version.
int checkIdentity(internal::Database& db, const std::string& where) {
    std::int64_t applicationId = 0;
    try {
        applicationId = pragmaValue(db, "application_id");
    } catch (const Error& e) {
        if (e.kind() == ErrorKind::kCorrupt) {
            throw Error(ErrorKind::kCorrupt, where,
                        "not a prosodb corpus: not an SQLite database, or damaged");
        }
        throw;
    }
    if (applicationId != kApplicationId) {
        throw Error(ErrorKind::kCorrupt, where,
                    fmt::format("not a prosodb corpus: an SQLite database with application id "
                                "0x{:08x}, where a corpus has 0x{:08x}",
                                applicationId, kApplicationId));
    }
    const auto version = static_cast<int>(pragmaValue(db, "user_version"));
    if (version > schema::currentSchemaVersion()) {
        throw Error(ErrorKind::kUnsupported, where,
                    fmt::format("made by a newer prosodb: schema version {}, and this build reads "
                                "versions up to {}; upgrade prosodb",
                                version, schema::currentSchemaVersion()));
    }
    return version;
}

}  // namespace

Corpus::Corpus(std::unique_ptr<Impl> impl) : m_impl(std::move(impl)) {}
Corpus::Corpus(Corpus&&) noexcept = default;
Corpus& Corpus::operator=(Corpus&&) noexcept = default;
Corpus::~Corpus() = default;

Corpus Corpus::create(const fs::path& path, const CreateOptions& options) {
    const std::string where = "corpus " + path.string();
    std::error_code ec;
    if (fs::exists(path, ec)) throw Error(ErrorKind::kConflict, where, "the file exists already");
    try {
        auto impl = std::make_unique<Impl>(path, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE);
        internal::Database& db = impl->db;
        // Set before the first table: a file keeps the page size it was created with.
        db.exec(fmt::format("PRAGMA page_size = {}", kPageSize));
        db.exec("PRAGMA journal_mode = WAL; PRAGMA foreign_keys = ON;");
        db.exec(kConnectionPragmas);
        db.exec(fmt::format("PRAGMA application_id = {}", kApplicationId));
        HierarchyStore::validate(options.hierarchy, where);
        internal::Scope scope(db);
        migrate(db, 0);
        setMeta(db, "name", options.name.empty() ? path.stem().string() : options.name);
        setMeta(db, "uuid", newUuid());
        setMeta(db, "created", internal::nowUtc());
        setMeta(db, "tool_version", schema::projectVersion());
        impl->hierarchy.setDefinitions(options.hierarchy);
        scope.commit();
        return Corpus(std::move(impl));
    } catch (...) {
        fs::remove(path, ec);
        fs::remove(path.string() + "-wal", ec);
        fs::remove(path.string() + "-shm", ec);
        throw;
    }
}

Corpus Corpus::open(const fs::path& path, OpenMode mode) {
    const std::string where = "corpus " + path.string();
    std::error_code ec;
    if (!fs::exists(path, ec)) throw Error(ErrorKind::kNotFound, where, "no such file");
    if (fs::is_directory(path, ec))
        throw Error(ErrorKind::kIo, where, "is a folder, not a corpus file");
    const int flags = mode == OpenMode::kReadOnly ? SQLITE_OPEN_READONLY : SQLITE_OPEN_READWRITE;
    auto impl = std::make_unique<Impl>(path, flags);
    internal::Database& db = impl->db;
    const int version = checkIdentity(db, where);
    db.exec("PRAGMA foreign_keys = ON");
    db.exec(kConnectionPragmas);
    if (mode == OpenMode::kReadWrite) {
        db.exec("PRAGMA journal_mode = WAL");
        migrate(db, version);
        if (version == 0) {
            // Version 0 is a corpus whose creation never ran: give it its identity now.
            setMeta(db, "name", path.stem().string());
            setMeta(db, "uuid", newUuid());
            setMeta(db, "created", internal::nowUtc());
            setMeta(db, "tool_version", schema::projectVersion());
        }
    } else if (version < schema::currentSchemaVersion()) {
        throw Error(ErrorKind::kUnsupported, where,
                    fmt::format("schema version {} needs migrating to {}; open it for writing once",
                                version, schema::currentSchemaVersion()));
    }
    Corpus corpus(std::move(impl));
    if (corpus.meta().uuid.empty())
        throw Error(ErrorKind::kCorrupt, where, "corpus_meta has no uuid");
    return corpus;
}

const fs::path& Corpus::path() const {
    return m_impl->path;
}

fs::path Corpus::mediaRoot() const {
    const fs::path parent = fs::absolute(m_impl->path).parent_path();
    return parent;
}

CorpusMeta Corpus::meta() const {
    CorpusMeta meta;
    Statement q(m_impl->db, "SELECT key, value FROM corpus_meta");
    while (q.step()) {
        const std::string key = q.text(0);
        if (key == "name") meta.name = q.text(1);
        if (key == "uuid") meta.uuid = q.text(1);
        if (key == "created") meta.created = q.text(1);
        if (key == "tool_version") meta.toolVersion = q.text(1);
    }
    meta.schemaVersion = static_cast<int>(pragmaValue(m_impl->db, "user_version"));
    return meta;
}

SessionStore& Corpus::sessions() {
    return m_impl->sessions;
}
HierarchyStore& Corpus::hierarchy() {
    return m_impl->hierarchy;
}
TrackStore& Corpus::tracks() {
    return m_impl->tracks;
}
TakeStore& Corpus::takes() {
    return m_impl->takes;
}
RigStore& Corpus::rigs() {
    return m_impl->rigs;
}
FitStore& Corpus::fits() {
    return m_impl->fits;
}
EditLog& Corpus::editLog() {
    return m_impl->editLog;
}
BundleListStore& Corpus::bundleLists() {
    return m_impl->bundleLists;
}
CorpusChecker& Corpus::checker() {
    return m_impl->checker;
}

Transaction Corpus::transaction() {
    return Transaction(m_impl->db);
}
BulkLoad Corpus::bulkLoad() {
    return BulkLoad(m_impl->db);
}

}  // namespace prosodb::db
