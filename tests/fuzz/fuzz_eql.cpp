// tests/fuzz/fuzz_eql.cpp: EQL2 queries through the parser.
#include "db/internal/eql/parser.h"
#include "tests/fuzz/fuzz_target.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    prosodb::fuzz::expectOnlyErrors(
        [&] { prosodb::db::eql::parseQuery(prosodb::fuzz::text(data, size)); });
    return 0;
}
