// importers/ssff.h: the SSFF binary track format of EMU/wrassp, read and written losslessly.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace prosodb::importers {

// SSFF's value types: CHAR int8, BYTE uint8, SHORT int16, LONG int32, FLOAT, DOUBLE.
enum class SsffType { kChar, kByte, kShort, kLong, kFloat, kDouble };

// "CHAR", "BYTE", ... and back; ssffTypeFromName returns nullopt for other words.
const char* ssffTypeName(SsffType type);
std::optional<SsffType> ssffTypeFromName(const std::string& name);
// Bytes one value of the type takes in a record (1, 1, 2, 4, 4, 8).
int ssffTypeSize(SsffType type);

// One Column line and its data: `fields` values per record, held as double (every SSFF type
// converts to double exactly).
struct SsffColumn {
    std::string name;
    SsffType type = SsffType::kDouble;
    int fields = 1;              // >= 1.
    std::vector<double> values;  // records × fields, row-major.
};

// A "generic variable" header line: `<name> <type> <value...>`, value kept as the text after
// the type (e.g. Original_Freq DOUBLE 20000.0, Comment CHAR free text).
struct SsffVariable {
    std::string name;
    SsffType type = SsffType::kDouble;
    std::string value;
    int columnsBefore = 0;  // How many Column lines precede it, so that writes keep the order.
};

struct SsffFile {
    bool bigEndian = false;           // Machine SPARC; IBM-PC and VAX are little-endian.
    double recordFreq = 0.0;          // Records per second, > 0.
    double startTime = 0.0;           // Seconds, time of record 0, >= 0.
    std::vector<SsffColumn> columns;  // In header order, at least one.
    std::vector<SsffVariable> variables;
    std::int64_t records = 0;

    const SsffColumn* findColumn(const std::string& name) const;
    const SsffVariable* findVariable(const std::string& name) const;
    // Original_Freq, the audio rate the track was computed from, when the header has it.
    std::optional<double> originalFreq() const;
};

// Parses SSFF bytes; `where` names the source in errors. kParse ("where:line N: ..." for the
// header, "where: byte N: ..." for data) when the magic line is missing, the header has no
// end marker within 64 KiB, a required line (Machine, Record_Freq, Column) is missing or
// malformed, a number is out of range, or the data are not a whole number of records.
SsffFile parseSsff(std::span<const std::uint8_t> bytes, const std::string& where);
// Reads a file; kIo when unreadable, then as parseSsff.
SsffFile readSsff(const std::filesystem::path& path);

// The file's bytes: header lines (Machine IBM-PC or SPARC, Record_Freq and Start_Time with at
// least one decimal, variables where they stood), 17 dashes, then the records. Values are
// rounded and clamped to integer types' ranges. kInvalidArgument when there are no columns,
// a non-positive rate, a column with no fields, or a column whose values are not `records`
// whole records.
std::vector<std::uint8_t> encodeSsff(const SsffFile& file);
// Writes encodeSsff's bytes; kIo when the file cannot be written.
void writeSsff(const std::filesystem::path& path, const SsffFile& file);

}  // namespace prosodb::importers
