// tests/studio/models/corpus_session_test.cpp: the session tells its observers before the corpus
// they reach through it goes, and what they see once the new one is open.
#include "app/studio/models/corpus_session.h"

#include <filesystem>
#include <vector>

#include <gtest/gtest.h>

#include "db/corpus.h"
#include "schema/error.h"
#include "tests/studio/qt_app.h"
#include "tests/support/temp_dir.h"

namespace prosodb::studio {
namespace {

namespace fs = std::filesystem;

class CorpusSessionTest : public ::testing::Test {
protected:
    void SetUp() override {
        testing::ensureQtApp();
        first = dir / "first.prosodb";
        second = dir / "second.prosodb";
        db::Corpus::create(first);
        db::Corpus::create(second);
    }

    testing::TempDir dir;
    fs::path first;
    fs::path second;
    CorpusSession session;
};

TEST_F(CorpusSessionTest, ReplacingTheCorpusEmitsAboutToCloseWhileTheOldCorpusIsStillOpen) {
    session.open(first);
    std::vector<fs::path> seen;
    QObject::connect(&session, &CorpusSession::aboutToClose, [&] {
        ASSERT_NE(session.corpus(), nullptr);
        seen.push_back(session.corpus()->path());
    });
    session.open(second);
    ASSERT_EQ(seen.size(), 1u);
    EXPECT_EQ(seen.front(), first);
}

TEST_F(CorpusSessionTest, ObserversOfOpenedSeeTheNewCorpusAndItsEngine) {
    session.open(first);
    std::vector<std::string> events;
    QObject::connect(&session, &CorpusSession::aboutToClose,
                     [&] { events.push_back("aboutToClose"); });
    QObject::connect(&session, &CorpusSession::opened, [&] {
        events.push_back("opened");
        ASSERT_NE(session.corpus(), nullptr);
        EXPECT_EQ(session.corpus()->path(), second);
        EXPECT_EQ(session.path(), second);
        EXPECT_NE(session.engine(), nullptr);
    });
    session.open(second);
    EXPECT_EQ(events, (std::vector<std::string>{"aboutToClose", "opened"}));
}

TEST_F(CorpusSessionTest, ClosingWithNoCorpusOpenEmitsNothing) {
    int emitted = 0;
    QObject::connect(&session, &CorpusSession::aboutToClose, [&] { ++emitted; });
    session.close();
    EXPECT_EQ(emitted, 0);
    EXPECT_FALSE(session.isOpen());
    EXPECT_EQ(session.corpus(), nullptr);
    EXPECT_TRUE(session.path().empty());
}

TEST_F(CorpusSessionTest, ClosingEmitsAboutToCloseThenLeavesNoCorpus) {
    session.open(first);
    bool openDuringSignal = false;
    QObject::connect(&session, &CorpusSession::aboutToClose,
                     [&] { openDuringSignal = session.isOpen(); });
    session.close();
    EXPECT_TRUE(openDuringSignal);
    EXPECT_FALSE(session.isOpen());
    EXPECT_EQ(session.engine(), nullptr);
    EXPECT_TRUE(session.path().empty());
}

TEST_F(CorpusSessionTest, AFileThatCannotBeOpenedLeavesTheOpenCorpusAndEmitsNothing) {
    session.open(first);
    int emitted = 0;
    QObject::connect(&session, &CorpusSession::aboutToClose, [&] { ++emitted; });
    QObject::connect(&session, &CorpusSession::opened, [&] { ++emitted; });
    EXPECT_THROW(session.open(dir / "missing.prosodb"), schema::Error);
    EXPECT_EQ(emitted, 0);
    ASSERT_TRUE(session.isOpen());
    EXPECT_EQ(session.path(), first);
}

}  // namespace
}  // namespace prosodb::studio
