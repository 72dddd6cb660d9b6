// app/pipeline/festival_run.h: one run of Festival over many texts: their waves and their
// utterance structure (words, syllables, timed phones).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "importers/festival_script.h"
#include "importers/festival_utterance.h"
#include "schema/hierarchy.h"

namespace prosodb::pipeline {

// $PROSODB_FESTIVAL when set, else `festival` on PATH; nullopt when neither is executable.
std::optional<std::filesystem::path> findFestival();
// `configured` when not empty, else findFestival(); kNotFound naming the packages to install.
std::filesystem::path requireFestival(const std::filesystem::path& configured);

// kInvalidArgument naming `command` unless the corpus has the thesis levels (Utterance, Phrase,
// Word, Syllable, Phoneme as ITEM levels, Phonetic as SEGMENT), which Festival's structure fills.
void requireThesisLevels(const schema::HierarchyDef& def, const std::string& command);
// Drops the labels of attributes the corpus does not define, rather than having them refused.
void keepKnownAttributes(schema::Annotation& annotation, const schema::HierarchyDef& def);

struct FestivalRun {
    std::vector<importers::FestivalUtterance> utterances;  // One per text, in order.
    std::vector<std::filesystem::path> waves;              // Festival's wave of each text.
};

// Runs `festival --batch` once: each text is spoken with the controls and its wave written to
// `dir`/N.wav (N from 1), its structure parsed. Errors: kIo when Festival fails, writes no
// structure or times fewer texts than it was given (with the end of its log); kParse and
// kUnsupported as parseFestivalDump reports them, with Festival's own words added.
FestivalRun runFestival(const std::filesystem::path& festival,
                        const std::vector<std::string>& texts,
                        const importers::FestivalControls& controls,
                        const std::filesystem::path& dir);

}  // namespace prosodb::pipeline
