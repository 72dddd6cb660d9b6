// tests/db/corpus_fixture.h: a fresh corpus in a temporary folder, with one session and bundle.
#pragma once

#include <optional>

#include <gtest/gtest.h>

#include "db/corpus.h"
#include "db/session_store.h"
#include "schema/error.h"
#include "tests/support/temp_dir.h"

namespace prosodb::db {

class CorpusFixture : public ::testing::Test {
protected:
    void SetUp() override {
        corpus.emplace(Corpus::create(dir / "c.prosodb"));
        schema::Session session;
        session.name = "0000";
        sessionId = corpus->sessions().addSession(session);
        bundleId = addBundle("msajc003", 58089);
    }

    schema::RowId addBundle(const std::string& name, std::int64_t samples) {
        schema::Bundle b;
        b.sessionId = sessionId;
        b.name = name;
        b.sampleRate = 20000;
        b.samples = samples;
        b.channels = 1;
        b.media.path = name + ".wav";
        b.media.format = "WAV";
        b.media.size = 2 * samples + 44;
        b.media.sha256 = std::string(64, 'a');
        return corpus->sessions().addBundle(b);
    }

    testing::TempDir dir;
    std::optional<Corpus> corpus;
    schema::RowId sessionId = 0;
    schema::RowId bundleId = 0;
};

// Runs `f` and returns the kind of schema::Error it throws; fails the test when it throws none.
template <typename F>
std::optional<schema::ErrorKind> errorKindOf(F&& f) {
    try {
        f();
    } catch (const schema::Error& e) {
        return e.kind();
    }
    ADD_FAILURE() << "expected a schema::Error";
    return std::nullopt;
}

}  // namespace prosodb::db
