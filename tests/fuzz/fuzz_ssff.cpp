// tests/fuzz/fuzz_ssff.cpp: SSFF track files.
#include "importers/ssff.h"
#include "tests/fuzz/fuzz_target.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    prosodb::fuzz::expectOnlyErrors(
        [&] { prosodb::importers::parseSsff(prosodb::fuzz::bytes(data, size), "fuzz.ssff"); });
    return 0;
}
