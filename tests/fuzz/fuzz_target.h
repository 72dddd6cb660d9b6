// tests/fuzz/fuzz_target.h: what every fuzz target shares: expected failures are schema::Error,
// anything else (a crash, another exception, a sanitizer report) is a finding.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>

#include "schema/error.h"

namespace prosodb::fuzz {

inline std::span<const std::uint8_t> bytes(const std::uint8_t* data, std::size_t size) {
    return {data, size};
}
inline std::string_view text(const std::uint8_t* data, std::size_t size) {
    return {reinterpret_cast<const char*>(data), size};
}

// Runs `parse`; a schema::Error is the parser saying "bad input", which is what it should do.
template <typename F>
void expectOnlyErrors(F&& parse) {
    try {
        parse();
    } catch (const schema::Error&) {
    }
}

}  // namespace prosodb::fuzz
