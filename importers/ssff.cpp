// importers/ssff.cpp: SSFF header text and interleaved binary records, either byte order.
#include "importers/ssff.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>

#include <fmt/format.h>

#include "importers/file_hash.h"
#include "schema/error.h"

namespace prosodb::importers {

using schema::Error;
using schema::ErrorKind;

namespace {

constexpr const char* kMagic = "SSFF -- (c) SHLRC";
constexpr const char* kEndMarker = "-----------------";
constexpr std::size_t kMaxHeader = 64 * 1024;
constexpr int kMaxFields = 1 << 20;

std::vector<std::string> splitFields(const std::string& line) {
    std::vector<std::string> out;
    std::istringstream in(line);
    std::string field;
    while (in >> field) out.push_back(field);
    return out;
}

// The text after the first `skip` whitespace-separated fields, without leading blanks.
std::string restAfter(const std::string& line, int skip) {
    std::size_t pos = 0;
    for (int i = 0; i < skip; ++i) {
        pos = line.find_first_not_of(" \t", pos);
        if (pos == std::string::npos) return {};
        pos = line.find_first_of(" \t", pos);
        if (pos == std::string::npos) return {};
    }
    pos = line.find_first_not_of(" \t", pos);
    return pos == std::string::npos ? std::string{} : line.substr(pos);
}

double parseNumber(const std::string& text, const std::string& where, const char* what) {
    try {
        std::size_t used = 0;
        const double v = std::stod(text, &used);
        if (used != text.size() || !std::isfinite(v)) throw std::invalid_argument(text);
        return v;
    } catch (const std::exception&) {
        throw Error(ErrorKind::kParse, where, fmt::format("{} '{}' is not a number", what, text));
    }
}

// Reads one value of `type` at p in the file's byte order.
double decodeValue(const std::uint8_t* p, SsffType type, bool swap) {
    auto load = [&]<typename T>(T) {
        std::uint8_t b[sizeof(T)];
        std::memcpy(b, p, sizeof(T));
        if (swap) std::reverse(b, b + sizeof(T));
        T v;
        std::memcpy(&v, b, sizeof(T));
        return static_cast<double>(v);
    };
    switch (type) {
        case SsffType::kChar:
            return load(std::int8_t{});
        case SsffType::kByte:
            return load(std::uint8_t{});
        case SsffType::kShort:
            return load(std::int16_t{});
        case SsffType::kLong:
            return load(std::int32_t{});
        case SsffType::kFloat:
            return load(float{});
        case SsffType::kDouble:
            return load(double{});
    }
    return 0.0;
}

template <typename T>
T clampToInt(double v) {
    if (std::isnan(v)) return 0;
    const double r = std::round(v);
    if (r <= static_cast<double>(std::numeric_limits<T>::min()))
        return std::numeric_limits<T>::min();
    if (r >= static_cast<double>(std::numeric_limits<T>::max()))
        return std::numeric_limits<T>::max();
    return static_cast<T>(r);
}

void encodeValue(std::vector<std::uint8_t>& out, double v, SsffType type, bool swap) {
    auto store = [&]<typename T>(T x) {
        std::uint8_t b[sizeof(T)];
        std::memcpy(b, &x, sizeof(T));
        if (swap) std::reverse(b, b + sizeof(T));
        out.insert(out.end(), b, b + sizeof(T));
    };
    switch (type) {
        case SsffType::kChar:
            store(clampToInt<std::int8_t>(v));
            break;
        case SsffType::kByte:
            store(clampToInt<std::uint8_t>(v));
            break;
        case SsffType::kShort:
            store(clampToInt<std::int16_t>(v));
            break;
        case SsffType::kLong:
            store(clampToInt<std::int32_t>(v));
            break;
        case SsffType::kFloat:
            store(static_cast<float>(v));
            break;
        case SsffType::kDouble:
            store(v);
            break;
    }
}

// Shortest text that reads back as v, with at least one decimal ("200.0", "0.0025").
std::string decimal(double v) {
    std::string s = fmt::format("{}", v);
    if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
    return s;
}

constexpr bool kHostLittle = std::endian::native == std::endian::little;

}  // namespace

const char* ssffTypeName(SsffType type) {
    switch (type) {
        case SsffType::kChar:
            return "CHAR";
        case SsffType::kByte:
            return "BYTE";
        case SsffType::kShort:
            return "SHORT";
        case SsffType::kLong:
            return "LONG";
        case SsffType::kFloat:
            return "FLOAT";
        case SsffType::kDouble:
            return "DOUBLE";
    }
    return "DOUBLE";
}

std::optional<SsffType> ssffTypeFromName(const std::string& name) {
    for (SsffType t : {SsffType::kChar, SsffType::kByte, SsffType::kShort, SsffType::kLong,
                       SsffType::kFloat, SsffType::kDouble}) {
        if (name == ssffTypeName(t)) return t;
    }
    return std::nullopt;
}

int ssffTypeSize(SsffType type) {
    switch (type) {
        case SsffType::kChar:
        case SsffType::kByte:
            return 1;
        case SsffType::kShort:
            return 2;
        case SsffType::kLong:
        case SsffType::kFloat:
            return 4;
        case SsffType::kDouble:
            return 8;
    }
    return 8;
}

const SsffColumn* SsffFile::findColumn(const std::string& name) const {
    for (const SsffColumn& c : columns) {
        if (c.name == name) return &c;
    }
    return nullptr;
}

const SsffVariable* SsffFile::findVariable(const std::string& name) const {
    for (const SsffVariable& v : variables) {
        if (v.name == name) return &v;
    }
    return nullptr;
}

std::optional<double> SsffFile::originalFreq() const {
    const SsffVariable* v = findVariable("Original_Freq");
    if (!v) return std::nullopt;
    try {
        return std::stod(v->value);
    } catch (const std::exception&) {
        return std::nullopt;
    }
}

SsffFile parseSsff(std::span<const std::uint8_t> bytes, const std::string& where) {
    SsffFile file;
    std::size_t pos = 0;
    int lineNo = 0;
    bool ended = false, haveMachine = false, haveRate = false;
    while (pos < bytes.size() && pos < kMaxHeader) {
        const auto* begin = bytes.data() + pos;
        const auto* nl =
            static_cast<const std::uint8_t*>(std::memchr(begin, '\n', bytes.size() - pos));
        const std::size_t len = nl ? static_cast<std::size_t>(nl - begin) : bytes.size() - pos;
        std::string line(reinterpret_cast<const char*>(begin), len);
        pos += len + (nl ? 1 : 0);
        ++lineNo;
        if (!line.empty() && line.back() == '\r') line.pop_back();
        const std::string at = fmt::format("{}:{}", where, lineNo);
        if (lineNo == 1) {
            if (line != kMagic)
                throw Error(ErrorKind::kParse, at,
                            fmt::format("not an SSFF file: first line is not '{}'", kMagic));
            continue;
        }
        if (line == kEndMarker) {
            ended = true;
            break;
        }
        const std::vector<std::string> f = splitFields(line);
        if (f.size() < 2) continue;
        if (f[0] == "Machine") {
            if (f[1] == "IBM-PC" || f[1] == "VAX")
                file.bigEndian = false;
            else if (f[1] == "SPARC")
                file.bigEndian = true;
            else
                throw Error(ErrorKind::kParse, at,
                            fmt::format("unknown Machine '{}' (IBM-PC, VAX or SPARC)", f[1]));
            haveMachine = true;
        } else if (f[0] == "Record_Freq") {
            file.recordFreq = parseNumber(f[1], at, "Record_Freq");
            if (file.recordFreq <= 0)
                throw Error(ErrorKind::kParse, at,
                            fmt::format("Record_Freq {} Hz is not positive", f[1]));
            haveRate = true;
        } else if (f[0] == "Start_Time") {
            file.startTime = parseNumber(f[1], at, "Start_Time");
        } else if (f[0] == "Column") {
            if (f.size() < 4)
                throw Error(ErrorKind::kParse, at, "Column needs a name, a type and a field count");
            const auto type = ssffTypeFromName(f[2]);
            if (!type)
                throw Error(ErrorKind::kParse, at, fmt::format("unknown column type '{}'", f[2]));
            const double n = parseNumber(f[3], at, "field count");
            if (n < 1 || n > kMaxFields || n != std::floor(n)) {
                throw Error(
                    ErrorKind::kParse, at,
                    fmt::format("field count {} is not a whole number in 1..{}", f[3], kMaxFields));
            }
            file.columns.push_back({f[1], *type, static_cast<int>(n), {}});
        } else if (f.size() >= 3 && ssffTypeFromName(f[1])) {
            file.variables.push_back({f[0], *ssffTypeFromName(f[1]), restAfter(line, 2),
                                      static_cast<int>(file.columns.size())});
        }
    }
    if (lineNo == 0) throw Error(ErrorKind::kParse, where, "empty file, not SSFF");
    if (!ended)
        throw Error(ErrorKind::kParse, where,
                    fmt::format("no header end line '{}' within {} bytes", kEndMarker, kMaxHeader));
    if (!haveMachine)
        throw Error(ErrorKind::kParse, where, "header has no Machine line (byte order)");
    if (!haveRate) throw Error(ErrorKind::kParse, where, "header has no Record_Freq line");
    if (file.columns.empty()) throw Error(ErrorKind::kParse, where, "header has no Column line");

    std::size_t recordSize = 0;
    for (const SsffColumn& c : file.columns)
        recordSize += static_cast<std::size_t>(c.fields) * ssffTypeSize(c.type);
    const std::size_t dataSize = bytes.size() - pos;
    if (dataSize % recordSize != 0) {
        throw Error(
            ErrorKind::kParse,
            fmt::format("{}: byte {}", where, pos + dataSize / recordSize * recordSize),
            fmt::format("data of {} bytes are not a whole number of {}-byte records (truncated?)",
                        dataSize, recordSize));
    }
    file.records = static_cast<std::int64_t>(dataSize / recordSize);
    for (SsffColumn& c : file.columns)
        c.values.resize(static_cast<std::size_t>(file.records) * c.fields);
    const bool swap = file.bigEndian == kHostLittle;
    const std::uint8_t* p = bytes.data() + pos;
    for (std::int64_t r = 0; r < file.records; ++r) {
        for (SsffColumn& c : file.columns) {
            const int size = ssffTypeSize(c.type);
            double* out = c.values.data() + r * c.fields;
            for (int k = 0; k < c.fields; ++k, p += size) out[k] = decodeValue(p, c.type, swap);
        }
    }
    return file;
}

SsffFile readSsff(const std::filesystem::path& path) {
    const std::vector<std::uint8_t> bytes = readFileBytes(path);
    return parseSsff(bytes, path.string());
}

std::vector<std::uint8_t> encodeSsff(const SsffFile& file) {
    const char* where = "SSFF writer";
    if (file.columns.empty())
        throw Error(ErrorKind::kInvalidArgument, where, "no columns to write");
    if (!(file.recordFreq > 0) || !std::isfinite(file.recordFreq)) {
        throw Error(ErrorKind::kInvalidArgument, where,
                    fmt::format("Record_Freq {} Hz is not positive", file.recordFreq));
    }
    for (const SsffColumn& c : file.columns) {
        if (c.fields < 1)
            throw Error(ErrorKind::kInvalidArgument, where,
                        fmt::format("column {} has {} fields", c.name, c.fields));
        if (c.values.size() != static_cast<std::size_t>(file.records) * c.fields) {
            throw Error(ErrorKind::kInvalidArgument, where,
                        fmt::format("column {} holds {} values, not {} records of {}", c.name,
                                    c.values.size(), file.records, c.fields));
        }
    }
    std::string header = fmt::format("{}\nMachine {}\nRecord_Freq {}\nStart_Time {}\n", kMagic,
                                     file.bigEndian ? "SPARC" : "IBM-PC", decimal(file.recordFreq),
                                     decimal(file.startTime));
    auto variablesAfter = [&](int columns) {
        for (const SsffVariable& v : file.variables) {
            if (std::min(v.columnsBefore, static_cast<int>(file.columns.size())) == columns) {
                header += fmt::format("{} {} {}\n", v.name, ssffTypeName(v.type), v.value);
            }
        }
    };
    variablesAfter(0);
    for (std::size_t i = 0; i < file.columns.size(); ++i) {
        const SsffColumn& c = file.columns[i];
        header += fmt::format("Column {} {} {}\n", c.name, ssffTypeName(c.type), c.fields);
        variablesAfter(static_cast<int>(i + 1));
    }
    header += kEndMarker;
    header += '\n';
    std::size_t recordSize = 0;
    for (const SsffColumn& c : file.columns)
        recordSize += static_cast<std::size_t>(c.fields) * ssffTypeSize(c.type);
    std::vector<std::uint8_t> out(header.begin(), header.end());
    out.reserve(out.size() + recordSize * static_cast<std::size_t>(file.records));
    const bool swap = file.bigEndian == kHostLittle;
    for (std::int64_t r = 0; r < file.records; ++r) {
        for (const SsffColumn& c : file.columns) {
            for (int k = 0; k < c.fields; ++k)
                encodeValue(out, c.values[r * c.fields + k], c.type, swap);
        }
    }
    return out;
}

void writeSsff(const std::filesystem::path& path, const SsffFile& file) {
    const std::vector<std::uint8_t> bytes = encodeSsff(file);
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    if (!out) throw Error(ErrorKind::kIo, path.string(), "cannot open for writing");
    out.write(reinterpret_cast<const char*>(bytes.data()),
              static_cast<std::streamsize>(bytes.size()));
    if (!out) throw Error(ErrorKind::kIo, path.string(), "write failed");
}

}  // namespace prosodb::importers
