// tests/fuzz/fuzz_trc.cpp: TRC (Motion Analysis) text files, read through a temporary file since
// the reader takes a path.
#include <cstdio>
#include <string>

#include <unistd.h>

#include "importers/trc_file.h"
#include "tests/fuzz/fuzz_target.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const std::string path = "/tmp/prosodb-fuzz-" + std::to_string(getpid()) + ".trc";
    if (std::FILE* f = std::fopen(path.c_str(), "wb")) {
        std::fwrite(data, 1, size, f);
        std::fclose(f);
    }
    prosodb::fuzz::expectOnlyErrors([&] { prosodb::importers::readTrc(path); });
    return 0;
}
