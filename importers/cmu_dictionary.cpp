// importers/cmu_dictionary.cpp: a Scheme-entry reader for Festival's lexicon, a line reader for
// plain cmudict.
#include "importers/cmu_dictionary.h"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <set>
#include <sstream>
#include <system_error>

#include <fmt/format.h>

#include "schema/error.h"

namespace prosodb::importers {

using schema::Error;
using schema::ErrorKind;

namespace {

std::string lowerAscii(std::string_view s) {
    std::string out(s);
    for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return out;
}

bool isSpace(char c) {
    return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v';
}

// Festival's lexicon text as tokens: ( ) "strings" and atoms, with ';' comments skipped.
class SchemeReader {
public:
    enum class Kind { kOpen, kClose, kString, kAtom, kEnd };
    struct Token {
        Kind kind = Kind::kEnd;
        std::string text;
        std::size_t line = 1;
    };

    SchemeReader(std::string_view text, const std::string& where) : m_text(text), m_where(where) {}

    Token next() {
        skipBlank();
        Token t;
        t.line = m_line;
        if (m_pos >= m_text.size()) return t;
        const char c = m_text[m_pos];
        if (c == '(' || c == ')') {
            ++m_pos;
            t.kind = c == '(' ? Kind::kOpen : Kind::kClose;
            return t;
        }
        if (c == '"') {
            t.kind = Kind::kString;
            ++m_pos;
            while (true) {
                if (m_pos >= m_text.size() || m_text[m_pos] == '\n')
                    fail(t.line, "unterminated string");
                char ch = m_text[m_pos++];
                if (ch == '"') break;
                if (ch == '\\') {
                    if (m_pos >= m_text.size()) fail(t.line, "unterminated string");
                    ch = m_text[m_pos++];
                }
                t.text += ch;
                if (t.text.size() > CmuDictionary::kMaxLineBytes)
                    fail(t.line, "string longer than the line limit");
            }
            return t;
        }
        t.kind = Kind::kAtom;
        while (m_pos < m_text.size()) {
            const char ch = m_text[m_pos];
            if (isSpace(ch) || ch == '(' || ch == ')' || ch == '"' || ch == ';') break;
            t.text += ch;
            ++m_pos;
        }
        return t;
    }

    [[noreturn]] void fail(std::size_t line, const std::string& problem) const {
        throw Error(ErrorKind::kParse, fmt::format("{}:{}", m_where, line), problem);
    }

private:
    void skipBlank() {
        while (m_pos < m_text.size()) {
            const char c = m_text[m_pos];
            if (c == '\n') {
                ++m_line;
                ++m_pos;
            } else if (isSpace(c)) {
                ++m_pos;
            } else if (c == ';') {
                while (m_pos < m_text.size() && m_text[m_pos] != '\n') ++m_pos;
            } else {
                break;
            }
        }
    }

