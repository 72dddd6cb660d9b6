// tests/bench/store_bench.cpp: writing and reading a million items with labels and links.
#include <vector>

#include <benchmark/benchmark.h>

#include "db/corpus.h"
#include "db/hierarchy_store.h"
#include "db/session_store.h"
#include "db/transaction.h"
#include "tests/support/annotation_generator.h"
#include "tests/support/temp_dir.h"

namespace {

using namespace prosodb;

constexpr std::int64_t kItemsPerBundle = 1000;

std::vector<schema::RowId> addBundles(db::Corpus& corpus, std::int64_t bundles) {
    schema::Session session;
    session.name = "0000";
    const auto sessionId = corpus.sessions().addSession(session);
    std::vector<schema::RowId> ids;
    db::Transaction t = corpus.transaction();
    for (std::int64_t i = 0; i < bundles; ++i) {
        schema::Bundle b;
        b.sessionId = sessionId;
        b.name = "b" + std::to_string(i);
        b.sampleRate = 16000;
        b.samples = 1'000'000;
        b.media.path = b.name + ".wav";
        b.media.sha256 = std::string(64, 'a');
        ids.push_back(corpus.sessions().addBundle(b));
    }
    t.commit();
    return ids;
}

// Writes `bundles` × 1,000 items (with one label each and a link to the level above), all in
// one transaction, into a fresh corpus.
void BM_WriteItems(benchmark::State& state) {
    const std::int64_t bundles = state.range(0);
    const schema::Annotation annotation = testing::thesisAnnotation(kItemsPerBundle);
    for (auto _ : state) {
        state.PauseTiming();
        testing::TempDir dir;
        db::Corpus corpus = db::Corpus::create(dir / "bench.prosodb");
        const auto ids = addBundles(corpus, bundles);
        state.ResumeTiming();
        db::Transaction t = corpus.transaction();
        for (const auto id : ids) corpus.hierarchy().writeAnnotation(id, annotation);
        t.commit();
    }
    state.counters["items"] = static_cast<double>(bundles * kItemsPerBundle);
    state.counters["links"] =
        static_cast<double>(bundles * static_cast<std::int64_t>(annotation.links.size()));
    state.SetItemsProcessed(state.iterations() * bundles * kItemsPerBundle);
}

// Reads back every bundle's items, labels and links from a corpus of `bundles` × 1,000 items.
void BM_ReadItems(benchmark::State& state) {
    const std::int64_t bundles = state.range(0);
    testing::TempDir dir;
    db::Corpus corpus = db::Corpus::create(dir / "bench.prosodb");
    const auto ids = addBundles(corpus, bundles);
    const schema::Annotation annotation = testing::thesisAnnotation(kItemsPerBundle);
    {
        db::Transaction t = corpus.transaction();
        for (const auto id : ids) corpus.hierarchy().writeAnnotation(id, annotation);
        t.commit();
    }
    std::size_t items = 0;
    for (auto _ : state) {
        items = 0;
        for (const auto id : ids) items += corpus.hierarchy().readAnnotation(id).items.size();
        benchmark::DoNotOptimize(items);
    }
    state.counters["items"] = static_cast<double>(items);
    state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(items));
}

BENCHMARK(BM_WriteItems)->Arg(10)->Arg(1000)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_ReadItems)->Arg(10)->Arg(1000)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
