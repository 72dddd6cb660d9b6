// tests/bench/eql_bench.cpp: EQL queries, warm, on the ae database copied 1,430 times (10,010
// bundles, 1.05 million items), the corpus emuR's figures in issue 4 were measured on.
#include <filesystem>

#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include "db/eql/query_engine.h"
#include "tests/bench/ae_copies_corpus.h"

namespace {

namespace fs = std::filesystem;
using namespace prosodb;

void runQuery(benchmark::State& state, const char* eql) {
    const fs::path* corpus = testing::aeCopiesCorpus();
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

const bool kRegistered = [] {
    for (const testing::AeCopiesQuery& c : testing::kAeCopiesQueries) {
        benchmark::RegisterBenchmark(fmt::format("BM_Eql/{}", c.name).c_str(), runQuery, c.eql)
            ->Unit(benchmark::kMillisecond);
    }
    return true;
}();

}  // namespace

BENCHMARK_MAIN();
