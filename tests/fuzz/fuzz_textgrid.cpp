// tests/fuzz/fuzz_textgrid.cpp: Praat TextGrids, long and short, UTF-8 and UTF-16.
#include "importers/textgrid.h"
#include "tests/fuzz/fuzz_target.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    prosodb::fuzz::expectOnlyErrors([&] {
        prosodb::importers::parseTextGrid(prosodb::fuzz::text(data, size), "fuzz.TextGrid");
    });
    return 0;
}
