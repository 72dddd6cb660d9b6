// importers/lab_file.h: ESPS/xlabel label files (EMU's .lab and .tone) read, written, and mapped to
// items.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "schema/hierarchy.h"

namespace prosodb::importers {

// One data line: "<time> <color> <label>". The label is the rest of the line (it may hold
// spaces, or ";"-separated fields when the header says nfields > 1) and may be empty.
struct LabLine {
    double time = 0;  // In the file's unit (seconds for every xlabel file seen), >= 0.
    std::string color = "125";
    std::string label;
    int lineNumber = 0;  // 1-based line in the file; 0 for lines made in memory.
};

// A whole file: the header lines before the "#" line, as key and rest of line in file order
// ("signal" "msajc003", "nfields" "1"), then the data lines in file order.
struct LabFile {
    std::vector<std::pair<std::string, std::string>> header;
    std::vector<LabLine> lines;

    // The value of the first header line with this key, or "" when there is none.
    std::string headerValue(const std::string& key) const;
};

// Files larger than this are refused before they are read (the largest real ones are a few kB).
constexpr std::uintmax_t kMaxLabelFileBytes = 64u << 20;

// Parses xlabel text as EMU and emuR read it: header lines up to a line that is "#" (a file
// with no "#" line is refused), then one "<time> <color> [label]" line per mark; blank lines
// are skipped, CRLF line ends and a UTF-8 BOM are accepted, times may be in any decimal or
// exponent form. kParse "where:line: ..." when there is no "#" line, a data line has fewer
// than two fields, a time is not a finite number >= 0, or times go backwards.
LabFile parseLabFile(std::string_view text, const std::string& where);
// Reads a file (kIo when unreadable, kParse when over kMaxLabelFileBytes), then as parseLabFile.
LabFile readLabFile(const std::filesystem::path& path);

// The file's text: header lines (a "signal <name>" and "nfields 1" pair when the header is
// empty), "#", then "\t<time>\t<color>\t<label>" lines with the fewest decimals (at least 6)
// that read back to the same double. CRLF is not written.
std::string labFileText(const LabFile& file);
void writeLabFile(const std::filesystem::path& path, const LabFile& file);  // kIo on failure.

// How the times of a file map to samples: seconds = time × timeFactor / 1000 (EMU's template
// :time-factor, the milliseconds per file unit; 1000, the default, means seconds).
struct LabTiming {
    double rateHz = 0;         // The bundle's sample rate, > 0.
    double timeFactor = 1000;  // > 0.
};

// The file's marks as items of `level` (its first attribute, named like the level, gets the
// label), with local ids firstId, firstId + 1, ... in file order. EMU's conventions:
// - SEGMENT: each line marks the END of the segment it labels; the first line only marks the
//   start of the first segment (its label, usually "H#", is dropped); a later line labelled
//   "H#" ends a gap, not a segment. Samples as emuR converts them: a boundary at t seconds is
//   sample floor(t·rate); a segment from boundary a to boundary b has sampleStart a and
//   sampleDur b − a − 1.
// - EVENT: each line is an event at sample round(t·rate) (ties to even, as R rounds).
// - ITEM levels have no times: refused.
// kParse "where:line: ..." for a segment shorter than one sample; kInvalidArgument for an ITEM
// level, a rate or time factor that is not positive.
std::vector<schema::Item> labItems(const LabFile& file,
                                   const schema::LevelDef& level,
                                   const LabTiming& timing,
                                   std::int64_t firstId,
                                   const std::string& where);

// The reverse: items of one SEGMENT or EVENT level (in sequence order) as a file whose times
// read back (through labItems with the same rate, time factor 1000) to the same samples. A
// segment boundary is written half a sample after the boundary sample, so that flooring it
// is safe; gaps between segments are written as "H#" lines; each line's label is the item's
// label of `attribute` ("" when it has none). The header is "signal <signal>", "nfields 1".
// kInvalidArgument for an ITEM level, a SEGMENT without start and duration, an EVENT without
// a point, or segments that overlap.
LabFile labFromItems(const std::vector<schema::Item>& items,
                     const schema::LevelDef& level,
                     const std::string& attribute,
                     double rateHz,
                     const std::string& signal);

}  // namespace prosodb::importers
