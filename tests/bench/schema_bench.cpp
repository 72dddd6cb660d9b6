// tests/bench/schema_bench.cpp: schema commands and their undo on the ae copies corpus (10,010
// bundles, 1.05 million items): a change of the definitions alone, and a forced removal of a
// level with items in every bundle, whose undo writes them back. Each runs on a private copy.
#include <filesystem>

#include <benchmark/benchmark.h>

#include "db/annotation_editor.h"
#include "db/corpus.h"
#include "db/schema_editor.h"
#include "tests/bench/ae_copies_corpus.h"
#include "tests/support/temp_dir.h"

namespace {

using prosodb::db::AnnotationEditor;
using prosodb::db::Corpus;
using prosodb::db::SchemaEditor;

// A private copy of the cached corpus, so that the benchmark's edits touch nothing shared.
struct CopiedCorpus {
    prosodb::testing::TempDir dir;
    std::filesystem::path file;

    explicit CopiedCorpus(const std::filesystem::path& source) : file(dir / "ae.prosodb") {
        std::filesystem::copy_file(source, file);
    }
};

void BM_AddLabelGroupThenUndo(benchmark::State& state) {
    const std::filesystem::path* source = prosodb::testing::aeCopiesCorpus();
    if (!source) {
        state.SkipWithError("needs ../shared/data/emu-ae");
        return;
    }
    CopiedCorpus copy(*source);
    Corpus corpus = Corpus::open(copy.file);
    for (auto _ : state) {
        SchemaEditor(corpus, "bench")
            .addLabelGroup("Phonetic", "", "front", {"i:", "I", "e:", "E"});
        AnnotationEditor(corpus, "bench").undo();
    }
}
BENCHMARK(BM_AddLabelGroupThenUndo)->Unit(benchmark::kMillisecond);

// Tone: 54 items in each of the 7 ae bundles, 77,220 in all, with their links to Syllable.
void BM_RemoveToneLevelForced(benchmark::State& state) {
    const std::filesystem::path* source = prosodb::testing::aeCopiesCorpus();
    if (!source) {
        state.SkipWithError("needs ../shared/data/emu-ae");
        return;
    }
    CopiedCorpus copy(*source);
    Corpus corpus = Corpus::open(copy.file);
    for (auto _ : state) {
        SchemaEditor(corpus, "bench").removeLevel("Tone", true);
        state.PauseTiming();
        AnnotationEditor(corpus, "bench").undo();
        state.ResumeTiming();
    }
}
BENCHMARK(BM_RemoveToneLevelForced)->Unit(benchmark::kSecond)->Iterations(2);

void BM_UndoForcedToneRemoval(benchmark::State& state) {
    const std::filesystem::path* source = prosodb::testing::aeCopiesCorpus();
    if (!source) {
        state.SkipWithError("needs ../shared/data/emu-ae");
        return;
    }
    CopiedCorpus copy(*source);
    Corpus corpus = Corpus::open(copy.file);
    for (auto _ : state) {
        state.PauseTiming();
        SchemaEditor(corpus, "bench").removeLevel("Tone", true);
        state.ResumeTiming();
        AnnotationEditor(corpus, "bench").undo();
    }
}
BENCHMARK(BM_UndoForcedToneRemoval)->Unit(benchmark::kSecond)->Iterations(2);

}  // namespace

BENCHMARK_MAIN();
