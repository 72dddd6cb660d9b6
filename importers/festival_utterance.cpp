// importers/festival_utterance.cpp: a record-per-line reader for the Festival dump, and its
// hierarchy.
#include "importers/festival_utterance.h"

#include <charconv>
#include <cmath>
#include <optional>

#include <fmt/format.h>

#include "schema/error.h"

namespace prosodb::importers {

using schema::Error;
using schema::ErrorKind;

namespace {

constexpr double kMaxRate = 1e6;
constexpr double kMaxSeconds = 3600;
constexpr std::size_t kMaxLineBytes = 1 << 16;

// One line of the dump cut into its first `fields` words and the rest of the line.
class Record {
public:
    Record(std::string_view line, std::string where) : m_line(line), m_where(std::move(where)) {}

    const std::string& where() const { return m_where; }

    // The next space-separated word; kParse naming `what` when the line has no more.
    std::string_view word(const char* what) {
        while (m_pos < m_line.size() && m_line[m_pos] == ' ') ++m_pos;
        const std::size_t start = m_pos;
        while (m_pos < m_line.size() && m_line[m_pos] != ' ') ++m_pos;
        if (m_pos == start) fail(fmt::format("missing {}", what));
        return m_line.substr(start, m_pos - start);
    }
    // What follows the next space: a name that may itself hold spaces (possibly empty).
    std::string rest() {
        if (m_pos < m_line.size() && m_line[m_pos] == ' ') ++m_pos;
        return std::string(m_line.substr(std::min(m_pos, m_line.size())));
    }
    std::int64_t integer(const char* what) {
        const std::string_view w = word(what);
        std::int64_t v = 0;
        const auto [end, ec] = std::from_chars(w.data(), w.data() + w.size(), v);
        if (ec != std::errc() || end != w.data() + w.size())
            fail(fmt::format("{} '{}' is not an integer", what, w));
        return v;
    }
    double number(const char* what) {
        const std::string_view w = word(what);
        double v = 0;
        const auto [end, ec] = std::from_chars(w.data(), w.data() + w.size(), v);
        if (ec != std::errc() || end != w.data() + w.size() || !std::isfinite(v)) {
            fail(fmt::format("{} '{}' is not a number", what, w));
        }
        return v;
    }
    void done() {
        while (m_pos < m_line.size() && m_line[m_pos] == ' ') ++m_pos;
        if (m_pos < m_line.size())
            fail(fmt::format("unexpected '{}' at the end of the line", m_line.substr(m_pos)));
    }
    [[noreturn]] void fail(const std::string& problem) const {
        throw Error(ErrorKind::kParse, m_where, problem);
    }

private:
    std::string_view m_line;
    std::string m_where;
    std::size_t m_pos = 0;
};

// A 1-based id that must be the next of its kind.
void expectNextId(Record& r, std::size_t count, const char* kind) {
    const std::int64_t id = r.integer("id");
    if (id != static_cast<std::int64_t>(count) + 1)
        r.fail(fmt::format("{} id {} is out of sequence (expected {})", kind, id, count + 1));
}

// A 1-based reference to one of `count` items, returned 0-based.
std::size_t reference(Record& r, std::size_t count, const char* kind) {
    const std::int64_t id = r.integer(kind);
    if (id < 1 || id > static_cast<std::int64_t>(count))
        r.fail(fmt::format("{} {} does not exist (there are {})", kind, id, count));
    return static_cast<std::size_t>(id - 1);
}

bool isPhraseTone(const std::string& tone) {
    return tone.find('%') != std::string::npos || (!tone.empty() && tone.back() == '-');
}

}  // namespace

std::vector<FestivalUtterance> parseFestivalDump(std::string_view text, const std::string& where) {
    std::vector<FestivalUtterance> out;
    FestivalUtterance* current = nullptr;
    bool header = false, finished = false;
    std::size_t lineNo = 0, pos = 0;
    std::size_t orphanLine = 0, orphanFrom = 0;  // The first phone still without a syllable.
    while (pos < text.size()) {
        std::size_t end = text.find('\n', pos);
        if (end == std::string_view::npos) end = text.size();
        std::string_view line = text.substr(pos, end - pos);
        pos = end + 1;
        ++lineNo;
        if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
        Record r(line, fmt::format("{}:{}", where, lineNo));
        if (line.size() > kMaxLineBytes)
            r.fail(fmt::format("line longer than {} bytes", kMaxLineBytes));
        if (line.empty()) continue;
        if (finished) r.fail("text after the final \"done\"");
        const std::string_view kind = r.word("record");
        if (!header) {
            if (kind != "prosodb-festival-dump")
                r.fail("not a prosodb Festival dump (expected \"prosodb-festival-dump 1\")");
            if (r.integer("version") != 1)
                r.fail("unsupported dump version (this prosodb reads version 1)");
            r.done();
            header = true;
            continue;
        }
        if (kind == "error")
            throw Error(ErrorKind::kUnsupported, r.where(), "Festival: " + r.rest());
        if (kind == "done") {
            if (current) r.fail("\"done\" inside an utterance (its \"end\" is missing)");
            r.done();
            finished = true;
            continue;
        }
        if (kind == "utterance") {
            if (current) r.fail("utterance starts before the previous one's \"end\"");
            expectNextId(r, out.size(), "utterance");
            r.done();
            current = &out.emplace_back();
            continue;
        }
        if (!current) r.fail(fmt::format("record '{}' outside an utterance", kind));
        FestivalUtterance& u = *current;
        if (kind == "text") {
            u.text = r.rest();
        } else if (kind == "rate") {
            u.sampleRate = r.number("rate");
            if (!(u.sampleRate > 0 && u.sampleRate <= kMaxRate))
                r.fail(fmt::format("sample rate {} Hz is outside (0, 1000000]", u.sampleRate));
            r.done();
        } else if (kind == "samples") {
            u.samples = r.integer("samples");
            if (u.sampleRate <= 0) r.fail("samples before the rate");
            if (u.samples < 0 || u.samples > u.sampleRate * kMaxSeconds)
                r.fail(fmt::format("{} samples is negative or more than an hour", u.samples));
            r.done();
        } else if (kind == "phrase") {
            expectNextId(r, u.phrases.size(), "phrase");
            u.phrases.push_back({std::string(r.word("phrase name"))});
            r.done();
        } else if (kind == "word") {
            expectNextId(r, u.words.size(), "word");
            FestivalWord w;
            w.phrase = reference(r, u.phrases.size(), "phrase");
            w.partOfSpeech = std::string(r.word("part of speech"));
            w.name = r.rest();
            if (w.name.empty()) r.fail("word without a name");
            u.words.push_back(std::move(w));
        } else if (kind == "token") {
            const std::size_t w = reference(r, u.words.size(), "word");
            u.words[w].token = r.rest();
        } else if (kind == "syllable") {
            expectNextId(r, u.syllables.size(), "syllable");
            FestivalSyllable s;
            s.word = reference(r, u.words.size(), "word");
            const std::int64_t stress = r.integer("stress");
            if (stress < 0 || stress > 2) r.fail(fmt::format("stress {} is not 0, 1 or 2", stress));
            s.stress = static_cast<int>(stress);
            const std::int64_t accented = r.integer("accented");
            if (accented != 0 && accented != 1)
                r.fail(fmt::format("accented {} is not 0 or 1", accented));
            s.accented = accented == 1;
            r.done();
            u.syllables.push_back(std::move(s));
        } else if (kind == "segment") {
            FestivalSegment s;
            const std::int64_t syllable = r.integer("syllable");
            if (syllable != 0) {
                if (syllable < 1 || syllable > static_cast<std::int64_t>(u.syllables.size())) {
                    r.fail(fmt::format("syllable {} does not exist (there are {})", syllable,
                                       u.syllables.size()));
                }
                s.syllable = static_cast<std::ptrdiff_t>(syllable - 1);
            }
            s.end = r.number("end time");
            const double previous = u.segments.empty() ? 0.0 : u.segments.back().end;
            if (!(s.end > previous))
                r.fail(fmt::format("segment ends at {} s, not after the previous end {} s", s.end,
                                   previous));
            if (u.sampleRate > 0 && s.end > kMaxSeconds)
                r.fail(fmt::format("segment end {} s is more than an hour", s.end));
            s.name = std::string(r.word("phone"));
            r.done();
            if (!festivalToArpabet(s.name, 0))
                r.fail(fmt::format("phone '{}' is not in Festival's radio phone set", s.name));
            const bool pause = isFestivalPause(s.name);
            if (pause && s.syllable >= 0)
                r.fail(fmt::format("pause '{}' inside a syllable", s.name));
            // Post-lexical rules (ked's "er" -> "er r") add phones outside SylStructure: such a
            // phone joins the syllable before it, or else the one after it.
            if (!pause && s.syllable < 0 && !u.segments.empty())
                s.syllable = u.segments.back().syllable;
            if (pause && orphanLine > 0) {
                throw Error(
                    ErrorKind::kParse, fmt::format("{}:{}", where, orphanLine),
                    fmt::format("phone '{}' belongs to no syllable", u.segments[orphanFrom].name));
            }
            if (!pause && s.syllable < 0 && orphanLine == 0) {
                orphanLine = lineNo;
                orphanFrom = u.segments.size();
            }
            u.segments.push_back(std::move(s));
            if (u.segments.back().syllable >= 0) {
                for (std::size_t k = orphanLine > 0 ? orphanFrom : u.segments.size() - 1;
                     k < u.segments.size(); ++k) {
                    FestivalSegment& seg = u.segments[k];
                    seg.syllable = u.segments.back().syllable;
                    seg.phonemes = *festivalToArpabet(
                        seg.name, u.syllables[static_cast<std::size_t>(seg.syllable)].stress);
                }
                orphanLine = 0;
            }
        } else if (kind == "tone") {
            const std::size_t s = reference(r, u.syllables.size(), "syllable");
            u.syllables[s].tones.emplace_back(r.word("tone"));
            r.done();
        } else if (kind == "end") {
            if (u.sampleRate <= 0) r.fail("utterance without its rate");
            if (orphanLine > 0) {
                throw Error(
                    ErrorKind::kParse, fmt::format("{}:{}", where, orphanLine),
                    fmt::format("phone '{}' belongs to no syllable", u.segments[orphanFrom].name));
            }
            r.done();
            current = nullptr;
        } else {
            r.fail(fmt::format("unknown record '{}'", kind));
        }
    }
    const std::string atEnd = fmt::format("{}:{}", where, lineNo);
    if (!header) throw Error(ErrorKind::kParse, atEnd, "empty: not a prosodb Festival dump");
    if (current)
        throw Error(ErrorKind::kParse, atEnd, "truncated: the last utterance has no \"end\"");
    if (!finished)
        throw Error(ErrorKind::kParse, atEnd,
                    "truncated: no final \"done\" (Festival stopped early)");
    return out;
}

schema::Annotation festivalAnnotation(const FestivalUtterance& u, const std::string& where) {
    schema::Annotation a;
    std::int64_t nextId = 1;
    auto add = [&](const char* level, std::vector<schema::Label> labels) {
        schema::Item item;
        item.localId = nextId++;
        item.level = level;
        item.labels = std::move(labels);
        a.items.push_back(std::move(item));
        return a.items.back().localId;
    };
    const std::int64_t utterance = add("Utterance", {{"Utterance", u.text}});
    std::vector<std::int64_t> phraseIds, wordIds, syllableIds;
    std::vector<std::string> boundary(u.phrases.size());
    std::vector<bool> wordAccented(u.words.size(), false);
    for (const FestivalSyllable& s : u.syllables) {
        for (const std::string& tone : s.tones) {
            if (isPhraseTone(tone)) {
                boundary[u.words[s.word].phrase] = tone;
            } else {
                wordAccented[s.word] = true;
            }
        }
    }
    for (std::size_t p = 0; p < u.phrases.size(); ++p) {
        phraseIds.push_back(
            add("Phrase", {{"Phrase", boundary[p].empty() ? u.phrases[p].name : boundary[p]}}));
        a.links.push_back({utterance, phraseIds.back(), {}});
    }
    for (std::size_t w = 0; w < u.words.size(); ++w) {
        const FestivalWord& word = u.words[w];
        wordIds.push_back(add(
            "Word",
            {{"Word", word.name}, {"Accent", wordAccented[w] ? "S" : "W"}, {"Text", word.token}}));
        a.links.push_back({phraseIds[word.phrase], wordIds.back(), {}});
    }
    for (const FestivalSyllable& s : u.syllables) {
        std::string accent;
        for (const std::string& tone : s.tones) {
            if (!isPhraseTone(tone)) {
                accent = tone;
                break;
            }
        }
        syllableIds.push_back(
            add("Syllable", {{"Syllable", s.stress > 0 ? "S" : "W"}, {"Pitch_Accent", accent}}));
        a.links.push_back({wordIds[s.word], syllableIds.back(), {}});
    }
    std::vector<std::vector<std::int64_t>> phonemeIds(u.segments.size());
    for (std::size_t k = 0; k < u.segments.size(); ++k) {
        const FestivalSegment& seg = u.segments[k];
        for (const ArpabetPhone& phone : seg.phonemes) {
            phonemeIds[k].push_back(add("Phoneme", {{"Phoneme", phone.text()}}));
            a.links.push_back(
                {syllableIds[static_cast<std::size_t>(seg.syllable)], phonemeIds[k].back(), {}});
        }
    }
    std::int64_t start = 0;
    for (std::size_t k = 0; k < u.segments.size(); ++k) {
        const FestivalSegment& seg = u.segments[k];
        std::int64_t end = std::llround(seg.end * u.sampleRate);
        if (end > u.samples) {
            if (end - u.samples > 1 || k + 1 != u.segments.size()) {
                throw Error(ErrorKind::kParse,
                            fmt::format("{}: segment {} '{}'", where, k + 1, seg.name),
                            fmt::format("ends at {} s, after the wave's {} s", seg.end,
                                        static_cast<double>(u.samples) / u.sampleRate));
            }
            end = u.samples;
        }
        if (end - start < 1) {
            throw Error(ErrorKind::kParse,
                        fmt::format("{}: segment {} '{}'", where, k + 1, seg.name),
                        fmt::format("ending at {} s is shorter than one sample at {} Hz", seg.end,
                                    u.sampleRate));
        }
        const std::int64_t id = add("Phonetic", {{"Phonetic", seg.name}});
        schema::Item& item = a.items.back();
        item.sampleStart = start;
        item.sampleDur = end - start - 1;
        for (std::int64_t phoneme : phonemeIds[k]) a.links.push_back({phoneme, id, {}});
        start = end;
    }
    return a;
}

}  // namespace prosodb::importers
