// tests/bench/ae_copies_corpus.h: the ae database copied 1,430 times (10,010 bundles, 1.05 million
// items), the corpus emuR's figures in issue 4 were measured on, shared by the benchmarks that need
// it. Header-only: tests/bench builds one program per *_bench.cpp.
#pragma once

#include <filesystem>
#include <vector>

#include <fmt/format.h>

#include "app/pipeline/import_emudb.h"
#include "db/bulk_load.h"
#include "db/corpus.h"
#include "db/hierarchy_store.h"
#include "db/session_store.h"
#include "db/transaction.h"
#include "schema/error.h"
#include "schema/migrations.h"
#include "tests/support/temp_dir.h"

namespace prosodb::testing {

inline constexpr int kAeCopies = 1430;

struct AeCopiesQuery {
    const char* name;
    const char* eql;
};

// The queries of issue 4 (emuR 2.6's times on this corpus: 2.2 s, 2.6 s, 5-7.7 s, 6.5 s, 8.5 s,
// 8.3 s, 8.9 s), then two of issue 20.
inline constexpr AeCopiesQuery kAeCopiesQueries[] = {
    {"label", "Phonetic == n"},
    {"regex", "Phonetic =~ '^[aeiou]'"},
    {"sequence3_segment", "[[Phonetic == N -> Phonetic == s] -> Phonetic == t]"},
    {"sequence3_item", "[[Phoneme == @ -> Phoneme == n] -> Phoneme == t]"},
    {"dominance_syllable_s", "[Syllable == S ^ #Phonetic == s]"},
    {"dominance_word_regex_s", "[Word =~ .* ^ #Phonetic == s]"},
    {"num_word_syllable", "Num(Word, Syllable) >= 2"},
    {"start_word_syllable", "Start(Word, Syllable) == 1"},
    // A sequence under and over a domination (issue 20); before it, both gave no rows.
    {"dominance_tone_word_sequence", "[Tone =~ .* ^ [Text == her -> Text == friends]]"},
    {"dominance_word_sequence_tone", "[[Text == her -> Text == friends] ^ Tone =~ .*]"},
};

// The corpus is cached under the system's temporary folder between runs (and programs), since
// writing it takes a quarter of a minute; it is rebuilt when missing, of the wrong size or of an
// older schema. The name says its page size (16 KiB since db/corpus.cpp chose it).
inline std::filesystem::path aeCopiesCachePath() {
    return std::filesystem::temp_directory_path() /
           fmt::format("prosodb-eql-bench-ae{}-p16k.prosodb", kAeCopies);
}

inline bool aeCopiesComplete(const std::filesystem::path& path) {
    if (!std::filesystem::exists(path)) return false;
    try {
        db::Corpus corpus = db::Corpus::open(path, db::OpenMode::kReadOnly);
        return corpus.meta().schemaVersion == schema::currentSchemaVersion() &&
               corpus.sessions().bundles().size() == static_cast<std::size_t>(kAeCopies) * 7;
    } catch (const schema::Error&) {
        return false;
    }
}

// Session NNNN holds copy NNNN of the seven ae bundles, written through the store's API.
inline void buildAeCopies(const std::filesystem::path& path) {
    namespace fs = std::filesystem;
    const fs::path ae = sharedData() / "emu-ae/ae_emuDB";
    TempDir dir;
    db::Corpus source = db::Corpus::create(dir / "ae.prosodb");
    pipeline::EmuDbImportOptions options;
    options.tracks = false;
    pipeline::importEmuDb(source, ae, options);
    const std::vector<schema::Bundle> bundles = source.sessions().bundles();
    std::vector<schema::Annotation> annotations;
    for (const schema::Bundle& b : bundles)
        annotations.push_back(source.hierarchy().readAnnotation(b.id));

    const fs::path part = path.string() + ".part";
    fs::remove(part);
    {
        db::CreateOptions create;
        create.hierarchy = source.hierarchy().definitions();
        db::Corpus corpus = db::Corpus::create(part, create);
        // As `prosodb import emudb` writes it: one bulk load, the indexes sorted once at the end.
        db::BulkLoad t = corpus.bulkLoad();
        for (int c = 0; c < kAeCopies; ++c) {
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

// The cached corpus, built on first use; null when ../shared/data/emu-ae is not there.
inline const std::filesystem::path* aeCopiesCorpus() {
    static bool tried = false;
    static std::filesystem::path path;
    if (!tried) {
        tried = true;
        if (sharedData().empty() || !std::filesystem::exists(sharedData() / "emu-ae/ae_emuDB"))
            return nullptr;
        path = aeCopiesCachePath();
        if (!aeCopiesComplete(path)) buildAeCopies(path);
    }
    return path.empty() ? nullptr : &path;
}

}  // namespace prosodb::testing
