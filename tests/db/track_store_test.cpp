// tests/db/track_store_test.cpp: tracks stored, replaced, listed and refused.
#include "db/track_store.h"

#include <gtest/gtest.h>

#include "db/session_store.h"
#include "tests/db/corpus_fixture.h"

namespace prosodb::db {
namespace {

using schema::ErrorKind;

class TrackStoreTest : public CorpusFixture {
protected:
    schema::Track f0() {
        schema::Track t;
        t.bundleId = bundleId;
        t.name = "f0";
        t.startTime = 0.026;
        t.frameRate = 100;
        t.unit = "Hz";
        t.algorithm = "praat-ac";
        t.settings = R"({"pitch_floor":75})";
        t.values = {0, 0, 120.5, 121.25, 0};
        return t;
    }
};

TEST_F(TrackStoreTest, TrackReadsBackValueForValue) {
    corpus->tracks().put(f0());
    const auto t = corpus->tracks().find(bundleId, "f0");
    ASSERT_TRUE(t.has_value());
    EXPECT_EQ(t->values, f0().values);
    EXPECT_DOUBLE_EQ(t->startTime, 0.026);
    EXPECT_EQ(t->frames(), 5);
    EXPECT_EQ(t->algorithm, "praat-ac");
    EXPECT_EQ(t->settings, R"({"pitch_floor":75})");
    EXPECT_FALSE(t->created.empty());
}

TEST_F(TrackStoreTest, PuttingATrackAgainReplacesIt) {
    corpus->tracks().put(f0());
    schema::Track other = f0();
    other.values = {1, 2, 3};
    corpus->tracks().put(other);
    EXPECT_EQ(corpus->tracks().find(bundleId, "f0")->values.size(), 3u);
    EXPECT_EQ(corpus->tracks().list().size(), 1u);
}

TEST_F(TrackStoreTest, MultiColumnTrackKeepsItsShape) {
    schema::Track fm = f0();
    fm.name = "fm";
    fm.columns = 4;
    fm.values = {500, 1500, 2500, 3500, 510, 1510, 2510, 3510};
    corpus->tracks().put(fm);
    const auto list = corpus->tracks().list(bundleId);
    ASSERT_EQ(list.size(), 1u);
    EXPECT_EQ(list[0].frames, 2);
    EXPECT_EQ(list[0].columns, 4);
}

TEST_F(TrackStoreTest, PartialFramesOrABadRateAreRefused) {
    schema::Track t = f0();
    t.columns = 2;
    EXPECT_EQ(errorKindOf([&] { corpus->tracks().put(t); }), ErrorKind::kInvalidArgument);
    t = f0();
    t.frameRate = 0;
    EXPECT_EQ(errorKindOf([&] { corpus->tracks().put(t); }), ErrorKind::kInvalidArgument);
    t = f0();
    t.bundleId = 999;
    EXPECT_EQ(errorKindOf([&] { corpus->tracks().put(t); }), ErrorKind::kNotFound);
}

TEST_F(TrackStoreTest, RemovedTrackIsGone) {
    corpus->tracks().put(f0());
    corpus->tracks().remove(bundleId, "f0");
    EXPECT_FALSE(corpus->tracks().find(bundleId, "f0").has_value());
    EXPECT_EQ(errorKindOf([&] { corpus->tracks().remove(bundleId, "f0"); }), ErrorKind::kNotFound);
}

TEST_F(TrackStoreTest, RemovingTheBundleRemovesItsTracks) {
    corpus->tracks().put(f0());
    corpus->sessions().removeBundle(bundleId);
    EXPECT_TRUE(corpus->tracks().list().empty());
}

}  // namespace
}  // namespace prosodb::db
