// app/charts/palette.h: the colours groups are drawn in, the same in every panel, plot and view.
#pragma once

#include <cstddef>

#include "app/charts/figure.h"

namespace prosodb::charts {

// Okabe and Ito's colour-blind safe palette, reordered for a white background (blue,
// vermillion, bluish green, reddish purple, orange, sky blue, black, then the pale yellow):
// group `index` gets colour index mod 8, so group 0 is the same blue in every panel.
Rgb paletteColour(std::size_t index);

// The number of distinct colours before paletteColour repeats.
inline constexpr std::size_t kPaletteSize = 8;

}  // namespace prosodb::charts
