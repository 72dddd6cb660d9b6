// app/charts/palette.cpp: Okabe and Ito's eight colours (Color Universal Design, 2008).
#include "app/charts/palette.h"

#include <array>

namespace prosodb::charts {

Rgb paletteColour(std::size_t index) {
    static constexpr std::array<Rgb, kPaletteSize> kColours{{
        {0x00, 0x72, 0xB2},  // blue
        {0xD5, 0x5E, 0x00},  // vermillion
        {0x00, 0x9E, 0x73},  // bluish green
        {0xCC, 0x79, 0xA7},  // reddish purple
        {0xE6, 0x9F, 0x00},  // orange
        {0x56, 0xB4, 0xE9},  // sky blue
        {0x00, 0x00, 0x00},  // black
        {0xF0, 0xE4, 0x42},  // yellow: last, it is faint on white
    }};
    return kColours[index % kPaletteSize];
}

}  // namespace prosodb::charts
