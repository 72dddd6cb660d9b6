// tests/fuzz/fuzz_cmu_dictionary.cpp: CMU dictionaries, Festival's Scheme form and the plain text
// form.
#include "importers/cmu_dictionary.h"
#include "tests/fuzz/fuzz_target.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    prosodb::fuzz::expectOnlyErrors([&] {
        const auto dictionary =
            prosodb::importers::CmuDictionary::parse(prosodb::fuzz::text(data, size), "fuzz.dict");
        for (const auto& entry : dictionary.entries()) {
            (void)entry.syllablesText();
            (void)dictionary.lookup(entry.word);
        }
    });
    return 0;
}
