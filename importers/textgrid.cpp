// importers/textgrid.cpp: a Praat-style token reader (numbers, strings, flags) over either text
// form.
#include "importers/textgrid.h"

#include <cctype>
#include <cmath>
#include <cstdint>

#include <fmt/format.h>

#include "importers/emudb.h"
#include "schema/error.h"

namespace prosodb::importers {

using schema::Error;
using schema::ErrorKind;

namespace {

void appendUtf8(std::string& out, std::uint32_t cp) {
    if (cp < 0x80) {
        out += static_cast<char>(cp);
    } else if (cp < 0x800) {
        out += static_cast<char>(0xC0 | (cp >> 6));
        out += static_cast<char>(0x80 | (cp & 0x3F));
    } else if (cp < 0x10000) {
        out += static_cast<char>(0xE0 | (cp >> 12));
        out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
        out += static_cast<char>(0x80 | (cp & 0x3F));
    } else {
        out += static_cast<char>(0xF0 | (cp >> 18));
        out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
        out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
        out += static_cast<char>(0x80 | (cp & 0x3F));
    }
}

int lineAt(std::string_view text, std::size_t pos) {
    int line = 1;
    for (std::size_t i = 0; i < pos && i < text.size(); ++i) line += text[i] == '\n';
    return line;
}

std::string fromUtf16(std::string_view bytes, bool big, const std::string& where) {
    std::string out;
    int line = 1;
    auto unit = [&](std::size_t i) {
        const auto a = static_cast<std::uint8_t>(bytes[i]),
                   b = static_cast<std::uint8_t>(bytes[i + 1]);
        return static_cast<std::uint32_t>(big ? (a << 8 | b) : (b << 8 | a));
    };
    if (bytes.size() % 2 != 0)
        throw Error(ErrorKind::kParse, where,
                    "UTF-16 file has an odd number of bytes (truncated?)");
    for (std::size_t i = 2; i < bytes.size(); i += 2) {
        std::uint32_t cp = unit(i);
        if (cp >= 0xD800 && cp < 0xDC00) {
            if (i + 3 >= bytes.size() || unit(i + 2) < 0xDC00 || unit(i + 2) >= 0xE000) {
                throw Error(ErrorKind::kParse, fmt::format("{}:{}", where, line),
                            "bad encoding: unpaired UTF-16 surrogate");
            }
            cp = 0x10000 + ((cp - 0xD800) << 10) + (unit(i + 2) - 0xDC00);
            i += 2;
        } else if (cp >= 0xDC00 && cp < 0xE000) {
            throw Error(ErrorKind::kParse, fmt::format("{}:{}", where, line),
                        "bad encoding: unpaired UTF-16 surrogate");
        }
        if (cp == '\n') ++line;
        appendUtf8(out, cp);
    }
    return out;
}

// Checks UTF-8 and drops a BOM; kParse naming the line of the first bad byte.
std::string checkedUtf8(std::string_view bytes, const std::string& where) {
    if (bytes.substr(0, 3) == "\xEF\xBB\xBF") bytes.remove_prefix(3);
    for (std::size_t i = 0; i < bytes.size();) {
        const auto c = static_cast<std::uint8_t>(bytes[i]);
        const int extra = c < 0x80           ? 0
                          : (c >> 5) == 0x6  ? 1
                          : (c >> 4) == 0xE  ? 2
                          : (c >> 3) == 0x1E ? 3
                                             : -1;
        bool ok = extra >= 0 && i + extra < bytes.size();
        for (int k = 1; ok && k <= extra; ++k)
            ok = (static_cast<std::uint8_t>(bytes[i + k]) >> 6) == 0x2;
        if (!ok) {
            throw Error(ErrorKind::kParse, fmt::format("{}:{}", where, lineAt(bytes, i)),
                        fmt::format("bad encoding: byte 0x{:02X} at offset {} is not UTF-8 (save "
                                    "the TextGrid as UTF-8 or UTF-16)",
                                    c, i));
        }
        i += 1 + extra;
    }
    return std::string(bytes);
}

enum class TokenKind { kNumber, kString, kFlag, kEnd };

class Tokens {
public:
    Tokens(std::string text, std::string where)
        : m_text(std::move(text)), m_where(std::move(where)) {}

    std::string at() const { return fmt::format("{}:{}", m_where, m_line); }

