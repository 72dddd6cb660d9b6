// schema/bundle_list.h: the management of annotation work: who annotates a bundle, how far the
// work is, and the comments left on it (emuR's bundle lists).
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "schema/session.h"

namespace prosodb::schema {

// A bundle's state of work. A new bundle is kTodo.
enum class BundleStatus { kTodo, kInProgress, kFinished };

// "todo", "in progress", "finished", as stored and printed.
std::string_view bundleStatusName(BundleStatus status);
// Reads a status name; "in-progress" and "in_progress" are taken for "in progress" and case is
// ignored. nullopt for anything else.
std::optional<BundleStatus> parseBundleStatus(std::string_view text);

// One bundle's work: whom it is assigned to and its status, with the latest comment.
struct BundleWork {
    RowId bundleId = 0;
    std::string session;
    std::string bundle;
    std::string annotator;  // Empty: not assigned.
    BundleStatus status = BundleStatus::kTodo;
    int comments = 0;           // How many comments it has.
    std::string latestComment;  // The newest comment's text; empty when none.
};

// A comment on a bundle.
struct BundleComment {
    RowId id = 0;
    RowId bundleId = 0;
    std::string time;  // ISO 8601 UTC, set by the store.
    std::string author;
    std::string text;
    std::optional<double> positionSeconds;  // Where in the bundle it points (>= 0), if anywhere.
};

}  // namespace prosodb::schema
