// app/pipeline/segment.h: recordings segmented from their prompts into the thesis hierarchy, one
// transaction per bundle.
#pragma once

#include <atomic>
#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "app/pipeline/utterance_alignment.h"
#include "db/corpus.h"
#include "importers/prompt_list.h"

namespace prosodb::pipeline {

struct SegmentOptions {
    // Bundles to segment: those the prompts name ("bundle" in every session that has it, or
    // "session/bundle"), kept when `bundlePattern` (ECMAScript regex) matches "session/bundle"
    // or the bundle name somewhere; empty keeps all.
    std::vector<importers::Prompt> prompts;
    std::string bundlePattern;
    AlignerKind aligner = AlignerKind::kHmm;
    // A CMU dictionary (plain or Festival's form) whose pronunciations take precedence.
    std::filesystem::path lexicon;
    // The CMU dictionary that decides which words Festival pronounces by letter-to-sound rules;
    // empty: analysis::defaultCmuDictionaryPath().
    std::filesystem::path dictionary;
    std::filesystem::path model;     // A Sphinx model folder; empty: importers::findSphinxModel.
    std::filesystem::path festival;  // Empty: findFestival().
    int jobs = 1;                    // Bundles aligned at once, >= 1.
    // Pause edges moved to the speech (retimeUtterance); dB below the loudest frame, 0 = off.
    double pauseRefinementDb = kPauseRefinementDb;
    bool replace = false;  // Re-segment bundles that have items.
    bool force = false;    // With replace: also bundles with hand edits in the log.
};

struct SegmentedBundle {
    std::string bundle;  // "session/bundle".
    std::size_t words = 0;
    std::size_t phones = 0;         // Phonetic items that are not pauses.
    std::size_t pauses = 0;         // "pau" Phonetic items.
    double meanConfidence = 0.0;    // Of its boundaries, [0, 1].
    std::size_t lowConfidence = 0;  // Boundaries under 0.5.
};

struct SegmentFailure {
    std::string bundle;  // "session/bundle", or the prompt's bundle when the corpus lacks it.
    std::string reason;
};

struct SegmentSummary {
    std::vector<SegmentedBundle> segmented;
    std::vector<SegmentFailure> failed;  // Each left as it was.
    // Words in neither the lexicon nor the dictionary: Festival's letter-to-sound rules
    // pronounced them. Sorted, unique.
    std::vector<std::string> lettersToSound;
};

// For each bundle: Festival reads its prompt (its words, syllables, stress and phones, with the
// user lexicon added to its own), the aligner times the phones in the recording, and the thesis
// hierarchy (as importers::festivalAnnotation builds it: Utterance > Phrase > Word (Text,
// Accent) > Syllable > Phoneme > Phonetic, pauses as "pau") replaces the bundle's annotation,
// each Phonetic item with its boundary's confidence, and the prompt is kept on the bundle. One
// transaction per bundle. A bundle fails, reported with its reason and left as it was, when its
// prompt is empty or names no bundle, its audio cannot be read, the alignment fails, it has
// items and `replace` is not set, or it has hand edits in the edit log and `force` is not set.
// Throws (nothing written) for what stops every bundle: kInvalidArgument for no prompts, a bad
// pattern or jobs < 1, a corpus without the thesis levels; kNotFound for a missing Festival,
// model, lexicon or dictionary; Festival's failures. The same inputs give the same result.
// progress(done, total, bundle) after each bundle; `cancel`, when set, stops before the next
// bundle is written (those written stay).
using SegmentProgress = std::function<void(std::size_t, std::size_t, const std::string&)>;

SegmentSummary segmentBundles(db::Corpus& corpus,
                              const SegmentOptions& options,
                              const SegmentProgress& progress = {},
                              const std::atomic<bool>* cancel = nullptr);

}  // namespace prosodb::pipeline
