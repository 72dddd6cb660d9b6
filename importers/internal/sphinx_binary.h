// importers/internal/sphinx_binary.h: a bounds-checked reader of Sphinx's binary model files.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace prosodb::importers {

// The bytes of one file and a cursor over them. Every read past the end, and every fail(), is a
// kParse schema::Error "file: offset N: problem".
class SphinxBytes {
public:
    // kNotFound when the file does not exist, kIo when it cannot be read; at most 512 MiB.
    explicit SphinxBytes(const std::filesystem::path& file);

    std::size_t offset() const { return m_offset; }
    std::size_t size() const { return m_bytes.size(); }
    std::size_t remaining() const { return m_bytes.size() - m_offset; }
    const std::string& name() const { return m_name; }
    bool swapped() const { return m_swap; }
    void setSwapped(bool swap) { m_swap = swap; }
    void seek(std::size_t offset);
    void skip(std::size_t n) { seek(m_offset + n); }

    std::int32_t int32();
    std::uint32_t uint32() { return static_cast<std::uint32_t>(int32()); }
    std::uint16_t uint16();
    std::uint8_t byte();
    float float32();
    // n int32/float values (the count checked against what is left before allocating).
    std::vector<std::int32_t> int32s(std::size_t n);
    std::vector<float> floats(std::size_t n);
    const std::uint8_t* take(std::size_t n);  // n raw bytes; the pointer lives as long as this.
    // A line up to '\n' (without it); fails at the end of the file.
    std::string line();
    // A NUL-terminated string, at most maxLength bytes.
    std::string cString(std::size_t maxLength);

    // The running Sphinx checksum over the 4-byte values read since resetChecksum().
    void resetChecksum() { m_checksum = 0; }
    std::uint32_t checksum() const { return m_checksum; }

    [[noreturn]] void fail(const std::string& problem) const;
    [[noreturn]] void failAt(std::size_t offset, const std::string& problem) const;

private:
    void need(std::size_t n) const;
    std::uint32_t raw32();

    std::vector<std::uint8_t> m_bytes;
    std::string m_name;
    std::size_t m_offset = 0;
    bool m_swap = false;
    std::uint32_t m_checksum = 0;
};

// The "s3" header of a Sphinx-3 parameter file (gaussians, mixture weights, transition
// matrices): `s3\n`, `name value` lines up to `endhdr\n`, then the byte-order magic 0x11223344
// that sets bytes.swapped(). Returns whether a checksum follows the data ("chksum0").
bool readS3Header(SphinxBytes& bytes);
// Reads the trailing checksum (when `present`) and checks it and that nothing follows.
void finishS3File(SphinxBytes& bytes, bool present);

}  // namespace prosodb::importers
