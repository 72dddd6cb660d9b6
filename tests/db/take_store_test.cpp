// tests/db/take_store_test.cpp: motion-capture takes, raw and derived.
#include "db/take_store.h"

#include <gtest/gtest.h>

#include "tests/db/corpus_fixture.h"

namespace prosodb::db {
namespace {

using schema::ErrorKind;

class TakeStoreTest : public CorpusFixture {
protected:
    schema::MocapTake take(std::int64_t frames = 3) {
        schema::MocapTake t;
        t.bundleId = bundleId;
        t.name = "raw";
        t.sourceFile = "a01.c3d";
        t.frameRate = 120;
        t.frames = frames;
        t.markerNames = {"jig1:LOH", "sk:\"ULIP\"", "sk:LLIP"};
        t.audioOffset = -0.25;
        for (std::int64_t i = 0; i < frames * 9; ++i)
            t.positions.push_back(static_cast<float>(i) * 0.5f);
        t.valid.assign(static_cast<std::size_t>(frames * 3), 1);
        t.valid[1] = 0;
        return t;
    }
};

TEST_F(TakeStoreTest, TakeReadsBackWithMarkersPositionsAndValidity) {
    const auto id = corpus->takes().add(take());
    const schema::MocapTake t = corpus->takes().get(id);
    EXPECT_EQ(t.markerNames, take().markerNames);
    EXPECT_EQ(t.positions, take().positions);
    EXPECT_EQ(t.valid, take().valid);
    EXPECT_DOUBLE_EQ(t.audioOffset, -0.25);
    EXPECT_DOUBLE_EQ(t.frameRate, 120);
    const auto list = corpus->takes().list(bundleId);
    ASSERT_EQ(list.size(), 1u);
    EXPECT_EQ(list[0].markers, 3u);
    EXPECT_EQ(list[0].frames, 3);
}

TEST_F(TakeStoreTest, DerivedTakeKeepsItsSourceTransformsAndResiduals) {
    const auto raw = corpus->takes().add(take(2));
    schema::MocapTake aligned = take(2);
    aligned.name = "aligned";
    aligned.sourceTakeId = raw;
    aligned.derivation = "head-aligned";
    aligned.transforms.assign(24, 0.0);
    aligned.transforms[0] = 1;
    aligned.residuals = {0.1f, 0.2f};
    const auto id = corpus->takes().add(aligned);
    const schema::MocapTake back = corpus->takes().get(id);
    EXPECT_EQ(back.sourceTakeId, raw);
    EXPECT_EQ(back.transforms, aligned.transforms);
    EXPECT_EQ(back.residuals, aligned.residuals);
    corpus->takes().remove(raw);
    EXPECT_TRUE(corpus->takes().list().empty());
}

TEST_F(TakeStoreTest, ListingGivesEachTakesSourceAndSettings) {
    schema::MocapTake raw = take(2);
    raw.settings = R"({"synthetic":"SYNTHETIC: test"})";
    const auto rawId = corpus->takes().add(raw);
    schema::MocapTake aligned = take(2);
    aligned.name = "aligned";
    aligned.sourceTakeId = rawId;
    aligned.derivation = "head-aligned";
    corpus->takes().add(aligned);
    const auto list = corpus->takes().list(bundleId);
    ASSERT_EQ(list.size(), 2u);
    EXPECT_FALSE(list[0].sourceTakeId);
    EXPECT_EQ(list[0].settings, raw.settings);
    EXPECT_EQ(list[1].sourceTakeId, rawId);
    EXPECT_EQ(list[1].settings, "{}");
}

TEST_F(TakeStoreTest, PositionsThatDoNotMatchTheShapeAreRefused) {
    schema::MocapTake t = take();
    t.positions.pop_back();
    EXPECT_EQ(errorKindOf([&] { corpus->takes().add(t); }), ErrorKind::kInvalidArgument);
    t = take();
    t.valid.push_back(1);
    EXPECT_EQ(errorKindOf([&] { corpus->takes().add(t); }), ErrorKind::kInvalidArgument);
    t = take();
    t.residuals = {1.0f};
    EXPECT_EQ(errorKindOf([&] { corpus->takes().add(t); }), ErrorKind::kInvalidArgument);
}

TEST_F(TakeStoreTest, DuplicateNameOrUnknownBundleIsRefused) {
    corpus->takes().add(take());
    EXPECT_EQ(errorKindOf([&] { corpus->takes().add(take()); }), ErrorKind::kConflict);
    schema::MocapTake t = take();
    t.name = "other";
    t.bundleId = 999;
    EXPECT_EQ(errorKindOf([&] { corpus->takes().add(t); }), ErrorKind::kNotFound);
    EXPECT_EQ(errorKindOf([&] { corpus->takes().get(999); }), ErrorKind::kNotFound);
}

}  // namespace
}  // namespace prosodb::db
