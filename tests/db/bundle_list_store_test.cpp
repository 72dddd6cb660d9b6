// tests/db/bundle_list_store_test.cpp: assignments, status and comments of bundles.
#include "db/bundle_list_store.h"

#include <vector>

#include <gtest/gtest.h>

#include "tests/db/corpus_fixture.h"

namespace prosodb::db {
namespace {

using schema::BundleStatus;
using schema::ErrorKind;
using BundleListStoreTest = CorpusFixture;

TEST_F(BundleListStoreTest, NewBundleIsTodoAndAssignedToNobody) {
    const schema::BundleWork w = corpus->bundleLists().work(bundleId);
    EXPECT_EQ(w.session, "0000");
    EXPECT_EQ(w.bundle, "msajc003");
    EXPECT_EQ(w.annotator, "");
    EXPECT_EQ(w.status, BundleStatus::kTodo);
    EXPECT_EQ(w.comments, 0);
}

TEST_F(BundleListStoreTest, ListFiltersByAnnotatorAndStatus) {
    const schema::RowId second = addBundle("msajc010", 1000);
    addBundle("msajc012", 1000);
    const std::vector<schema::RowId> two{bundleId, second};
    corpus->bundleLists().assign(two, "anna");
    const std::vector<schema::RowId> one{second};
    corpus->bundleLists().setStatus(one, BundleStatus::kFinished);

    EXPECT_EQ(corpus->bundleLists().list().size(), 3u);
    EXPECT_EQ(corpus->bundleLists().list({"anna", std::nullopt}).size(), 2u);
    const auto unassigned = corpus->bundleLists().list({"", std::nullopt});
    ASSERT_EQ(unassigned.size(), 1u);
    EXPECT_EQ(unassigned[0].bundle, "msajc012");
    const auto finished = corpus->bundleLists().list({"anna", BundleStatus::kFinished});
    ASSERT_EQ(finished.size(), 1u);
    EXPECT_EQ(finished[0].bundle, "msajc010");
}

TEST_F(BundleListStoreTest, AssigningToNobodyClearsTheAnnotator) {
    const std::vector<schema::RowId> ids{bundleId};
    corpus->bundleLists().assign(ids, "anna");
    corpus->bundleLists().assign(ids, "");
    EXPECT_EQ(corpus->bundleLists().work(bundleId).annotator, "");
}

TEST_F(BundleListStoreTest, UnknownBundleChangesNothing) {
    const std::vector<schema::RowId> ids{bundleId, 999};
    EXPECT_EQ(errorKindOf([&] { corpus->bundleLists().assign(ids, "anna"); }),
              ErrorKind::kNotFound);
    EXPECT_EQ(errorKindOf([&] { corpus->bundleLists().setStatus(ids, BundleStatus::kFinished); }),
              ErrorKind::kNotFound);
    EXPECT_EQ(corpus->bundleLists().work(bundleId).annotator, "");
    EXPECT_EQ(corpus->bundleLists().work(bundleId).status, BundleStatus::kTodo);
}

TEST_F(BundleListStoreTest, CommentsKeepAuthorPositionAndOrder) {
    schema::BundleComment c;
    c.bundleId = bundleId;
    c.author = "anna";
    c.text = "creaky voice";
    c.positionSeconds = 1.25;
    corpus->bundleLists().addComment(c);
    c.text = "check the last word";
    c.positionSeconds.reset();
    corpus->bundleLists().addComment(c);
    const auto comments = corpus->bundleLists().comments(bundleId);
    ASSERT_EQ(comments.size(), 2u);
    EXPECT_EQ(comments[0].text, "creaky voice");
    EXPECT_EQ(comments[0].positionSeconds, 1.25);
    EXPECT_FALSE(comments[1].positionSeconds.has_value());
    EXPECT_FALSE(comments[0].time.empty());
    const schema::BundleWork w = corpus->bundleLists().work(bundleId);
    EXPECT_EQ(w.comments, 2);
    EXPECT_EQ(w.latestComment, "check the last word");
}

TEST_F(BundleListStoreTest, CommentOutsideTheBundleOrWithoutTextIsRefused) {
    schema::BundleComment c;
    c.bundleId = bundleId;
    c.author = "anna";
    c.text = "late";
    c.positionSeconds = 10.0;  // The bundle lasts 58089 / 20000 = 2.9 s.
    EXPECT_EQ(errorKindOf([&] { corpus->bundleLists().addComment(c); }),
              ErrorKind::kInvalidArgument);
    c.positionSeconds.reset();
    c.text = "";
    EXPECT_EQ(errorKindOf([&] { corpus->bundleLists().addComment(c); }),
              ErrorKind::kInvalidArgument);
    c.text = "x";
    c.bundleId = 999;
    EXPECT_EQ(errorKindOf([&] { corpus->bundleLists().addComment(c); }), ErrorKind::kNotFound);
    EXPECT_TRUE(corpus->bundleLists().comments(bundleId).empty());
}

TEST_F(BundleListStoreTest, RemovedCommentIsGoneAndAnUnknownOneIsNotFound) {
    schema::BundleComment c;
    c.bundleId = bundleId;
    c.author = "anna";
    c.text = "x";
    const schema::RowId id = corpus->bundleLists().addComment(c);
    corpus->bundleLists().removeComment(id);
    EXPECT_TRUE(corpus->bundleLists().comments(bundleId).empty());
    EXPECT_EQ(errorKindOf([&] { corpus->bundleLists().removeComment(id); }), ErrorKind::kNotFound);
}

TEST_F(BundleListStoreTest, RemovingABundleRemovesItsComments) {
    schema::BundleComment c;
    c.bundleId = bundleId;
    c.author = "anna";
    c.text = "x";
    corpus->bundleLists().addComment(c);
    corpus->sessions().removeBundle(bundleId);
    EXPECT_TRUE(corpus->bundleLists().comments(bundleId).empty());
}

TEST(BundleStatusTest, NamesReadBackAndHyphensAreAccepted) {
    for (BundleStatus s : {BundleStatus::kTodo, BundleStatus::kInProgress, BundleStatus::kFinished})
        EXPECT_EQ(schema::parseBundleStatus(schema::bundleStatusName(s)), s);
    EXPECT_EQ(schema::parseBundleStatus("In-Progress"), BundleStatus::kInProgress);
    EXPECT_FALSE(schema::parseBundleStatus("done").has_value());
}

}  // namespace
}  // namespace prosodb::db
