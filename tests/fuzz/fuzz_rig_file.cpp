// tests/fuzz/fuzz_rig_file.cpp: rig files (JSON: head frame, jaw, muscles, bounds, virtual
// markers), parsed and validated, then written back and parsed again.
#include <string>

#include "app/analysis/fitted_rig.h"
#include "importers/rig_file.h"
#include "tests/fuzz/fuzz_target.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    prosodb::fuzz::expectOnlyErrors([&] {
        const auto rig = prosodb::analysis::rigFromJson(
            std::string(prosodb::fuzz::text(data, size)), "fuzz.json");
        // A rig the parser accepted must survive its own writer.
        prosodb::analysis::rigFromJson(prosodb::importers::rigToJson(rig), "fuzz-again.json");
    });
    return 0;
}
