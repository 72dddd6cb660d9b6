// importers/partitur.h: BAS Partitur files (.par, WebMAUS's output): the orthographic words and
// the phonetic segmentation (tiers ORT and MAU).
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace prosodb::importers {

// One MAU line: a phone (SAMPA, "<p:>" a pause) of `word` (an ORT index; -1 for a pause) over
// samples [start, start + duration] (duration inclusive, as in emuDB: the next phone starts at
// start + duration + 1).
struct PartiturSegment {
    std::int64_t start = 0;
    std::int64_t duration = 0;
    int word = -1;
    std::string phone;
};

struct PartiturFile {
    double sampleRate = 0.0;                // SAM, Hz.
    std::map<int, std::string> words;       // ORT: index -> word as written.
    std::map<int, std::string> canonical;   // KAN: index -> canonical pronunciation (SAMPA).
    std::vector<PartiturSegment> segments;  // MAU, in file order (time order).
};

// Parses a Partitur file: header lines `KEY: value` up to `LBD:`, then tier lines, fields
// separated by tabs or spaces; tiers other than ORT, KAN and MAU are skipped. kParse
// "where:line: problem" for a missing or non-positive SAM, a malformed ORT/KAN/MAU line, a MAU
// segment that starts before the previous one ends or names a word ORT lacks, no MAU tier.
PartiturFile parsePartitur(std::string_view text, const std::string& where);
// Reads a file (at most 64 MB); kNotFound, kIo, then as parsePartitur.
PartiturFile readPartitur(const std::filesystem::path& path);

}  // namespace prosodb::importers
