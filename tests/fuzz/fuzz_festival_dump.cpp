// tests/fuzz/fuzz_festival_dump.cpp: the Festival utterance dump, and its conversion to the thesis
// hierarchy.
#include "importers/festival_utterance.h"
#include "tests/fuzz/fuzz_target.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    prosodb::fuzz::expectOnlyErrors([&] {
        for (const auto& utterance :
             prosodb::importers::parseFestivalDump(prosodb::fuzz::text(data, size), "fuzz.dump")) {
            (void)prosodb::importers::festivalAnnotation(utterance, "fuzz.dump");
        }
    });
    return 0;
}
