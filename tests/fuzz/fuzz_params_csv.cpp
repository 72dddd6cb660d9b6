// tests/fuzz/fuzz_params_csv.cpp: parameter-trajectory CSV files (a time column and one column
// per rig parameter), read through a temporary file since the reader takes a path.
#include <cstdio>
#include <string>

#include <unistd.h>

#include "importers/params_csv.h"
#include "tests/fuzz/fuzz_target.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const std::string path = "/tmp/prosodb-fuzz-" + std::to_string(getpid()) + ".csv";
    if (std::FILE* f = std::fopen(path.c_str(), "wb")) {
        std::fwrite(data, 1, size, f);
        std::fclose(f);
    }
    prosodb::fuzz::expectOnlyErrors([&] { prosodb::importers::readParamsCsv(path); });
    return 0;
}
