// app/pipeline/bundle_lists.cpp: bundle lists applied to and made from the corpus.
#include "app/pipeline/bundle_lists.h"

#include <map>
#include <set>
#include <utility>

#include <fmt/format.h>

#include "db/bundle_list_store.h"
#include "db/session_store.h"
#include "db/transaction.h"
#include "schema/error.h"

namespace prosodb::pipeline {

using schema::BundleStatus;
using schema::Error;
using schema::ErrorKind;

BundleListImport importBundleList(db::Corpus& corpus,
                                  const std::vector<importers::EmurBundleListEntry>& entries,
                                  const std::string& annotator,
                                  const std::string& where) {
    if (annotator.empty())
        throw Error(ErrorKind::kInvalidArgument, where,
                    "no annotator: the file name is not NAME_bundleList.json, give --annotator");
    std::map<std::pair<std::string, std::string>, schema::BundleWork> work;
    for (schema::BundleWork& w : corpus.bundleLists().list())
        work.emplace(std::pair(w.session, w.bundle), std::move(w));
    BundleListImport summary;
    summary.annotator = annotator;
    db::Transaction transaction = corpus.transaction();
    std::vector<schema::RowId> all, finished, unfinished;
    for (std::size_t i = 0; i < entries.size(); ++i) {
        const importers::EmurBundleListEntry& e = entries[i];
        const auto it = work.find({e.session, e.name});
        if (it == work.end())
            throw Error(ErrorKind::kNotFound, where,
                        fmt::format("[{}]: the corpus has no bundle {}/{}", i, e.session, e.name));
        const schema::BundleWork& w = it->second;
        all.push_back(w.bundleId);
        if (e.finishedEditing)
            finished.push_back(w.bundleId);
        else if (w.status == BundleStatus::kFinished)
            unfinished.push_back(w.bundleId);
        if (!e.comment.empty() && e.comment != w.latestComment) {
            schema::BundleComment comment;
            comment.bundleId = w.bundleId;
            comment.author = annotator;
            comment.text = e.comment;
            corpus.bundleLists().addComment(comment);
            ++summary.commentsAdded;
        }
    }
    corpus.bundleLists().assign(all, annotator);
    corpus.bundleLists().setStatus(finished, BundleStatus::kFinished);
    corpus.bundleLists().setStatus(unfinished, BundleStatus::kInProgress);
    transaction.commit();
    summary.assigned = static_cast<int>(all.size());
    summary.finished = static_cast<int>(finished.size());
    return summary;
}

std::vector<importers::EmurBundleListEntry> bundleListOf(db::Corpus& corpus,
                                                         const std::string& annotator) {
    std::vector<importers::EmurBundleListEntry> out;
    for (const schema::BundleWork& w : corpus.bundleLists().list({annotator, std::nullopt}))
        out.push_back({w.session, w.bundle, w.latestComment, w.status == BundleStatus::kFinished});
    return out;
}

std::vector<std::string> annotators(db::Corpus& corpus) {
    std::set<std::string> names;
    for (const schema::BundleWork& w : corpus.bundleLists().list())
        if (!w.annotator.empty()) names.insert(w.annotator);
    return {names.begin(), names.end()};
}

}  // namespace prosodb::pipeline
