// tests/bench/eql_bench.cpp: EQL queries, warm, on the ae database copied 1,430 times (10,010
// bundles, 1.05 million items), the corpus emuR's figures in issue 4 were measured on.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <vector>

#include <fmt/format.h>

#include "app/pipeline/import_emudb.h"
#include "db/corpus.h"
#include "db/eql/query_engine.h"
#include "db/hierarchy_store.h"
#include "db/session_store.h"
#include "db/transaction.h"
#include "schema/error.h"
#include "tests/support/temp_dir.h"

namespace {

namespace fs = std::filesystem;
using namespace prosodb;

constexpr int kCopies = 1430;

// The big corpus is cached under the system's temporary folder between runs, since writing
// it takes about half a minute; it is rebuilt when missing or of the wrong size.
fs::path cachedCorpusPath() { return fs::temp_directory_path() / fmt::format("prosodb-eql-bench-ae{}.prosodb", kCopies); }

bool complete(const fs::path& path) {
    if (!fs::exists(path)) return false;
    try {
        db::Corpus corpus = db::Corpus::open(path, db::OpenMode::kReadOnly);
        return corpus.sessions().bundles().size() == static_cast<std::size_t>(kCopies) * 7;
    } catch (const schema::Error&) {
        return false;
    }
}

// Session NNNN holds copy NNNN of the seven ae bundles, written through the store's API.
void buildCorpus(const fs::path& path) {
    const fs::path ae = testing::sharedData() / "emu-ae/ae_emuDB";
    testing::TempDir dir;
    db::Corpus source = db::Corpus::create(dir / "ae.prosodb");
    pipeline::EmuDbImportOptions options;
    options.tracks = false;
    pipeline::importEmuDb(source, ae, options);
    const std::vector<schema::Bundle> bundles = source.sessions().bundles();
    std::vector<schema::Annotation> annotations;
    for (const schema::Bundle& b : bundles) annotations.push_back(source.hierarchy().readAnnotation(b.id));

    const fs::path part = path.string() + ".part";
    fs::remove(part);
    {
        db::CreateOptions create;
        create.hierarchy = source.hierarchy().definitions();
        db::Corpus corpus = db::Corpus::create(part, create);
        db::Transaction t = corpus.transaction();
        for (int c = 0; c < kCopies; ++c) {
            schema::Session session;
            session.name = fmt::format("{:04}", c);
            const schema::RowId sessionId = corpus.sessions().addSession(session);
            for (std::size_t i = 0; i < bundles.size(); ++i) {
                schema::Bundle b = bundles[i];
                b.id = 0;
                b.sessionId = sessionId;
                b.media.path = (ae / "0000_ses" / (b.name + "_bndl") / (b.name + ".wav")).string();
                corpus.hierarchy().writeAnnotation(corpus.sessions().addBundle(b), annotations[i]);
            }
        }
        t.commit();
    }
    fs::rename(part, path);
}

const fs::path* bigCorpus() {
    static bool tried = false;
    static fs::path path;
    if (!tried) {
        tried = true;
        if (testing::sharedData().empty() || !fs::exists(testing::sharedData() / "emu-ae/ae_emuDB")) return nullptr;
        path = cachedCorpusPath();
        if (!complete(path)) buildCorpus(path);
    }
    return path.empty() ? nullptr : &path;
}

void runQuery(benchmark::State& state, const char* eql) {
    const fs::path* corpus = bigCorpus();
    if (!corpus) {
        state.SkipWithError("needs ../shared/data/emu-ae/ae_emuDB");
        return;
    }
    db::eql::QueryEngine engine(*corpus);
    std::size_t rows = engine.query(eql).size();  // Warm the page cache and the catalog.
    for (auto _ : state) {
        rows = engine.query(eql).size();
        benchmark::DoNotOptimize(rows);
    }
    state.counters["rows"] = static_cast<double>(rows);
}

struct Case {
    const char* name;
    const char* eql;
};

// emuR 2.6's times on this corpus (issue 4): 2.2 s, 2.6 s, 5-7.7 s, 6.5 s, 8.5 s, 8.3 s, 8.9 s.
const Case kCases[] = {
    {"label", "Phonetic == n"},
    {"regex", "Phonetic =~ '^[aeiou]'"},
    {"sequence3_segment", "[[Phonetic == N -> Phonetic == s] -> Phonetic == t]"},
    {"sequence3_item", "[[Phoneme == @ -> Phoneme == n] -> Phoneme == t]"},
    {"dominance_syllable_s", "[Syllable == S ^ #Phonetic == s]"},
    {"dominance_word_regex_s", "[Word =~ .* ^ #Phonetic == s]"},
    {"num_word_syllable", "Num(Word, Syllable) >= 2"},
    {"start_word_syllable", "Start(Word, Syllable) == 1"},
};

const bool kRegistered = [] {
    for (const Case& c : kCases) {
        benchmark::RegisterBenchmark(fmt::format("BM_Eql/{}", c.name).c_str(), runQuery, c.eql)
            ->Unit(benchmark::kMillisecond);
    }
    return true;
}();

}  // namespace

BENCHMARK_MAIN();
