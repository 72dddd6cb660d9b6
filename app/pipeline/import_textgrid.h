// app/pipeline/import_textgrid.h: Praat TextGrids into a corpus, building the hierarchy from times.
#pragma once

#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "db/corpus.h"

namespace prosodb::pipeline {

struct TextGridImportOptions {
    std::string session = "0000";  // Session of the bundles (created when new).
    // "TIER=LEVEL" or "TIER=LEVEL:ATTRIBUTE". Unmapped tiers go to the level of the same
    // name, else to the attribute of that name (Word's Accent, Text); other tiers are refused,
    // or given levels of their own (createLevels).
    std::vector<std::string> tierMap;
    // Audio files for bundles the corpus does not have yet, matched to TextGrids by stem; a
    // TextGrid with neither a bundle nor such a file uses <stem>.wav beside it.
    std::vector<std::filesystem::path> audio;
    // The CMU dictionary that gives aligner output its syllables and stress; empty:
    // analysis::defaultCmuDictionaryPath().
    std::filesystem::path dictionary;
    // A level for every tier that has none (as emuR's convert_TextGridCollection makes them):
    // SEGMENT for an interval tier, EVENT for a point tier, named after the tier (characters
    // EQL cannot name become '_'; the k-th tier of one name in a file gets "<name>_<k>").
    // Without it such tiers are an error naming them, and nothing is imported.
    bool createLevels = false;
};

struct TextGridImportSummary {
    std::size_t bundles = 0;     // TextGrids imported.
    std::size_t newBundles = 0;  // Of those, bundles created from audio.
    std::size_t items = 0;
    std::size_t links = 0;
    std::vector<std::string> skippedTiers;        // Unused since unmatched tiers are refused.
    std::vector<schema::LevelDef> createdLevels;  // By createLevels, in the order added.
    std::size_t alignerFiles = 0;                 // Files read as an aligner's words and phones.
};

// Each TextGrid becomes the whole annotation of bundle <stem> in the session (replacing what
// it had). Intervals with text become items (empty intervals are gaps): on SEGMENT levels
// with sampleStart = floor(xmin·rate), sampleDur = floor(xmax·rate) − sampleStart − 1; points
// become EVENTs at round(time·rate); ITEM levels keep no times. Attribute tiers label the
// item of their level that contains the interval's midpoint. For every link definition whose
// two levels both have items, each sub-level item is linked to the super-level item whose
// span contains its midpoint. All files in one transaction; failures (kParse "file:line",
// kInvalidArgument for a bad --tier or a tier whose kind does not fit its level, kNotFound
// for missing audio, the store's refusals naming the file) leave the corpus unchanged.
// Aligner output: into a corpus with the thesis levels and without --tier maps, a TextGrid
// with an aligner's word and phone tiers (MFA's words/phones, WebMAUS's ORT-MAU/MAU; see
// aligner_annotation.h) and a BAS Partitur file (.par) become the whole thesis hierarchy
// (alignerAnnotation) instead; the dictionary is read then (kNotFound when it is missing).
// Called after each file with (files done, files in all, file just read); what it throws
// ends the import and rolls it back.
using TextGridProgress = std::function<void(std::size_t, std::size_t, const std::string&)>;

TextGridImportSummary importTextGrids(db::Corpus& corpus,
                                      const std::vector<std::filesystem::path>& files,
                                      const TextGridImportOptions& options,
                                      const TextGridProgress& progress = {});

}  // namespace prosodb::pipeline
