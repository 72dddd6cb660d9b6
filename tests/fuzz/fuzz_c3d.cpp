// tests/fuzz/fuzz_c3d.cpp: C3D motion-capture files.
#include "importers/c3d_reader.h"
#include "tests/fuzz/fuzz_target.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    prosodb::fuzz::expectOnlyErrors(
        [&] { prosodb::importers::readC3dBytes(prosodb::fuzz::bytes(data, size), "fuzz.c3d"); });
    return 0;
}
