// app/pipeline/import_festival.h: text lines synthesised by Festival into bundles with the thesis
// hierarchy.
#pragma once

#include <cstddef>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "app/pipeline/festival_run.h"
#include "db/corpus.h"
#include "importers/festival_script.h"

namespace prosodb::pipeline {

struct FestivalImportOptions {
    std::string session = "0000";  // Session of the bundles (created when new).
    std::string speaker;           // Speaker of a new session; empty: none.
    std::string condition;         // Speaking condition of a new session; empty: "normal".
    importers::FestivalControls controls;
    // Folder the waves are written to; empty: <corpus folder>/<corpus stem>_festival/<session>.
    std::filesystem::path mediaDir;
    bool embed = false;              // Store the waves inside the corpus (no files are left).
    std::filesystem::path festival;  // The festival program; empty: findFestival().
};

struct FestivalImportSummary {
    std::vector<std::string> bundles;  // Names of the bundles made, in line order.
    std::size_t items = 0;
    std::size_t links = 0;
    std::size_t clippedSamples =
        0;  // Samples at Festival's clipping level, ±32766 (a --gain too high).
    std::filesystem::path mediaDir;  // Where the waves went (empty when embedded).
};

// One utterance to synthesise: the bundle it becomes, its text, and where it came from (for
// messages: "file:line").
struct FestivalText {
    std::string bundle;
    std::string text;
    std::string where;
};

// Each line of each text file that is not blank and does not start with '#' is synthesised by
// one run of Festival (`festival --batch`, with the controls) and becomes bundle
// <file stem>_<line number, 3 digits> of the session, with its wave and the structure
// festivalAnnotation() makes. The corpus must have the thesis's levels (Utterance, Phrase, Word,
// Syllable, Phoneme, Phonetic); labels of attributes it lacks are left out. Everything is one
// transaction; on failure the corpus is unchanged and no wave is left behind. Fails with
// kInvalidArgument for no lines, bad controls or a corpus without those levels; kNotFound when
// Festival is not installed or a text file is missing; kConflict when a bundle or a wave file of
// that name exists, or the session exists with another speaker or condition; kIo when Festival
// fails (with the end of its output); kUnsupported for F0 controls on a voice without the LR
// intonation model; kParse naming file:line for a line Festival cannot time.
//
// progress is called with (0, lines, "festival") before Festival runs and after each bundle is
// stored with (bundles done, lines, bundle); what it throws ends the import as a failure does.
using FestivalProgress = std::function<void(std::size_t, std::size_t, const std::string&)>;

FestivalImportSummary importFestival(db::Corpus& corpus,
                                     const std::vector<std::filesystem::path>& textFiles,
                                     const FestivalImportOptions& options,
                                     const FestivalProgress& progress = {});

// The same for utterances given directly (the demo names its bundles itself). kInvalidArgument
// for none, an empty bundle name or text; kConflict for two with one bundle name.
FestivalImportSummary importFestival(db::Corpus& corpus,
                                     const std::vector<FestivalText>& texts,
                                     const FestivalImportOptions& options,
                                     const FestivalProgress& progress = {});

}  // namespace prosodb::pipeline
