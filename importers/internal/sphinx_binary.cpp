// importers/internal/sphinx_binary.cpp: bytes, byte order, s3 headers and checksums.
#include "importers/internal/sphinx_binary.h"

#include <cstring>
#include <fstream>

#include <fmt/format.h>

#include "schema/error.h"

namespace prosodb::importers {

using schema::Error;
using schema::ErrorKind;

namespace {
constexpr std::uintmax_t kSphinxMaxFileBytes = 512u << 20;
constexpr std::uint32_t kSphinxByteOrderMagic = 0x11223344u;
}  // namespace

SphinxBytes::SphinxBytes(const std::filesystem::path& file) : m_name(file.string()) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(file, ec))
        throw Error(ErrorKind::kNotFound, m_name, "no such model file");
    const std::uintmax_t size = std::filesystem::file_size(file, ec);
    if (ec) throw Error(ErrorKind::kIo, m_name, "cannot read the file size: " + ec.message());
    if (size > kSphinxMaxFileBytes)
        throw Error(ErrorKind::kParse, m_name,
                    fmt::format("{} bytes is over the 512 MiB limit of a model file", size));
    std::ifstream in(file, std::ios::binary);
    if (!in) throw Error(ErrorKind::kIo, m_name, "cannot open the file");
    m_bytes.resize(static_cast<std::size_t>(size));
    if (size > 0 &&
        !in.read(reinterpret_cast<char*>(m_bytes.data()), static_cast<std::streamsize>(size)))
        throw Error(ErrorKind::kIo, m_name, "cannot read the file");
}

void SphinxBytes::fail(const std::string& problem) const {
    failAt(m_offset, problem);
}

void SphinxBytes::failAt(std::size_t offset, const std::string& problem) const {
    throw Error(ErrorKind::kParse, fmt::format("{}: offset {}", m_name, offset), problem);
}

void SphinxBytes::need(std::size_t n) const {
    if (n > remaining())
        fail(fmt::format("the file ends after {} bytes, {} more were expected", m_bytes.size(),
                         n - remaining()));
}

void SphinxBytes::seek(std::size_t offset) {
    if (offset > m_bytes.size())
        fail(fmt::format("offset {} is past the end of the file ({} bytes)", offset,
                         m_bytes.size()));
    m_offset = offset;
}

std::uint32_t SphinxBytes::raw32() {
    need(4);
    std::uint32_t v;
    std::memcpy(&v, m_bytes.data() + m_offset, 4);
    m_offset += 4;
    if (m_swap) v = (v >> 24) | ((v >> 8) & 0xff00u) | ((v << 8) & 0xff0000u) | (v << 24);
    m_checksum = ((m_checksum << 20) | (m_checksum >> 12)) + v;
    return v;
}

std::int32_t SphinxBytes::int32() {
    return static_cast<std::int32_t>(raw32());
}

float SphinxBytes::float32() {
    const std::uint32_t v = raw32();
    float f;
    std::memcpy(&f, &v, 4);
    return f;
}

std::uint16_t SphinxBytes::uint16() {
    need(2);
    std::uint16_t v;
    std::memcpy(&v, m_bytes.data() + m_offset, 2);
    m_offset += 2;
    if (m_swap) v = static_cast<std::uint16_t>((v >> 8) | (v << 8));
    return v;
}

std::uint8_t SphinxBytes::byte() {
    need(1);
    return m_bytes[m_offset++];
}

std::vector<std::int32_t> SphinxBytes::int32s(std::size_t n) {
    if (n > remaining() / 4) need(n * 4 < n ? SIZE_MAX : n * 4);
    std::vector<std::int32_t> out(n);
    for (auto& v : out) v = int32();
    return out;
}

std::vector<float> SphinxBytes::floats(std::size_t n) {
    if (n > remaining() / 4) need(n > SIZE_MAX / 4 ? SIZE_MAX : n * 4);
    std::vector<float> out(n);
    for (auto& v : out) v = float32();
    return out;
}

const std::uint8_t* SphinxBytes::take(std::size_t n) {
    need(n);
    const std::uint8_t* p = m_bytes.data() + m_offset;
    m_offset += n;
    return p;
}

std::string SphinxBytes::line() {
    const std::size_t start = m_offset;
    while (m_offset < m_bytes.size() && m_bytes[m_offset] != '\n') ++m_offset;
    if (m_offset == m_bytes.size()) failAt(start, "the header ends before its end-of-line");
    std::string out(reinterpret_cast<const char*>(m_bytes.data() + start), m_offset - start);
    ++m_offset;
    return out;
}

std::string SphinxBytes::cString(std::size_t maxLength) {
    const std::size_t start = m_offset;
    const std::size_t limit = std::min(m_bytes.size(), m_offset + maxLength);
    while (m_offset < limit && m_bytes[m_offset] != 0) ++m_offset;
    if (m_offset == limit) failAt(start, "a string without its terminating NUL");
    std::string out(reinterpret_cast<const char*>(m_bytes.data() + start), m_offset - start);
    ++m_offset;
    return out;
}

bool readS3Header(SphinxBytes& bytes) {
    if (bytes.line() != "s3") bytes.failAt(0, "not a Sphinx-3 parameter file (no \"s3\" line)");
    bool checksum = false;
    for (int lines = 0;; ++lines) {
        if (lines > 1000) bytes.fail("a header of more than 1000 lines");
        const std::string text = bytes.line();
        const std::size_t first = text.find_first_not_of(" \t\r");
        if (first == std::string::npos) bytes.fail("an empty header line");
        const std::size_t end = text.find_first_of(" \t\r", first);
        const std::string name = text.substr(first, end - first);
        if (name == "endhdr") break;
        if (name == "chksum0") checksum = true;
    }
    bytes.setSwapped(false);
    const std::uint32_t magic = bytes.uint32();
    if (magic != kSphinxByteOrderMagic) {
        bytes.setSwapped(true);
        bytes.seek(bytes.offset() - 4);
        if (bytes.uint32() != kSphinxByteOrderMagic)
            bytes.failAt(bytes.offset() - 4,
                         fmt::format("byte-order magic {:#010x} is not 0x11223344", magic));
    }
    bytes.resetChecksum();  // Sphinx sums the data only, not the magic.
    return checksum;
}

void finishS3File(SphinxBytes& bytes, bool present) {
    if (present) {
        const std::uint32_t computed = bytes.checksum();
        const std::size_t at = bytes.offset();
        const std::uint32_t stored = bytes.uint32();
        if (stored != computed)
            bytes.failAt(at, fmt::format("checksum {:#010x} does not match the data's {:#010x}",
                                         stored, computed));
    }
    if (bytes.remaining() != 0)
        bytes.fail(fmt::format("{} bytes after the data", bytes.remaining()));
}

}  // namespace prosodb::importers
