// tests/db/eql/ae_fixture.h: the ae emuDB imported once per build (by the prosodb program, so that
// db_tests links the db layer alone), with a query engine on it.
#pragma once

#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <utility>

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/file.h>
#include <unistd.h>

#include "db/corpus.h"
#include "db/eql/query_engine.h"
#include "schema/error.h"
#include "tests/support/cli_runner.h"
#include "tests/support/temp_dir.h"

namespace prosodb {

// The ae emuDB (with its SSFF tracks) as the prosodb program imports it, made once per build of
// the program and shared by every test process, which only read it: tests/eql-scratch/ beside the
// program's bin/ folder, named by the program's size and time so that a rebuilt program imports
// again. A lock makes parallel ctest processes wait for one import instead of each doing its own;
// a marker file written after the import tells a finished corpus from one a killed run left.
inline std::filesystem::path sharedAeCorpus(const std::filesystem::path& ae) {
    namespace fs = std::filesystem;
    const fs::path program = PROSODB_CLI;
    const fs::path dir = program.parent_path().parent_path() / "tests" / "eql-scratch";
    fs::create_directories(dir);
    const auto stamp =
        static_cast<unsigned long long>(fs::last_write_time(program).time_since_epoch().count()) ^
        static_cast<unsigned long long>(fs::file_size(program));
    const fs::path corpus = dir / ("ae-" + std::to_string(stamp) + ".prosodb");
    const fs::path done = corpus.string() + ".done";
    const int lock = ::open((dir / "ae.lock").c_str(), O_CREAT | O_RDWR, 0644);
    if (lock < 0 || ::flock(lock, LOCK_EX) != 0) {
        ADD_FAILURE() << "cannot lock " << dir / "ae.lock";
        if (lock >= 0) ::close(lock);
        return {};
    }
    if (!fs::exists(done)) {
        for (const fs::directory_entry& old : fs::directory_iterator(dir)) {
            if (old.path().filename().string().rfind("ae-", 0) == 0) fs::remove(old.path());
        }
        db::Corpus::create(corpus);
        const testing::CliResult imported =
            testing::runCli({"import", "emudb", corpus.string(), ae.string()});
        if (imported.exitCode == 0) {
            std::ofstream(done) << "imported\n";
        } else {
            ADD_FAILURE() << "prosodb import emudb failed: " << imported.err;
        }
    }
    ::flock(lock, LOCK_UN);
    ::close(lock);
    return fs::exists(done) ? corpus : fs::path();
}

// A query engine on the shared ae corpus; derive a suite from it.
class EqlAeFixture : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        const std::filesystem::path ae = testing::sharedData() / "emu-ae/ae_emuDB";
        if (testing::sharedData().empty() || !std::filesystem::exists(ae)) return;
        s_corpus = sharedAeCorpus(ae);
    }

    void SetUp() override {
        if (testing::sharedData().empty() ||
            !std::filesystem::exists(testing::sharedData() / "emu-ae/ae_emuDB")) {
            GTEST_SKIP() << "needs ../shared/data/emu-ae/ae_emuDB, which is not there";
        }
        ASSERT_FALSE(s_corpus.empty()) << "the shared ae corpus could not be made";
        engine = std::make_unique<db::eql::QueryEngine>(s_corpus);
    }

    db::eql::ResultList q(const std::string& eql, const db::eql::QueryOptions& options = {}) {
        return engine->query(eql, options);
    }

    // The kind and the 1-based character an error of the query points at.
    std::pair<schema::ErrorKind, int> failure(const std::string& eql) {
        try {
            q(eql);
        } catch (const schema::Error& e) {
            const std::string prefix = "query, character ";
            if (e.where().rfind(prefix, 0) != 0) return {e.kind(), 0};
            return {e.kind(), std::stoi(e.where().substr(prefix.size()))};
        }
        ADD_FAILURE() << eql << " did not fail";
        return {schema::ErrorKind::kInvalidArgument, -1};
    }

    static inline std::filesystem::path s_corpus;
    std::unique_ptr<db::eql::QueryEngine> engine;
};

}  // namespace prosodb