    double number(const char* what) {
        next();
        if (m_kind != TokenKind::kNumber) fail(what, "a number");
        try {
            std::size_t used = 0;
            const double v = std::stod(m_token, &used);
            if (used == m_token.size() && std::isfinite(v)) return v;
        } catch (const std::exception&) {
        }
        throw Error(ErrorKind::kParse, at(), fmt::format("{} '{}' is not a number", what, m_token));
    }
    std::int64_t count(const char* what, std::int64_t most) {
        const double v = number(what);
        if (v < 0 || v != std::floor(v) || v > static_cast<double>(most)) {
            throw Error(ErrorKind::kParse, at(),
                        fmt::format("{} {} is not a whole number the file can hold (at most {})",
                                    what, m_token, most));
        }
        return static_cast<std::int64_t>(v);
    }
    std::string string(const char* what) {
        next();
        if (m_kind != TokenKind::kString) fail(what, "a \"string\"");
        return m_token;
    }
    std::string flag(const char* what) {
        next();
        if (m_kind != TokenKind::kFlag) fail(what, "a <flag>");
        return m_token;
    }
    std::size_t remaining() const { return m_text.size() - m_pos; }

private:
    [[noreturn]] void fail(const char* what, const char* expected) const {
        const std::string found = m_kind == TokenKind::kEnd ? "the end of the file (truncated?)"
                                                            : fmt::format("'{}'", m_token);
        throw Error(ErrorKind::kParse, at(),
                    fmt::format("expected {} ({}), found {}", expected, what, found));
    }

    void next() {
        while (m_pos < m_text.size()) {
            const char c = m_text[m_pos];
            if (c == '\n') {
                ++m_line;
                ++m_pos;
            } else if (std::isspace(static_cast<unsigned char>(
                           c))) {  // Also \v and \f, which end words below.
                ++m_pos;
            } else if (c == '!') {
                while (m_pos < m_text.size() && m_text[m_pos] != '\n') ++m_pos;
            } else if (c == '"') {
                readString();
                return;
            } else if (c == '<') {
                const std::size_t end = m_text.find('>', m_pos);
                if (end == std::string::npos) break;
                m_kind = TokenKind::kFlag;
                m_token = m_text.substr(m_pos + 1, end - m_pos - 1);
                m_pos = end + 1;
                return;
            } else if (c == '[') {
                // "item [3]:" and "intervals [12]:" are labels, not values.
                while (m_pos < m_text.size() && m_text[m_pos] != ']' && m_text[m_pos] != '\n')
                    ++m_pos;
                if (m_pos < m_text.size() && m_text[m_pos] == ']') ++m_pos;
            } else {
                const std::size_t start = m_pos;
                while (m_pos < m_text.size() &&
                       !std::isspace(static_cast<unsigned char>(m_text[m_pos])))
                    ++m_pos;
                const char first = m_text[start];
                if ((first >= '0' && first <= '9') || first == '-' || first == '+' ||
                    first == '.') {
                    m_kind = TokenKind::kNumber;
                    m_token = m_text.substr(start, m_pos - start);
                    return;
                }
            }
        }
        m_kind = TokenKind::kEnd;
        m_token.clear();
    }

    void readString() {
        const int startLine = m_line;
        ++m_pos;
        m_token.clear();
        while (m_pos < m_text.size()) {
            const char c = m_text[m_pos++];
            if (c == '"') {
                if (m_pos < m_text.size() && m_text[m_pos] == '"') {
                    m_token += '"';
                    ++m_pos;
                    continue;
                }
                m_kind = TokenKind::kString;
                return;
            }
            if (c == '\n') ++m_line;
            m_token += c;
        }
        throw Error(ErrorKind::kParse, fmt::format("{}:{}", m_where, startLine),
                    "string never closed (truncated?)");
    }

