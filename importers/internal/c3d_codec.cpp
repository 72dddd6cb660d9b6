// importers/internal/c3d_codec.cpp: byte order and VAX F-float conversion for C3D files.
#include "importers/internal/c3d_codec.h"

#include <bit>
#include <cstring>

#include <fmt/format.h>

#include "schema/error.h"

namespace prosodb::importers {

namespace {

float ieeeFromLittle(const std::uint8_t* p) {
    const std::uint32_t u =
        static_cast<std::uint32_t>(p[0]) | (static_cast<std::uint32_t>(p[1]) << 8) |
        (static_cast<std::uint32_t>(p[2]) << 16) | (static_cast<std::uint32_t>(p[3]) << 24);
    return std::bit_cast<float>(u);
}

}  // namespace

const char* c3dProcessorName(C3dProcessor processor) {
    switch (processor) {
        case C3dProcessor::kIntel:
            return "intel";
        case C3dProcessor::kDec:
            return "dec";
        case C3dProcessor::kMips:
            return "mips";
    }
    return "unknown";
}

void C3dBytes::require(std::size_t offset, std::size_t length, const char* what) const {
    if (offset > m_bytes.size() || length > m_bytes.size() - offset) {
        throw schema::Error(schema::ErrorKind::kParse, fmt::format("{}: byte {}", m_file, offset),
                            fmt::format("{} ({} bytes) runs past the end of the file ({} bytes)",
                                        what, length, m_bytes.size()));
    }
}

std::uint8_t C3dBytes::u8(std::size_t offset, const char* what) const {
    require(offset, 1, what);
    return m_bytes[offset];
}

std::uint16_t C3dBytes::u16(std::size_t offset, const char* what) const {
    require(offset, 2, what);
    return u16At(offset);
}

float C3dBytes::f32(std::size_t offset, const char* what) const {
    require(offset, 4, what);
    return f32At(offset);
}

std::string C3dBytes::text(std::size_t offset, std::size_t length, const char* what) const {
    require(offset, length, what);
    return std::string(reinterpret_cast<const char*>(m_bytes.data() + offset), length);
}

std::uint16_t C3dBytes::u16At(std::size_t offset) const {
    const std::uint8_t* p = m_bytes.data() + offset;
    if (m_processor == C3dProcessor::kMips) return static_cast<std::uint16_t>((p[0] << 8) | p[1]);
    return static_cast<std::uint16_t>(p[0] | (p[1] << 8));
}

float C3dBytes::f32At(std::size_t offset) const {
    const std::uint8_t* p = m_bytes.data() + offset;
    switch (m_processor) {
        case C3dProcessor::kIntel:
            return ieeeFromLittle(p);
        case C3dProcessor::kMips: {
            const std::uint8_t le[4] = {p[3], p[2], p[1], p[0]};
            return ieeeFromLittle(le);
        }
        case C3dProcessor::kDec: {
            // A VAX F-float is an IEEE single with its 16-bit words swapped and an exponent
            // bias larger by 2, hence the division by 4.
            const std::uint8_t le[4] = {p[2], p[3], p[0], p[1]};
            return ieeeFromLittle(le) / 4.0f;
        }
    }
    return 0.0f;
}

void C3dByteWriter::u16(std::uint16_t v) {
    const auto lo = static_cast<std::uint8_t>(v & 0xff);
    const auto hi = static_cast<std::uint8_t>(v >> 8);
    if (m_processor == C3dProcessor::kMips) {
        m_bytes.push_back(hi);
        m_bytes.push_back(lo);
    } else {
        m_bytes.push_back(lo);
        m_bytes.push_back(hi);
    }
}

void C3dByteWriter::f32(float v) {
    if (m_processor == C3dProcessor::kDec) v *= 4.0f;
    const auto u = std::bit_cast<std::uint32_t>(v);
    const std::uint8_t le[4] = {static_cast<std::uint8_t>(u), static_cast<std::uint8_t>(u >> 8),
                                static_cast<std::uint8_t>(u >> 16),
                                static_cast<std::uint8_t>(u >> 24)};
    switch (m_processor) {
        case C3dProcessor::kIntel:
            m_bytes.insert(m_bytes.end(), le, le + 4);
            break;
        case C3dProcessor::kMips:
            m_bytes.insert(m_bytes.end(), {le[3], le[2], le[1], le[0]});
            break;
        case C3dProcessor::kDec:
            m_bytes.insert(m_bytes.end(), {le[2], le[3], le[0], le[1]});
            break;
    }
}

void C3dByteWriter::patchU16(std::size_t offset, std::uint16_t v) {
    const auto lo = static_cast<std::uint8_t>(v & 0xff);
    const auto hi = static_cast<std::uint8_t>(v >> 8);
    const bool big = m_processor == C3dProcessor::kMips;
    m_bytes.at(offset) = big ? hi : lo;
    m_bytes.at(offset + 1) = big ? lo : hi;
}

void C3dByteWriter::padBlock() {
    while (m_bytes.size() % 512 != 0) m_bytes.push_back(0);
}

}  // namespace prosodb::importers