    std::string_view m_text;
    const std::string& m_where;
    std::size_t m_pos = 0;
    std::size_t m_line = 1;
};

std::string describe(const SchemeReader::Token& t) {
    switch (t.kind) {
        case SchemeReader::Kind::kOpen:
            return "'('";
        case SchemeReader::Kind::kClose:
            return "')'";
        case SchemeReader::Kind::kString:
            return fmt::format("string \"{}\"", t.text);
        case SchemeReader::Kind::kAtom:
            return fmt::format("'{}'", t.text);
        case SchemeReader::Kind::kEnd:
            return "the end of the file";
    }
    return "?";
}

void expect(SchemeReader& reader,
            const SchemeReader::Token& t,
            SchemeReader::Kind kind,
            const char* what) {
    if (t.kind != kind)
        reader.fail(t.line, fmt::format("expected {}, found {}", what, describe(t)));
}

// One `((ph ph ...) stress)` after its opening parenthesis was read.
CmuSyllable readFestivalSyllable(SchemeReader& reader) {
    CmuSyllable syllable;
    SchemeReader::Token t = reader.next();
    expect(reader, t, SchemeReader::Kind::kOpen, "'(' opening a syllable's phones");
    std::vector<SchemeReader::Token> phones;
    for (t = reader.next(); t.kind == SchemeReader::Kind::kAtom; t = reader.next()) {
        if (phones.size() == CmuDictionary::kMaxSyllablePhones) {
            reader.fail(t.line, fmt::format("syllable has more than {} phones",
                                            CmuDictionary::kMaxSyllablePhones));
        }
        phones.push_back(t);
    }
    expect(reader, t, SchemeReader::Kind::kClose, "a phone or ')'");
    if (phones.empty()) reader.fail(t.line, "syllable without phones");
    t = reader.next();
    if (t.kind != SchemeReader::Kind::kAtom || t.text.size() != 1 || t.text[0] < '0' ||
        t.text[0] > '2') {
        reader.fail(t.line,
                    fmt::format("expected the syllable's stress 0, 1 or 2, found {}", describe(t)));
    }
    const int stress = t.text[0] - '0';
    expect(reader, reader.next(), SchemeReader::Kind::kClose, "')' closing the syllable");
    for (const SchemeReader::Token& p : phones) {
        // Nearly every phone is one of the 39 in lower case; the mapping's list is for the rest.
        if (const auto index = arpabetIndex(p.text);
            index && std::all_of(p.text.begin(), p.text.end(),
                                 [](char c) { return c >= 'a' && c <= 'z'; })) {
            ArpabetPhone phone{*index, -1};
            if (phone.isVowel()) phone.stress = stress;
            syllable.phones.push_back(phone);
            continue;
        }
        const auto mapped = festivalToArpabet(p.text, stress);
        if (!mapped || mapped->empty())
            reader.fail(p.line, fmt::format("unknown phone '{}'", p.text));
        syllable.phones.insert(syllable.phones.end(), mapped->begin(), mapped->end());
    }
    return syllable;
}

std::vector<CmuPronunciation> parseFestival(std::string_view text, const std::string& where) {
    SchemeReader reader(text, where);
    std::vector<CmuPronunciation> out;
    bool first = true;
    for (SchemeReader::Token t = reader.next(); t.kind != SchemeReader::Kind::kEnd;
         t = reader.next(), first = false) {
        if (first && t.kind == SchemeReader::Kind::kAtom && t.text == "MNCL") continue;
        expect(reader, t, SchemeReader::Kind::kOpen, "'(' opening an entry");
        CmuPronunciation entry;
        entry.line = t.line;
        t = reader.next();
        if (t.kind != SchemeReader::Kind::kString && t.kind != SchemeReader::Kind::kAtom) {
            reader.fail(t.line, fmt::format("expected the entry's word, found {}", describe(t)));
        }
        if (t.text.empty()) reader.fail(t.line, "empty word");
        entry.word = t.text;
        t = reader.next();
        expect(reader, t, SchemeReader::Kind::kAtom, "the part of speech (or nil)");
        entry.partOfSpeech = t.text == "nil" ? "" : t.text;
        t = reader.next();
        expect(reader, t, SchemeReader::Kind::kOpen, "'(' opening the syllables");
        for (t = reader.next(); t.kind == SchemeReader::Kind::kOpen; t = reader.next()) {
            if (entry.syllables.size() == CmuDictionary::kMaxSyllables) {
                reader.fail(t.line, fmt::format("entry has more than {} syllables",
                                                CmuDictionary::kMaxSyllables));
            }
            entry.syllables.push_back(readFestivalSyllable(reader));
        }
        expect(reader, t, SchemeReader::Kind::kClose, "'(' opening a syllable or ')'");
        if (entry.syllables.empty())
            reader.fail(t.line, fmt::format("word \"{}\" has no syllables", entry.word));
        expect(reader, reader.next(), SchemeReader::Kind::kClose, "')' closing the entry");
        out.push_back(std::move(entry));
    }
    return out;
}

std::vector<CmuPronunciation> parsePlain(std::string_view text, const std::string& where) {
    std::vector<CmuPronunciation> out;
    std::size_t line = 0;
    std::size_t pos = 0;
    while (pos < text.size()) {
        std::size_t end = text.find('\n', pos);
        if (end == std::string_view::npos) end = text.size();
        std::string_view row = text.substr(pos, end - pos);
        pos = end + 1;
        ++line;
        const std::string at = fmt::format("{}:{}", where, line);
        if (row.size() > CmuDictionary::kMaxLineBytes) {
            throw Error(ErrorKind::kParse, at,
                        fmt::format("line longer than {} bytes", CmuDictionary::kMaxLineBytes));
        }
        if (row.rfind(";;;", 0) == 0) continue;
        std::vector<std::string_view> fields;
        for (std::size_t i = 0; i < row.size();) {
            while (i < row.size() && isSpace(row[i])) ++i;
            const std::size_t start = i;
            while (i < row.size() && !isSpace(row[i])) ++i;
            if (i > start) fields.push_back(row.substr(start, i - start));
        }
        if (fields.empty()) continue;
        CmuPronunciation entry;
        entry.line = line;
        std::string_view word = fields[0];
        // "WORD(2)": the variant's number is not needed, the entry's rank gives it.
        if (const std::size_t open = word.rfind('(');
            open != std::string_view::npos && open > 0 && word.back() == ')') {
            const std::string_view digits = word.substr(open + 1, word.size() - open - 2);
            if (!digits.empty() && std::all_of(digits.begin(), digits.end(),
                                               [](char c) { return c >= '0' && c <= '9'; })) {
                word = word.substr(0, open);
            }
        }
        entry.word = std::string(word);
        std::vector<ArpabetPhone> phones;
        for (std::size_t f = 1; f < fields.size(); ++f) {
            if (fields[f][0] == '#') break;  // cmudict.dict's trailing comments: "# place, russia".
            const auto phone = parseArpabet(fields[f]);
            if (!phone) {
                const auto bare = parseArpabet(std::string(fields[f]) + "0");
                throw Error(
                    ErrorKind::kParse, at,
                    bare ? fmt::format("vowel '{}' lacks its stress digit 0, 1 or 2", fields[f])
                         : fmt::format("unknown phone '{}'", fields[f]));
            }
            phones.push_back(*phone);
        }
        if (phones.empty())
            throw Error(ErrorKind::kParse, at,
                        fmt::format("word \"{}\" has no phones", entry.word));
        entry.syllables = syllabify(phones);
        if (entry.syllables.size() > CmuDictionary::kMaxSyllables) {
            throw Error(
                ErrorKind::kParse, at,
                fmt::format("entry has more than {} syllables", CmuDictionary::kMaxSyllables));
        }
        out.push_back(std::move(entry));
    }
    return out;
}

bool festivalForm(std::string_view text) {
    std::size_t pos = 0;
    while (pos < text.size()) {
        std::size_t end = text.find('\n', pos);
        if (end == std::string_view::npos) end = text.size();
        std::string_view row = text.substr(pos, end - pos);
        pos = end + 1;
        while (!row.empty() && isSpace(row.front())) row.remove_prefix(1);
        while (!row.empty() && isSpace(row.back())) row.remove_suffix(1);
        if (row.empty() || row.front() == ';') continue;
        return row.front() == '(' || row == "MNCL";
    }
    return false;
}

const std::set<std::string>& englishOnsets() {
    static const std::set<std::string> kOnsets{
        "P R",   "P L",   "B R",   "B L",   "T R",   "D R",   "K R",   "K L",  "G R",
        "G L",   "F R",   "F L",   "TH R",  "SH R",  "S P",   "S T",   "S K",  "S M",
        "S N",   "S L",   "S W",   "S F",   "T W",   "D W",   "K W",   "G W",  "TH W",
        "HH W",  "P Y",   "B Y",   "F Y",   "V Y",   "K Y",   "G Y",   "M Y",  "HH Y",
        "S P R", "S P L", "S T R", "S K R", "S K W", "S K L", "S P Y", "S K Y"};
    return kOnsets;
}

bool isOnset(const std::vector<ArpabetPhone>& phones, std::size_t begin, std::size_t end) {
    if (end - begin == 1) return phones[begin].text() != "NG";
    std::string key;
    for (std::size_t i = begin; i < end; ++i) key += (key.empty() ? "" : " ") + phones[i].text();
    return englishOnsets().count(key) > 0;
}

}  // namespace

const char* cmuDictionaryFormName(CmuDictionaryForm form) {
    return form == CmuDictionaryForm::kFestival ? "festival" : "plain";
}

std::vector<ArpabetPhone> CmuPronunciation::phones() const {
    std::vector<ArpabetPhone> out;
    for (const CmuSyllable& s : syllables) out.insert(out.end(), s.phones.begin(), s.phones.end());
    return out;
}

std::string CmuPronunciation::phonesText() const {
    std::string out;
    for (const ArpabetPhone& p : phones()) out += (out.empty() ? "" : " ") + p.text();
    return out;
}

std::string CmuPronunciation::syllablesText() const {
    std::string out;
    for (const CmuSyllable& s : syllables) {
        if (!out.empty()) out += " - ";
        for (std::size_t i = 0; i < s.phones.size(); ++i)
            out += (i ? " " : "") + s.phones[i].text();
    }
    return out;
}

std::vector<CmuSyllable> syllabify(const std::vector<ArpabetPhone>& phones) {
    std::vector<std::size_t> nuclei;
    for (std::size_t i = 0; i < phones.size(); ++i) {
        if (phones[i].isVowel()) nuclei.push_back(i);
    }
    if (nuclei.empty()) return {CmuSyllable{phones}};
    std::vector<std::size_t> starts{0};
    for (std::size_t k = 1; k < nuclei.size(); ++k) {
        // The next syllable's onset: the longest legal run of consonants ending before its vowel.
        std::size_t start = nuclei[k];
        while (start > nuclei[k - 1] + 1 && isOnset(phones, start - 1, nuclei[k])) --start;
        starts.push_back(start);
    }
    std::vector<CmuSyllable> out;
    for (std::size_t k = 0; k < starts.size(); ++k) {
        const std::size_t end = k + 1 < starts.size() ? starts[k + 1] : phones.size();
        out.push_back(CmuSyllable{
            std::vector<ArpabetPhone>(phones.begin() + static_cast<std::ptrdiff_t>(starts[k]),
                                      phones.begin() + static_cast<std::ptrdiff_t>(end))});
    }
    return out;
}

CmuDictionary CmuDictionary::parse(std::string_view text, const std::string& where) {
    if (text.size() > kMaxBytes) {
        throw Error(ErrorKind::kInvalidArgument, where,
                    fmt::format("{} bytes is more than a CMU dictionary's limit of {} bytes",
                                text.size(), kMaxBytes));
    }
    CmuDictionary dict;
    dict.m_form = festivalForm(text) ? CmuDictionaryForm::kFestival : CmuDictionaryForm::kPlain;
    if (dict.m_form == CmuDictionaryForm::kFestival) {
        std::size_t line = 1, length = 0;
        for (char c : text) {
            if (c == '\n') {
                ++line;
                length = 0;
            } else if (++length > kMaxLineBytes) {
                throw Error(ErrorKind::kParse, fmt::format("{}:{}", where, line),
                            fmt::format("line longer than {} bytes", kMaxLineBytes));
            }
        }
        dict.m_entries = parseFestival(text, where);
    } else {
        dict.m_entries = parsePlain(text, where);
    }
    dict.m_index.reserve(dict.m_entries.size());
    for (std::size_t i = 0; i < dict.m_entries.size(); ++i) {
        std::vector<std::size_t>& same = dict.m_index[lowerAscii(dict.m_entries[i].word)];
        same.push_back(i);
        dict.m_entries[i].variant = static_cast<int>(same.size());
    }
    return dict;
}

CmuDictionary CmuDictionary::read(const std::filesystem::path& path) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec))
        throw Error(ErrorKind::kNotFound, path.string(), "no such dictionary file");
    const auto size = std::filesystem::file_size(path, ec);
    if (!ec && size > kMaxBytes) {
        throw Error(ErrorKind::kInvalidArgument, path.string(),
                    fmt::format("{} bytes is more than a CMU dictionary's limit of {} bytes", size,
                                kMaxBytes));
    }
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error(ErrorKind::kIo, path.string(), "cannot be opened for reading");
    std::ostringstream text;
    text << in.rdbuf();
    if (in.bad()) throw Error(ErrorKind::kIo, path.string(), "read failed");
    return parse(text.str(), path.string());
}

std::vector<const CmuPronunciation*> CmuDictionary::lookup(std::string_view word) const {
    std::vector<const CmuPronunciation*> out;
    const auto it = m_index.find(lowerAscii(word));
    if (it == m_index.end()) return out;
    for (std::size_t i : it->second) out.push_back(&m_entries[i]);
    return out;
}

}  // namespace prosodb::importers
