// app/pipeline/export_textgrid.h: every bundle of a corpus as a Praat TextGrid (long text form).
#pragma once

#include <cstddef>
#include <filesystem>

#include "db/corpus.h"

namespace prosodb::pipeline {

// Writes <dir>/<bundle>.TextGrid (<dir>/<session>/<bundle>.TextGrid when the corpus has more
// than one session), creating folders. Tiers follow the level order: a SEGMENT level is an
// IntervalTier with "" intervals in its gaps; an EVENT level a TextTier; an ITEM level an
// IntervalTier of its items' derived times (an item overlapping the one before starts where
// that one ends; items without times, or with nothing left, are left out); every further
// attribute a tier of its own name.
// Sample n is written as the time n / rate (nudged up by an ulp when needed) so that
// `import textgrid` floors it back to n. Returns the number of files; kIo when writing fails.
std::size_t exportTextGrids(db::Corpus& corpus, const std::filesystem::path& dir);

}  // namespace prosodb::pipeline
