// db/corpus.h: a prosodb corpus file: create, open, migrate, and reach its stores.
#pragma once

#include <filesystem>
#include <memory>
#include <string>

#include "schema/hierarchy.h"

namespace prosodb::db {

class SessionStore;
class HierarchyStore;
class TrackStore;
class TakeStore;
class RigStore;
class FitStore;
class EditLog;
class CorpusChecker;
class Transaction;
class BundleListStore;
class BulkLoad;
namespace internal {
class Database;
}

enum class OpenMode { kReadOnly, kReadWrite };

struct CreateOptions {
    std::string name;  // Empty: the file's stem.
    schema::HierarchyDef hierarchy = schema::thesisHierarchy();
};

struct CorpusMeta {
    std::string name;
    std::string uuid;
    std::string created;      // ISO 8601 UTC.
    std::string toolVersion;  // prosodb version that created it.
    int schemaVersion = 0;
};

// One corpus file (SQLite, WAL, foreign keys on). Media paths are relative to its folder.
// Every write goes through a Transaction (explicit, or the one each store method opens for
// itself), so a failed operation leaves the corpus as it was.
// Not thread-safe: use one Corpus per thread; several processes may open the same file.
class Corpus {
public:
    // Creates a new corpus at `path`. Fails (kConflict) when the file exists, (kIo) when it
    // cannot be written. The corpus holds the given hierarchy's definitions.
    static Corpus create(const std::filesystem::path& path, const CreateOptions& options = {});

    // Opens an existing corpus and migrates it forward to this build's schema version (not in
    // read-only mode). Fails with kNotFound when the file is missing, kCorrupt when it is not
    // a corpus or is damaged, kUnsupported when a newer prosodb made it.
    static Corpus open(const std::filesystem::path& path, OpenMode mode = OpenMode::kReadWrite);

    Corpus(Corpus&&) noexcept;
    Corpus& operator=(Corpus&&) noexcept;
    ~Corpus();

    const std::filesystem::path& path() const;
    // The folder media paths are relative to.
    std::filesystem::path mediaRoot() const;
    CorpusMeta meta() const;

    SessionStore& sessions();
    HierarchyStore& hierarchy();
    TrackStore& tracks();
    TakeStore& takes();
    RigStore& rigs();
    FitStore& fits();
    EditLog& editLog();
    BundleListStore& bundleLists();
    CorpusChecker& checker();

    // Starts a transaction covering every store call until commit() or destruction.
    Transaction transaction();
    // The same for one large import (db/bulk_load.h): deferred checks and indexes.
    BulkLoad bulkLoad();

private:
    struct Impl;
    explicit Corpus(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> m_impl;
};

// The application id written into every corpus's header ("PRSD"), to tell a corpus from
// another SQLite file.
constexpr int kApplicationId = 0x50525344;

}  // namespace prosodb::db
