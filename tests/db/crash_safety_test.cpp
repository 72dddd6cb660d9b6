// tests/db/crash_safety_test.cpp: a writer killed mid-transaction leaves the state before or after.
#include <chrono>
#include <random>
#include <thread>

#include <gtest/gtest.h>
#include <signal.h>
#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>

#include "db/annotation_editor.h"
#include "db/corpus_checker.h"
#include "db/edit_log.h"
#include "db/hierarchy_store.h"
#include "db/transaction.h"
#include "tests/db/corpus_fixture.h"
#include "tests/support/annotation_generator.h"

namespace prosodb::db {
namespace {

constexpr int kBundles = 40;
constexpr std::int64_t kItems = 1000;

class CrashSafetyTest : public CorpusFixture {
protected:
    // In a child process: one transaction adding kBundles bundles of kItems items each.
    pid_t startImport() {
        const pid_t pid = fork();
        if (pid == 0) {
            try {
                Corpus c = Corpus::open(dir / "c.prosodb");
                const schema::Annotation a = testing::thesisAnnotation(kItems);
                Transaction t = c.transaction();
                for (int i = 0; i < kBundles; ++i) {
                    schema::Bundle b = c.sessions().bundle(bundleId);
                    b.name = "import" + std::to_string(i);
                    const auto id = c.sessions().addBundle(b);
                    c.hierarchy().writeAnnotation(id, a);
                }
                t.commit();
            } catch (...) {
                _exit(3);
            }
            _exit(0);
        }
        return pid;
    }

    // In a child process: edits without end, each its own transaction, moving the end of the
    // first Phonetic segment of thesisAnnotation(100) (id 59) between samples 120 and 180.
    pid_t startEdits() {
        const pid_t pid = fork();
        if (pid == 0) {
            try {
                Corpus c = Corpus::open(dir / "c.prosodb");
                AnnotationEditor editor(c, "crash-test");
                for (std::int64_t i = 0;; ++i) {
                    editor.moveBoundary(bundleId, "Phonetic", 59, BoundarySide::kEnd,
                                        120 + (i * 7) % 60);
                }
            } catch (...) {
                _exit(3);
            }
        }
        return pid;
    }

    static std::string integrity(const std::filesystem::path& path) {
        sqlite3* db = nullptr;
        sqlite3_open(path.c_str(), &db);
        sqlite3_stmt* q = nullptr;
        sqlite3_prepare_v2(db, "PRAGMA integrity_check", -1, &q, nullptr);
        std::string result = sqlite3_step(q) == SQLITE_ROW
                                 ? reinterpret_cast<const char*>(sqlite3_column_text(q, 0))
                                 : "";
        sqlite3_finalize(q);
        sqlite3_close(db);
        return result;
    }
};

TEST_F(CrashSafetyTest, ImportKilledAtRandomPointsLeavesTheCorpusBeforeOrAfter) {
    corpus.reset();
    std::mt19937 random(20261212);
    int before = 0;
    int after = 0;
    for (int round = 0; round < 12; ++round) {
        std::size_t bundlesBefore = 0;
        {
            Corpus c = Corpus::open(dir / "c.prosodb");
            // Start each round from the state of the previous one, without the imported bundles.
            Transaction t = c.transaction();
            for (const auto& b : c.sessions().bundles()) {
                if (b.id != bundleId) c.sessions().removeBundle(b.id);
            }
            t.commit();
            bundlesBefore = c.sessions().bundles().size();
        }
        const pid_t pid = startImport();
        std::this_thread::sleep_for(
            std::chrono::milliseconds(std::uniform_int_distribution<int>(5, 900)(random)));
        kill(pid, SIGKILL);
        int status = 0;
        waitpid(pid, &status, 0);

        ASSERT_EQ(integrity(dir / "c.prosodb"), "ok") << "round " << round;
        Corpus c = Corpus::open(dir / "c.prosodb");
        const std::size_t bundles = c.sessions().bundles().size();
        const std::int64_t items = [&] {
            std::int64_t n = 0;
            for (const auto& l : c.hierarchy().itemCounts()) n += l.items;
            return n;
        }();
        if (bundles == bundlesBefore) {
            ++before;
            EXPECT_EQ(items, 0) << "round " << round;
        } else {
            ++after;
            EXPECT_EQ(bundles, bundlesBefore + kBundles) << "round " << round;
            EXPECT_EQ(items, kBundles * kItems) << "round " << round;
        }
    }
    // The kill times span the import, so both outcomes should have been seen at least once;
    // if not, the test still proved atomicity, and says so.
    RecordProperty("killed_before_commit", before);
    RecordProperty("finished_before_kill", after);
    EXPECT_GT(before, 0);
}

TEST_F(CrashSafetyTest, EditsKilledAtRandomPointsLeaveEachEditWholeWithItsLogEntry) {
    corpus->hierarchy().writeAnnotation(bundleId, testing::thesisAnnotation(100));
    corpus.reset();
    std::mt19937 random(20261213);
    for (int round = 0; round < 10; ++round) {
        const pid_t pid = startEdits();
        std::this_thread::sleep_for(
            std::chrono::milliseconds(std::uniform_int_distribution<int>(20, 400)(random)));
        kill(pid, SIGKILL);
        int status = 0;
        waitpid(pid, &status, 0);
        ASSERT_TRUE(WIFSIGNALED(status))
            << "the editing child stopped by itself, status " << status;

        ASSERT_EQ(integrity(dir / "c.prosodb"), "ok") << "round " << round;
        Corpus c = Corpus::open(dir / "c.prosodb");
        const auto log = c.editLog().entries(std::nullopt, 1);
        const auto phones = c.hierarchy().items(bundleId, "Phonetic");
        const std::int64_t end = *phones[0].sampleStart + *phones[0].sampleDur + 1;
        if (log.empty()) {
            EXPECT_EQ(end, 101) << "round " << round;
        } else {
            // The newest logged edit is exactly the state on disk: edit and entry landed together.
            EXPECT_NE(log[0].after.find("\"dur\":" + std::to_string(end - 1)), std::string::npos)
                << "round " << round << ": on disk the boundary is at " << end << ", the log says "
                << log[0].after;
            EXPECT_EQ(*phones[1].sampleStart, end) << "round " << round;
        }
        for (const CheckProblem& p : c.checker().run()) {
            EXPECT_NE(p.severity, Severity::kError)
                << "round " << round << ": " << p.place << ": " << p.message;
        }
    }
    // The kills came after edits had landed, or the test proved nothing about edits.
    EXPECT_GT(Corpus::open(dir / "c.prosodb").editLog().entries().size(), 10u);
}

TEST_F(CrashSafetyTest, ReaderSeesOneSnapshotWhileAnotherProcessWrites) {
    Corpus reader = Corpus::open(dir / "c.prosodb");
    const pid_t pid = startImport();
    for (int i = 0; i < 50; ++i) {
        const std::size_t now = reader.sessions().bundles().size();
        EXPECT_TRUE(now == 1 || now == 1 + kBundles) << now;
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    int status = 0;
    waitpid(pid, &status, 0);
    EXPECT_EQ(WEXITSTATUS(status), 0);
    EXPECT_EQ(reader.sessions().bundles().size(), 1u + kBundles);
}

}  // namespace
}  // namespace prosodb::db
