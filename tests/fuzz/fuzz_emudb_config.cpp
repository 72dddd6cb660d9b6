// tests/fuzz/fuzz_emudb_config.cpp: emuDB _DBconfig.json files.
#include "importers/emudb.h"
#include "tests/fuzz/fuzz_target.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    prosodb::fuzz::expectOnlyErrors([&] {
        prosodb::importers::parseEmuDbConfig(prosodb::fuzz::text(data, size), "fuzz_DBconfig.json");
    });
    return 0;
}
