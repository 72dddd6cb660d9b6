// importers/lab_file.cpp: xlabel header and marks; EMU's end-of-segment convention to samples and
// back.
#include "importers/lab_file.h"

#include <cmath>
#include <fstream>

#include <fmt/format.h>

#include "importers/internal/label_text.h"
#include "schema/error.h"

namespace prosodb::importers {

using schema::Error;
using schema::ErrorKind;

namespace {

constexpr const char* kGapLabel = "H#";

std::string labPlace(const std::string& where, int line) {
    return fmt::format("{}:{}", where, line);
}

// The shortest decimal form (6 to 17 decimals) of t that parses back to a value for which
// `ok` holds; EMU's own files use 6.
template <typename Ok>
std::string timeText(double t, Ok ok) {
    for (int decimals = 6; decimals <= 17; ++decimals) {
        std::string s = fmt::format("{:.{}f}", t, decimals);
        double back = 0;
        if (parseFiniteDouble(s, back) && ok(back)) return s;
    }
    return fmt::format("{:.17g}", t);
}

}  // namespace

std::string LabFile::headerValue(const std::string& key) const {
    for (const auto& [k, v] : header) {
        if (k == key) return v;
    }
    return {};
}

LabFile parseLabFile(std::string_view text, const std::string& where) {
    const std::vector<std::string_view> lines = textLines(text);
    LabFile file;
    std::size_t i = 0;
    for (; i < lines.size(); ++i) {
        const std::string_view line = trimmed(lines[i]);
        if (line == "#") break;
        const auto fields = whitespaceFields(line);
        if (fields.empty()) continue;
        const std::size_t keyEnd = line.find_first_of(" \t");
        std::string value = keyEnd == std::string_view::npos
                                ? std::string()
                                : std::string(trimmed(line.substr(keyEnd)));
        file.header.emplace_back(std::string(fields[0]), std::move(value));
    }
    if (i == lines.size()) {
        throw Error(ErrorKind::kParse, labPlace(where, static_cast<int>(lines.size())),
                    "no \"#\" line ends the header: not an ESPS/xlabel label file, or truncated");
    }
    double previous = 0;
    for (++i; i < lines.size(); ++i) {
        const int number = static_cast<int>(i + 1);
        std::string_view line = trimmed(lines[i]);
        if (line.empty()) continue;
        LabLine mark;
        mark.lineNumber = number;
        const std::size_t timeEnd = line.find_first_of(" \t");
        if (timeEnd == std::string_view::npos) {
            throw Error(
                ErrorKind::kParse, labPlace(where, number),
                fmt::format("'{}' has no colour field (expected \"<time> <colour> <label>\")",
                            line));
        }
        const std::string_view timeText = line.substr(0, timeEnd);
        if (!parseFiniteDouble(timeText, mark.time) || mark.time < 0) {
            throw Error(ErrorKind::kParse, labPlace(where, number),
                        fmt::format("time '{}' is not a number >= 0", timeText));
        }
        if (mark.time < previous) {
            throw Error(
                ErrorKind::kParse, labPlace(where, number),
                fmt::format("time {} is before the previous mark's {}: marks must not go backwards",
                            timeText, previous));
        }
        previous = mark.time;
        line = trimmed(line.substr(timeEnd));
        const std::size_t colorEnd = line.find_first_of(" \t");
        mark.color = std::string(line.substr(0, colorEnd));
        if (colorEnd != std::string_view::npos)
            mark.label = std::string(trimmed(line.substr(colorEnd)));
        file.lines.push_back(std::move(mark));
    }
    return file;
}

LabFile readLabFile(const std::filesystem::path& path) {
    return parseLabFile(readBoundedText(path, kMaxLabelFileBytes), path.string());
}

std::string labFileText(const LabFile& file) {
    std::string out;
    if (file.header.empty()) {
        out += "signal unknown\nnfields 1\n";
    }
    for (const auto& [key, value] : file.header)
        out += value.empty() ? key + "\n" : key + " " + value + "\n";
    out += "#\n";
    for (const LabLine& line : file.lines) {
        const std::string t = timeText(line.time, [&](double back) { return back == line.time; });
        out +=
            fmt::format("\t{}\t{}\t{}\n", t, line.color.empty() ? "125" : line.color, line.label);
    }
    return out;
}

void writeLabFile(const std::filesystem::path& path, const LabFile& file) {
    const std::string text = labFileText(file);
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    if (!out) throw Error(ErrorKind::kIo, path.string(), "cannot open for writing");
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
    if (!out) throw Error(ErrorKind::kIo, path.string(), "write failed");
}

std::vector<schema::Item> labItems(const LabFile& file,
                                   const schema::LevelDef& level,
                                   const LabTiming& timing,
                                   std::int64_t firstId,
                                   const std::string& where) {
    if (level.type == schema::LevelType::kItem) {
        throw Error(ErrorKind::kInvalidArgument, where,
                    fmt::format("level {} is an ITEM level, which has no times for a label file",
                                level.name));
    }
    if (!(timing.rateHz > 0) || !(timing.timeFactor > 0) || !std::isfinite(timing.rateHz) ||
        !std::isfinite(timing.timeFactor)) {
        throw Error(ErrorKind::kInvalidArgument, where,
                    fmt::format("sample rate {} Hz and time factor {} must be positive",
                                timing.rateHz, timing.timeFactor));
    }
    // Exactly 1 for seconds, so that t·rate is the very product emuR floors.
    const double scale = timing.timeFactor / 1000.0;
    const double kMaxSample = 9.0e15;  // Below 2^53: every sample position stays exact.
    auto samples = [&](const LabLine& line) {
        const double s = line.time * scale * timing.rateHz;
        if (!(s < kMaxSample)) {
            throw Error(ErrorKind::kParse, labPlace(where, line.lineNumber),
                        fmt::format("time {} is too large for a sample position", line.time));
        }
        return s;
    };
    std::vector<schema::Item> items;
    std::int64_t id = firstId;
    auto add = [&](const LabLine& line) -> schema::Item& {
        schema::Item item;
        item.level = level.name;
        item.localId = id++;
        item.seqIdx = static_cast<std::int64_t>(items.size());
        item.labels.push_back({level.name, line.label});
        items.push_back(std::move(item));
        return items.back();
    };
    if (level.type == schema::LevelType::kEvent) {
        for (const LabLine& line : file.lines)
            add(line).samplePoint = static_cast<std::int64_t>(std::nearbyint(samples(line)));
        return items;
    }
    std::int64_t start = 0;
    bool haveStart = false;
    for (const LabLine& line : file.lines) {
        const auto boundary = static_cast<std::int64_t>(std::floor(samples(line)));
        if (haveStart && line.label != kGapLabel) {
            const std::int64_t dur = boundary - start - 1;
            if (dur < 0) {
                throw Error(ErrorKind::kParse, labPlace(where, line.lineNumber),
                            fmt::format("segment '{}' ends at sample {}, where it starts: shorter "
                                        "than one sample at {} Hz",
                                        line.label, boundary, timing.rateHz));
            }
            schema::Item& item = add(line);
            item.sampleStart = start;
            item.sampleDur = dur;
        }
        start = boundary;
        haveStart = true;
    }
    return items;
}

LabFile labFromItems(const std::vector<schema::Item>& items,
                     const schema::LevelDef& level,
                     const std::string& attribute,
                     double rateHz,
                     const std::string& signal) {
    const std::string where = fmt::format("level {}", level.name);
    if (level.type == schema::LevelType::kItem) {
        throw Error(ErrorKind::kInvalidArgument, where,
                    "is an ITEM level: a label file holds only SEGMENT or EVENT levels");
    }
    if (!(rateHz > 0))
        throw Error(ErrorKind::kInvalidArgument, where,
                    fmt::format("sample rate {} Hz is not positive", rateHz));
    LabFile file;
    file.header = {{"signal", signal}, {"nfields", "1"}};
    auto labelOf = [&](const schema::Item& item) {
        const std::string* l = item.label(attribute);
        return l ? *l : std::string();
    };
    auto mark = [&](std::int64_t sample, std::string label, bool floors) {
        LabLine line;
        const double t = floors ? (static_cast<double>(sample) + 0.5) / rateHz
                                : static_cast<double>(sample) / rateHz;
        // Print-then-parse must give the same sample back; labFileText keeps the exact double.
        const std::string text = timeText(t, [&](double back) {
            const double s = back * rateHz;
            return floors ? static_cast<std::int64_t>(std::floor(s)) == sample
                          : static_cast<std::int64_t>(std::nearbyint(s)) == sample;
        });
        parseFiniteDouble(text, line.time);
        line.label = std::move(label);
        file.lines.push_back(std::move(line));
    };
    if (level.type == schema::LevelType::kEvent) {
        for (const schema::Item& item : items) {
            if (!item.samplePoint)
                throw Error(ErrorKind::kInvalidArgument,
                            fmt::format("{} item {}", where, item.localId),
                            "EVENT has no sample point");
            mark(*item.samplePoint, labelOf(item), false);
        }
        return file;
    }
    std::int64_t end = -1;  // The boundary sample after the previous segment; -1 before the first.
    for (const schema::Item& item : items) {
        if (!item.sampleStart || !item.sampleDur) {
            throw Error(ErrorKind::kInvalidArgument, fmt::format("{} item {}", where, item.localId),
                        "SEGMENT has no start and duration");
        }
        const std::int64_t start = *item.sampleStart;
        if (end >= 0 && start < end) {
            throw Error(ErrorKind::kInvalidArgument, fmt::format("{} item {}", where, item.localId),
                        fmt::format("starts at sample {}, before the previous segment ends (sample "
                                    "{}): a label file cannot overlap",
                                    start, end));
        }
        if (end != start) mark(start, kGapLabel, true);
        end = start + *item.sampleDur + 1;
        mark(end, labelOf(item), true);
    }
    return file;
}

}  // namespace prosodb::importers
