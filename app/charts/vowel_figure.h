// app/charts/vowel_figure.h: a vowel space (analysis::measureVowels) as a vowel chart, for
// `prosodb vowels --plot`.
#pragma once

#include <cstddef>
#include <string>

#include "app/analysis/vowel_space.h"
#include "app/charts/figure.h"

namespace prosodb::charts {

inline constexpr std::size_t kVowelLegendGroups = 5;

struct VowelFigureOptions {
    bool sdEllipses = true;           // Each group's 2-sd ellipse, solid.
    bool confidenceEllipses = false;  // Each group's 95 % confidence ellipse of the mean, dashed.
    bool points = true;               // The tokens.
    std::string title;                // Empty: "Vowel space".
};

// One scatter panel: F2 on the x axis and F1 on the y axis, both reversed (front vowels left,
// open vowels low), in the space's unit; per group its tokens, ellipses (none for a group of
// fewer than 2 tokens, whose sd is undefined) and its mean labelled with the group's label;
// legend "LABEL (n = N)" for up to kVowelLegendGroups groups; with more, no legend and the
// counts beside the labels instead ("i: (6)"). Groups past the palette's 8 colours get its colours
// darkened, so that no two groups look alike. The caption names the measure point, the
// normalisation and what the ellipses are. A space without tokens gives a panel without groups,
// which drawing refuses.
ComparisonFigure vowelFigure(const analysis::VowelSpace& space,
                             const VowelFigureOptions& options = {});

// The ellipse as `points` vertices in (F2, F1).
Outline ellipseOutline(const analysis::Ellipse& e, int points = 72);

}  // namespace prosodb::charts
