// app/charts/coverage_figure.h: a phoneme coverage histogram (analysis::PhonemeCoverage) as a
// figure for corpus design: the 39 phonemes, and the 15 vowels by stress, with gaps flagged.
#pragma once

#include <string>

#include "app/analysis/phoneme_coverage.h"
#include "app/charts/figure.h"

namespace prosodb::charts {

// Two bar panels over one row: "phonemes" (tokens of each of the 39 ARPAbet phonemes in
// arpabetPhonemes() order, one group "tokens") and "vowels × stress" (the 15 vowels, groups
// "stress 0", "stress 1", "stress 2"). Every bar of 0 tokens is flagged "no token". Titled
// `title`; the caption lists the phonemes and vowel-stress pairs without a token ("every phoneme
// and vowel-stress pair has a token" when none lacks one). Bars have no error bars.
ComparisonFigure coverageFigure(const analysis::PhonemeCoverage& coverage,
                                const std::string& title);

}  // namespace prosodb::charts
