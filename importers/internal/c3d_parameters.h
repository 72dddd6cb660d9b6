// importers/internal/c3d_parameters.h: a C3D parameter section, parsed into groups of typed
// parameters.
#pragma once

#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "importers/internal/c3d_codec.h"

namespace prosodb::importers {

// One parameter. type: −1 char, 1 byte, 2 int16, 4 float. Char data are in `chars`; the
// others in `numbers` (int16 as signed), first dimension varying fastest.
struct C3dParameter {
    std::string group;  // Upper case.
    std::string name;   // Upper case.
    int type = 0;
    std::vector<int> dims;
    std::vector<double> numbers;
    std::string chars;
    std::size_t offset = 0;  // Byte offset of the record in the file, for messages.

    // The strings of a char array (dims[0] characters each), right-trimmed of spaces and NULs.
    std::vector<std::string> strings() const;
};

// All parameters of a file, looked up as ("POINT", "SCALE").
class C3dParameters {
public:
    // Parses the section starting at byte `start`; records are followed by their offsets,
    // never assumed packed. kParse naming the byte offset for a record that runs past the end
    // or points backwards, or a count that does not fit in the file.
    static C3dParameters parse(const C3dBytes& bytes, std::size_t start);

    const C3dParameter* find(const std::string& group, const std::string& name) const;
    // The first number of a numeric parameter, if present and non-empty.
    std::optional<double> number(const std::string& group, const std::string& name) const;
    // An int16 parameter read as unsigned (counts such as POINT:USED), or a float one.
    std::optional<double> count(const std::string& group, const std::string& name) const;
    // The strings of `name`, `name2`, `name3`... concatenated (LABELS, LABELS2...).
    std::vector<std::string> strings(const std::string& group, const std::string& name) const;
    // The numbers of `name`, `name2`... concatenated (ANALOG:SCALE, SCALE2...).
    std::vector<double> numbers(const std::string& group, const std::string& name) const;
    bool hasGroup(const std::string& group) const;

private:
    std::map<std::string, C3dParameter> m_byKey;  // "GROUP:NAME".
};

}  // namespace prosodb::importers
