// tests/fuzz/fuzz_tpl.cpp: EMU legacy templates (.tpl).
#include "importers/legacy_template.h"
#include "tests/fuzz/fuzz_target.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    prosodb::fuzz::expectOnlyErrors([&] {
        const auto tpl = prosodb::importers::parseLegacyTemplate(prosodb::fuzz::text(data, size),
                                                                 "fuzz.tpl", "fuzz");
        tpl.ssffTracks();
        tpl.mediaExtension();
    });
    return 0;
}
