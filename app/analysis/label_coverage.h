// app/analysis/label_coverage.h: the phoneme coverage of a corpus's own labels (its Phoneme
// level), the same histogram `prosodb coverage` gives for a word list.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "app/analysis/phoneme_coverage.h"

namespace prosodb::analysis {

// Counts labels as PhonemeCoverage does words' phones: a label is an ARPAbet phoneme with or
// without its stress digit ("AH1", "ah", "B"; case-insensitive); a vowel with a digit 0–2 also
// counts for that stress, a vowel without one only for the phoneme. In the result, `tokens` is
// the number of labels (empty ones, unlabelled items, are not counted), `found` those that are
// phonemes, and `outOfDictionary` the distinct other labels ("pau", "sil", "AH7") in order of first
// appearance.
PhonemeCoverage labelCoverage(const std::vector<std::string>& labels);

// The coverage of every item of `level` (its attribute of the same name) in the corpus at
// `corpusFile`, through the EQL query "LEVEL =~ .*". Throws the query's schema::Error: kParse
// naming the level when the corpus has none of that name; the corpus's errors when it cannot be
// opened.
PhonemeCoverage corpusPhonemeCoverage(const std::filesystem::path& corpusFile,
                                      const std::string& level = "Phoneme");

}  // namespace prosodb::analysis
