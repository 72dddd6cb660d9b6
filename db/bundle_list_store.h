// db/bundle_list_store.h: annotation work of bundles: assignments, status and comments.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "schema/bundle_list.h"

namespace prosodb::db {

namespace internal {
class Database;
}

// Which bundles BundleListStore::list returns; an unset field does not filter.
struct BundleWorkFilter {
    std::optional<std::string> annotator;  // "" selects the bundles assigned to nobody.
    std::optional<schema::BundleStatus> status;
};

// Reached through Corpus::bundleLists(). Each write is one transaction (joining the enclosing
// Transaction when there is one); a write that fails changes nothing.
class BundleListStore {
public:
    explicit BundleListStore(internal::Database& db) : m_db(db) {}

    // The bundles' work ordered by session and bundle name.
    std::vector<schema::BundleWork> list(const BundleWorkFilter& filter = {}) const;
    // One bundle's work; kNotFound when there is no such bundle.
    schema::BundleWork work(schema::RowId bundleId) const;

    // Assigns every bundle to `annotator` (empty: to nobody). kNotFound naming the first id
    // that is no bundle.
    void assign(std::span<const schema::RowId> bundleIds, const std::string& annotator);
    // Sets every bundle's status. kNotFound as assign.
    void setStatus(std::span<const schema::RowId> bundleIds, schema::BundleStatus status);

    // Adds a comment (its time set now) and returns its id. kInvalidArgument for an empty
    // author or text, or a position that is negative or past the bundle's end; kNotFound for
    // an unknown bundle.
    schema::RowId addComment(const schema::BundleComment& comment);
    // A bundle's comments, oldest first.
    std::vector<schema::BundleComment> comments(schema::RowId bundleId) const;
    // kNotFound when there is no such comment.
    void removeComment(schema::RowId commentId);

private:
    internal::Database& m_db;
};

}  // namespace prosodb::db
