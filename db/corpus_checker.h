// db/corpus_checker.h: verifies a corpus and rebuilds what can be derived (prosodb check).
#pragma once

#include <string>
#include <vector>

namespace prosodb::db {

namespace internal {
class Database;
}
class HierarchyStore;

enum class Severity { kError, kWarning };

// One finding: where ("bundle 0000/msajc003: Phonetic item 148", "track f0 of bundle ...")
// and what ("starts at sample 5000, inside the previous segment (ends at 5138)").
struct CheckProblem {
    Severity severity = Severity::kError;
    std::string place;
    std::string message;
    bool repairable = false;  // Rebuilt by repair(): closure and derived times.
};

// Reached through Corpus::checker(). Reads only; repair() writes in one transaction.
class CorpusChecker {
public:
    CorpusChecker(internal::Database& db, HierarchyStore& hierarchy)
        : m_db(db), m_hierarchy(hierarchy) {}

    // SQLite's integrity and foreign-key checks, the schema version, links against the link
    // definitions (levels, ONE_TO_MANY and ONE_TO_ONE), segments that overlap, lie outside
    // the audio or lack times (errors) and gaps between segments (warnings), events out of
    // order, the dominance closure and ITEM-level times against their recomputation, and
    // tracks, takes and fits whose data does not match their header. Media files are the
    // pipeline's to check (db/ reads no files but the corpus).
    std::vector<CheckProblem> run() const;

    // Rebuilds every bundle's dominance closure and derived times from its items and links.
    // Returns the number of bundles rebuilt.
    std::size_t repair();

private:
    void checkLinks(std::vector<CheckProblem>& out) const;
    void checkTimes(std::vector<CheckProblem>& out) const;
    void checkDerived(std::vector<CheckProblem>& out) const;
    void checkBlobs(std::vector<CheckProblem>& out) const;

    internal::Database& m_db;
    HierarchyStore& m_hierarchy;
};

}  // namespace prosodb::db