    std::string m_text;
    std::string m_where;
    std::size_t m_pos = 0;
    int m_line = 1;
    TokenKind m_kind = TokenKind::kEnd;
    std::string m_token;
};

std::string quoted(const std::string& s) {
    std::string out = "\"";
    for (char c : s) {
        out += c;
        if (c == '"') out += '"';
    }
    return out + "\"";
}

}  // namespace

TextGrid parseTextGrid(std::string_view bytes, const std::string& where) {
    std::string text;
    if (bytes.size() >= 2 && bytes[0] == '\xFF' && bytes[1] == '\xFE') {
        text = fromUtf16(bytes, false, where);
    } else if (bytes.size() >= 2 && bytes[0] == '\xFE' && bytes[1] == '\xFF') {
        text = fromUtf16(bytes, true, where);
    } else {
        text = checkedUtf8(bytes, where);
    }
    Tokens t(std::move(text), where);
    if (t.string("File type") != "ooTextFile")
        throw Error(ErrorKind::kParse, t.at(),
                    "not a Praat text file (File type is not \"ooTextFile\")");
    const std::string objectClass = t.string("Object class");
    if (objectClass != "TextGrid")
        throw Error(ErrorKind::kParse, t.at(),
                    fmt::format("Object class is \"{}\", not \"TextGrid\"", objectClass));
    TextGrid grid;
    grid.xmin = t.number("xmin");
    grid.xmax = t.number("xmax");
    if (t.flag("tiers?") != "exists") return grid;
    // Each tier needs at least a few bytes, so a count beyond the file's size is a lie.
    const std::int64_t tiers = t.count("size", static_cast<std::int64_t>(t.remaining()));
    for (std::int64_t i = 0; i < tiers; ++i) {
        TextGridTier tier;
        const std::string cls = t.string("class");
        if (cls != "IntervalTier" && cls != "TextTier")
            throw Error(ErrorKind::kParse, t.at(), fmt::format("unknown tier class \"{}\"", cls));
        tier.interval = cls == "IntervalTier";
        tier.name = t.string("name");
        tier.xmin = t.number("xmin");
        tier.xmax = t.number("xmax");
        const std::int64_t n = t.count(tier.interval ? "intervals: size" : "points: size",
                                       static_cast<std::int64_t>(t.remaining()));
        for (std::int64_t k = 0; k < n; ++k) {
            if (tier.interval) {
                TextGridInterval iv;
                iv.xmin = t.number("xmin");
                const std::string ivAt = t.at();
                iv.xmax = t.number("xmax");
                iv.text = t.string("text");
                if (iv.xmax < iv.xmin) {
                    throw Error(
                        ErrorKind::kParse, ivAt,
                        fmt::format("tier \"{}\" interval {} ends at {} s before it starts at {} s",
                                    tier.name, k + 1, iv.xmax, iv.xmin));
                }
                if (!tier.intervals.empty() && iv.xmin < tier.intervals.back().xmax - 1e-9) {
                    throw Error(
                        ErrorKind::kParse, ivAt,
                        fmt::format("tier \"{}\" interval {} starts at {} s, before interval {} "
                                    "ends at {} s (overlap)",
                                    tier.name, k + 1, iv.xmin, k, tier.intervals.back().xmax));
                }
                tier.intervals.push_back(std::move(iv));
            } else {
                TextGridPoint p;
                p.time = t.number("time");
                const std::string pointAt = t.at();
                p.mark = t.string("mark");
                if (!tier.points.empty() && p.time < tier.points.back().time) {
                    throw Error(
                        ErrorKind::kParse, pointAt,
                        fmt::format("tier \"{}\" point {} at {} s comes before point {} at {} s",
                                    tier.name, k + 1, p.time, k, tier.points.back().time));
                }
                tier.points.push_back(std::move(p));
            }
        }
        grid.tiers.push_back(std::move(tier));
    }
    return grid;
}

TextGrid readTextGrid(const std::filesystem::path& path) {
    return parseTextGrid(readTextFile(path), path.string());
}

std::string textGridText(const TextGrid& grid) {
    std::string out = fmt::format(
        "File type = \"ooTextFile\"\nObject class = \"TextGrid\"\n\nxmin = {} \nxmax = {} \n",
        grid.xmin, grid.xmax);
    if (grid.tiers.empty()) return out + "tiers? <absent> \n";
    out += fmt::format("tiers? <exists> \nsize = {} \nitem []: \n", grid.tiers.size());
    for (std::size_t i = 0; i < grid.tiers.size(); ++i) {
        const TextGridTier& tier = grid.tiers[i];
        out += fmt::format(
            "    item [{}]:\n        class = \"{}\" \n        name = {} \n        xmin = {} \n     "
            "   xmax = {} \n",
            i + 1, tier.interval ? "IntervalTier" : "TextTier", quoted(tier.name), tier.xmin,
            tier.xmax);
        if (tier.interval) {
            out += fmt::format("        intervals: size = {} \n", tier.intervals.size());
            for (std::size_t k = 0; k < tier.intervals.size(); ++k) {
                const TextGridInterval& iv = tier.intervals[k];
                out += fmt::format(
                    "        intervals [{}]:\n            xmin = {} \n            xmax = {} \n     "
                    "       text = {} \n",
                    k + 1, iv.xmin, iv.xmax, quoted(iv.text));
            }
        } else {
            out += fmt::format("        points: size = {} \n", tier.points.size());
            for (std::size_t k = 0; k < tier.points.size(); ++k) {
                out += fmt::format(
                    "        points [{}]:\n            number = {} \n            mark = {} \n",
                    k + 1, tier.points[k].time, quoted(tier.points[k].mark));
            }
        }
    }
    return out;
}

void writeTextGrid(const std::filesystem::path& path, const TextGrid& grid) {
    writeTextFile(path, textGridText(grid));
}

}  // namespace prosodb::importers
