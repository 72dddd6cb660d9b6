// tests/db/rig_fit_store_test.cpp: rigs, fits and the edit log.
#include <gtest/gtest.h>

#include "db/edit_log.h"
#include "db/fit_store.h"
#include "db/rig_store.h"
#include "db/take_store.h"
#include "db/transaction.h"
#include "tests/db/corpus_fixture.h"

namespace prosodb::db {
namespace {

using schema::ErrorKind;

class RigFitStoreTest : public CorpusFixture {
protected:
    schema::RowId addRig() {
        return corpus->rigs().add({0, "default", R"({"markers":[]})", std::string(64, 'c'), ""});
    }
    schema::RowId addTake() {
        schema::MocapTake t;
        t.bundleId = bundleId;
        t.name = "raw";
        t.frames = 2;
        t.markerNames = {"a"};
        t.positions.assign(6, 0.0f);
        t.valid.assign(2, 1);
        return corpus->takes().add(t);
    }
    schema::Fit fit(schema::RowId take, schema::RowId rig) {
        schema::Fit f;
        f.takeId = take;
        f.rigId = rig;
        f.method = "lm";
        f.frames = 2;
        f.parameters = 19;
        f.stages = 2;
        f.values.assign(38, 0.25);
        f.errors = {1.5, 0.8, 1.4, 0.7};
        f.outcomes = {0, 1};
        f.noiseFloor = 0.3;
        return f;
    }
};

TEST_F(RigFitStoreTest, RigIsFoundByNameWithItsJsonAndHash) {
    addRig();
    const auto rig = corpus->rigs().find("default");
    ASSERT_TRUE(rig.has_value());
    EXPECT_EQ(rig->json, R"({"markers":[]})");
    EXPECT_EQ(rig->sha256, std::string(64, 'c'));
    EXPECT_EQ(corpus->rigs().list().size(), 1u);
}

TEST_F(RigFitStoreTest, RigWithABadHashOrATakenNameIsRefused) {
    addRig();
    EXPECT_EQ(errorKindOf([&] { addRig(); }), ErrorKind::kConflict);
    EXPECT_EQ(errorKindOf([&] {
                  corpus->rigs().add({0, "x", "{}", "ABC", ""});
              }),
              ErrorKind::kInvalidArgument);
}

TEST_F(RigFitStoreTest, FitReadsBackFrameByFrame) {
    const auto id = corpus->fits().add(fit(addTake(), addRig()));
    const schema::Fit f = corpus->fits().get(id);
    EXPECT_EQ(f.values.size(), 38u);
    EXPECT_EQ(f.errors, (std::vector<double>{1.5, 0.8, 1.4, 0.7}));
    EXPECT_EQ(f.outcomes, (std::vector<std::uint8_t>{0, 1}));
    EXPECT_EQ(f.noiseFloor, 0.3);
    EXPECT_EQ(corpus->fits().list()[0].method, "lm");
}

TEST_F(RigFitStoreTest, FitOfTheWrongShapeOrForAnUnknownTakeIsRefused) {
    const auto take = addTake();
    const auto rig = addRig();
    schema::Fit f = fit(take, rig);
    f.values.pop_back();
    EXPECT_EQ(errorKindOf([&] { corpus->fits().add(f); }), ErrorKind::kInvalidArgument);
    EXPECT_EQ(errorKindOf([&] { corpus->fits().add(fit(999, rig)); }), ErrorKind::kNotFound);
}

TEST_F(RigFitStoreTest, RemovingTheTakeRemovesItsFits) {
    const auto take = addTake();
    corpus->fits().add(fit(take, addRig()));
    corpus->takes().remove(take);
    EXPECT_TRUE(corpus->fits().list().empty());
}

TEST_F(RigFitStoreTest, EditLogKeepsEntriesInOrderAndTracksUndo) {
    EditLog& log = corpus->editLog();
    const auto first = log.append({0, "", "anna", bundleId, "move-boundary", R"({"sample":100})",
                                   R"({"sample":120})", false});
    log.append(
        {0, "", "anna", bundleId, "set-label", R"({"label":"a"})", R"({"label":"b"})", false});
    auto entries = log.entries(bundleId);
    ASSERT_EQ(entries.size(), 2u);
    EXPECT_EQ(entries[0].operation, "move-boundary");
    EXPECT_FALSE(entries[0].time.empty());
    log.setUndone(first, true);
    EXPECT_TRUE(log.entries()[0].undone);
    log.discardUndone();
    EXPECT_EQ(log.entries().size(), 1u);
    EXPECT_EQ(log.entries(std::nullopt, 1).size(), 1u);
    EXPECT_EQ(errorKindOf([&] { log.setUndone(first, false); }), ErrorKind::kNotFound);
    EXPECT_EQ(errorKindOf([&] {
                  log.append({0, "", "", bundleId, "x", "{}", "{}", false});
              }),
              ErrorKind::kInvalidArgument);
}

TEST_F(RigFitStoreTest, EditAndItsLogEntryLandTogetherOrNotAtAll) {
    {
        Transaction t = corpus->transaction();
        corpus->editLog().append({0, "", "anna", bundleId, "set-label", "{}", "{}", false});
    }
    EXPECT_TRUE(corpus->editLog().entries().empty());
}

}  // namespace
}  // namespace prosodb::db
