// importers/internal/c3d_codec.h: 16-bit integers and floats in a C3D file's processor format (byte
// order, VAX floats).
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "importers/c3d_data.h"

namespace prosodb::importers {

// Reads values from a file's bytes; every read is bounds-checked and a read past the end is a
// kParse error naming the file, the byte offset and what was being read.
class C3dBytes {
public:
    C3dBytes(std::span<const std::uint8_t> bytes, std::string file)
        : m_bytes(bytes), m_file(std::move(file)) {}

    void setProcessor(C3dProcessor processor) { m_processor = processor; }
    C3dProcessor processor() const { return m_processor; }
    std::size_t size() const { return m_bytes.size(); }
    const std::string& file() const { return m_file; }

    std::uint8_t u8(std::size_t offset, const char* what) const;
    std::int8_t i8(std::size_t offset, const char* what) const {
        return static_cast<std::int8_t>(u8(offset, what));
    }
    std::uint16_t u16(std::size_t offset, const char* what) const;
    std::int16_t i16(std::size_t offset, const char* what) const {
        return static_cast<std::int16_t>(u16(offset, what));
    }
    float f32(std::size_t offset, const char* what) const;
    std::string text(std::size_t offset, std::size_t length, const char* what) const;
    // Throws unless [offset, offset + length) lies in the file.
    void require(std::size_t offset, std::size_t length, const char* what) const;

    // Unchecked decoders for the data section, after require() has covered the range.
    std::uint16_t u16At(std::size_t offset) const;
    float f32At(std::size_t offset) const;

private:
    std::span<const std::uint8_t> m_bytes;
    std::string m_file;
    C3dProcessor m_processor = C3dProcessor::kIntel;
};

// Appends values in a processor's format, for the writer.
class C3dByteWriter {
public:
    explicit C3dByteWriter(C3dProcessor processor) : m_processor(processor) {}

    void u8(std::uint8_t v) { m_bytes.push_back(v); }
    void i8(std::int8_t v) { m_bytes.push_back(static_cast<std::uint8_t>(v)); }
    void u16(std::uint16_t v);
    void i16(std::int16_t v) { u16(static_cast<std::uint16_t>(v)); }
    void f32(float v);
    void text(const std::string& s) { m_bytes.insert(m_bytes.end(), s.begin(), s.end()); }
    // Overwrites a 16-bit value written earlier at `offset`.
    void patchU16(std::size_t offset, std::uint16_t v);
    // Pads with zeros to the next multiple of 512 bytes.
    void padBlock();

    std::size_t size() const { return m_bytes.size(); }
    std::vector<std::uint8_t>& bytes() { return m_bytes; }

private:
    C3dProcessor m_processor;
    std::vector<std::uint8_t> m_bytes;
};

}  // namespace prosodb::importers
