// tests/db/transaction_test.cpp: all-or-nothing writes, nesting, and a second writer.
#include "db/transaction.h"

#include <gtest/gtest.h>

#include "db/session_store.h"
#include "tests/db/corpus_fixture.h"

namespace prosodb::db {
namespace {

using schema::ErrorKind;
using TransactionTest = CorpusFixture;

TEST_F(TransactionTest, UncommittedTransactionLeavesTheCorpusAsItWas) {
    {
        Transaction t = corpus->transaction();
        addBundle("a", 10);
        addBundle("b", 10);
    }
    EXPECT_EQ(corpus->sessions().bundles().size(), 1u);
}

TEST_F(TransactionTest, FailureMidwayRollsBackTheEarlierWrites) {
    try {
        Transaction t = corpus->transaction();
        addBundle("a", 10);
        addBundle("msajc003", 10);  // Conflict: the bundle exists.
        t.commit();
    } catch (const schema::Error& e) {
        EXPECT_EQ(e.kind(), ErrorKind::kConflict);
    }
    EXPECT_EQ(corpus->sessions().bundles().size(), 1u);
}

TEST_F(TransactionTest, CommittedTransactionIsVisibleAfterReopening) {
    {
        Transaction t = corpus->transaction();
        addBundle("a", 10);
        t.commit();
    }
    corpus.reset();
    Corpus again = Corpus::open(dir / "c.prosodb");
    EXPECT_EQ(again.sessions().bundles().size(), 2u);
}

TEST_F(TransactionTest, InnerRollbackKeepsTheOuterWrites) {
    Transaction outer = corpus->transaction();
    addBundle("a", 10);
    {
        Transaction inner = corpus->transaction();
        addBundle("b", 10);
    }
    outer.commit();
    EXPECT_EQ(corpus->sessions().bundles().size(), 2u);
}

TEST_F(TransactionTest, SecondWriterGetsCorpusIsBusy) {
    Corpus other = Corpus::open(dir / "c.prosodb");
    Transaction t = corpus->transaction();
    addBundle("a", 10);
    try {
        Transaction second = other.transaction();
        FAIL() << "a second writer got the lock";
    } catch (const schema::Error& e) {
        EXPECT_EQ(e.kind(), ErrorKind::kBusy);
        EXPECT_NE(std::string(e.what()).find("corpus is busy"), std::string::npos);
    }
    // A reader still sees the last committed state.
    EXPECT_EQ(other.sessions().bundles().size(), 1u);
    t.commit();
    EXPECT_EQ(other.sessions().bundles().size(), 2u);
}

}  // namespace
}  // namespace prosodb::db
