// tests/db/eql/ae_fixture.h: the ae emuDB imported once per test suite (by the prosodb program, so
// that db_tests links the db layer alone), with a query engine on it.
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <utility>

#include "tests/support/cli_runner.h"
#include "tests/support/temp_dir.h"
#include <gtest/gtest.h>

#include "db/corpus.h"
#include "db/eql/query_engine.h"
#include "schema/error.h"

namespace prosodb {

// The ae emuDB (with its SSFF tracks) imported once per suite; derive a suite from it.
class EqlAeFixture : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        const std::filesystem::path ae = testing::sharedData() / "emu-ae/ae_emuDB";
        if (testing::sharedData().empty() || !std::filesystem::exists(ae)) return;
        s_dir = std::make_unique<testing::TempDir>();
        s_corpus = *s_dir / "ae.prosodb";
        db::Corpus::create(s_corpus);
        const testing::CliResult imported =
            testing::runCli({"import", "emudb", s_corpus.string(), ae.string()});
        ASSERT_EQ(imported.exitCode, 0) << imported.err;
    }
    static void TearDownTestSuite() { s_dir.reset(); }

    void SetUp() override {
        if (!s_dir) GTEST_SKIP() << "needs ../shared/data/emu-ae/ae_emuDB, which is not there";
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

    static inline std::unique_ptr<testing::TempDir> s_dir;
    static inline std::filesystem::path s_corpus;
    std::unique_ptr<db::eql::QueryEngine> engine;
};

}  // namespace prosodb
