// importers/partitur.cpp: the Partitur header and the ORT, KAN and MAU tiers.
#include "importers/partitur.h"

#include <system_error>

#include <fmt/format.h>

#include "importers/internal/label_text.h"
#include "schema/error.h"

namespace prosodb::importers {

using schema::Error;
using schema::ErrorKind;

namespace {

constexpr std::uintmax_t kMaxPartiturBytes = 64u << 20;

// The rest of the line after `fields` whitespace-separated fields (a word may hold spaces).
std::string_view afterFields(std::string_view line, std::size_t fields) {
    std::size_t pos = 0;
    for (std::size_t f = 0; f < fields; ++f) {
        pos = line.find_first_not_of(" \t", pos);
        if (pos == std::string_view::npos) return {};
        pos = line.find_first_of(" \t", pos);
        if (pos == std::string_view::npos) return {};
    }
    return trimmed(line.substr(pos));
}

}  // namespace

PartiturFile parsePartitur(std::string_view text, const std::string& where) {
    PartiturFile file;
    bool body = false;
    bool hasMau = false;
    const std::vector<std::string_view> lines = textLines(text);
    for (std::size_t i = 0; i < lines.size(); ++i) {
        const std::string place = fmt::format("{}:{}", where, i + 1);
        const std::string_view line = trimmed(lines[i]);
        if (line.empty()) continue;
        const std::size_t colon = line.find(':');
        if (colon == std::string_view::npos)
            throw Error(ErrorKind::kParse, place, "expected `KEY: value`");
        const std::string_view key = line.substr(0, colon);
        const std::string_view rest = line.substr(colon + 1);
        const auto fields = whitespaceFields(rest);
        if (!body) {
            if (key == "LBD") {
                body = true;
            } else if (key == "SAM") {
                double rate = 0;
                if (fields.size() != 1 || !parseFiniteDouble(fields[0], rate) || rate <= 0)
                    throw Error(
                        ErrorKind::kParse, place,
                        fmt::format("SAM '{}' is not a positive sample rate", trimmed(rest)));
                file.sampleRate = rate;
            }
            continue;
        }
        if (key == "ORT" || key == "KAN") {
            std::int64_t index = 0;
            if (fields.size() < 2 || !parseInt64(fields[0], index) || index < 0)
                throw Error(ErrorKind::kParse, place,
                            fmt::format("expected `{}: index word`", key));
            (key == "ORT" ? file.words : file.canonical)[static_cast<int>(index)] =
                std::string(afterFields(rest, 1));
        } else if (key == "MAU") {
            PartiturSegment s;
            std::int64_t word = 0;
            if (fields.size() < 4 || !parseInt64(fields[0], s.start) ||
                !parseInt64(fields[1], s.duration) || !parseInt64(fields[2], word) || s.start < 0 ||
                s.duration < 0 || word < -1) {
                throw Error(
                    ErrorKind::kParse, place,
                    "expected `MAU: start duration word phone` (samples, word index or -1)");
            }
            s.word = static_cast<int>(word);
            s.phone = std::string(fields[3]);
            if (!file.segments.empty()) {
                const PartiturSegment& p = file.segments.back();
                if (s.start <= p.start + p.duration)
                    throw Error(ErrorKind::kParse, place,
                                fmt::format("segment at sample {} starts before the previous one "
                                            "ends (sample {})",
                                            s.start, p.start + p.duration));
            }
            file.segments.push_back(std::move(s));
            hasMau = true;
        }
    }
    if (file.sampleRate <= 0) throw Error(ErrorKind::kParse, where, "the header has no SAM");
    if (!hasMau) throw Error(ErrorKind::kParse, where, "no MAU tier (the phonetic segmentation)");
    for (const PartiturSegment& s : file.segments) {
        if (s.word >= 0 && file.words.count(s.word) == 0)
            throw Error(ErrorKind::kParse, where,
                        fmt::format("MAU segment at sample {} names word {}, which ORT lacks",
                                    s.start, s.word));
    }
    return file;
}

PartiturFile readPartitur(const std::filesystem::path& path) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec))
        throw Error(ErrorKind::kNotFound, path.string(), "no such Partitur file");
    return parsePartitur(readBoundedText(path, kMaxPartiturBytes), path.string());
}

}  // namespace prosodb::importers
