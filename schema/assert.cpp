// schema/assert.cpp: the report of a violated contract.
#include "schema/assert.h"

#include <cstdio>
#include <cstdlib>

namespace prosodb::schema {

void contractViolated(const char* condition, const char* file, int line, const char* message) {
    std::fprintf(stderr, "prosodb: contract violated at %s:%d: %s (%s)\n", file, line, condition,
                 message);
    std::fflush(stderr);
    std::abort();
}

}  // namespace prosodb::schema
