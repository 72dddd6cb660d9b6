// importers/internal/c3d_parameters.cpp: walks the parameter records of a C3D file.
#include "importers/internal/c3d_parameters.h"

#include <algorithm>
#include <cctype>

#include <fmt/format.h>

#include "schema/error.h"

namespace prosodb::importers {

namespace {

std::string upper(std::string s) {
    for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    return s;
}

std::string rtrim(std::string s) {
    while (!s.empty() && (s.back() == ' ' || s.back() == '\0')) s.pop_back();
    return s;
}

struct RawParameter {
    int groupId;
    C3dParameter parameter;
};

}  // namespace

std::vector<std::string> C3dParameter::strings() const {
    std::vector<std::string> out;
    if (type != -1) return out;
    if (dims.empty()) {
        if (!chars.empty()) out.push_back(rtrim(chars));
        return out;
    }
    const std::size_t length = static_cast<std::size_t>(dims[0]);
    std::size_t count = 1;
    for (std::size_t i = 1; i < dims.size(); ++i) count *= static_cast<std::size_t>(dims[i]);
    if (length == 0) return std::vector<std::string>(count);
    for (std::size_t i = 0; i < count && (i + 1) * length <= chars.size(); ++i) {
        out.push_back(rtrim(chars.substr(i * length, length)));
    }
    return out;
}

C3dParameters C3dParameters::parse(const C3dBytes& bytes, std::size_t start) {
    std::map<int, std::string> groups;
    std::vector<RawParameter> raw;
    // The section's own block count bounds it; a count of 0 (seen in old files) means "to the end".
    const std::size_t blocks = bytes.u8(start + 2, "parameter block count");
    const std::size_t end =
        blocks == 0 ? bytes.size() : std::min(bytes.size(), start + 512 * blocks);
    std::size_t pos = start + 4;
    const auto where = [&](std::size_t offset) {
        return fmt::format("{}: byte {}", bytes.file(), offset);
    };
    while (pos + 2 <= end) {
        const int nameLength = std::abs(static_cast<int>(bytes.i8(pos, "parameter name length")));
        if (nameLength == 0) break;
        const int id = bytes.i8(pos + 1, "parameter group id");
        const std::string name =
            upper(bytes.text(pos + 2, static_cast<std::size_t>(nameLength), "parameter name"));
        const std::size_t offsetAt = pos + 2 + static_cast<std::size_t>(nameLength);
        const int next = bytes.i16(offsetAt, "parameter offset");
        std::size_t body = offsetAt + 2;
        std::size_t packedEnd = 0;  // Where the record ends by its own contents.
        if (id < 0) {
            groups[-id] = name;
            packedEnd = body + 1 + bytes.u8(body, "group description length");
        } else if (id > 0) {
            C3dParameter p;
            p.name = name;
            p.offset = pos;
            p.type = bytes.i8(body, "parameter type");
            if (p.type != -1 && p.type != 1 && p.type != 2 && p.type != 4) {
                throw schema::Error(
                    schema::ErrorKind::kParse, where(body),
                    fmt::format("parameter {} has type {}, not -1, 1, 2 or 4", name, p.type));
            }
            const int ndims = bytes.u8(body + 1, "parameter dimension count");
            if (ndims > 7) {
                throw schema::Error(
                    schema::ErrorKind::kParse, where(body + 1),
                    fmt::format("parameter {} has {} dimensions; at most 7 are allowed", name,
                                ndims));
            }
            std::size_t elements = 1;
            for (int d = 0; d < ndims; ++d) {
                const int dim =
                    bytes.u8(body + 2 + static_cast<std::size_t>(d), "parameter dimension");
                p.dims.push_back(dim);
                elements *= static_cast<std::size_t>(dim);
            }
            const std::size_t width = static_cast<std::size_t>(std::abs(p.type));
            const std::size_t data = body + 2 + static_cast<std::size_t>(ndims);
            // Dimensions are bytes, so at most 255^7 elements: checked against the file before
            // anything is allocated.
            if (elements > bytes.size() / width) {
                throw schema::Error(
                    schema::ErrorKind::kParse, where(data),
                    fmt::format("parameter {} claims {} values, more than the file holds", name,
                                elements));
            }
            bytes.require(data, elements * width, "parameter data");
            if (p.type == -1) {
                p.chars = bytes.text(data, elements, "parameter data");
            } else {
                p.numbers.reserve(elements);
                for (std::size_t i = 0; i < elements; ++i) {
                    const std::size_t at = data + i * width;
                    if (p.type == 1)
                        p.numbers.push_back(bytes.i8(at, "parameter data"));
                    else if (p.type == 2)
                        p.numbers.push_back(bytes.i16(at, "parameter data"));
                    else
                        p.numbers.push_back(bytes.f32(at, "parameter data"));
                }
            }
            const std::size_t description = data + elements * width;
            packedEnd = description + 1 + bytes.u8(description, "parameter description length");
            raw.push_back({id, std::move(p)});
        }
        if (next == 0) break;
        const std::size_t target = offsetAt + static_cast<std::size_t>(std::max(next, 0));
        if (next > 0 && target <= end) {
            pos = target;
        } else if (packedEnd > pos && packedEnd <= end) {
            // Some writers (the SGI sample02 files) store this offset in the wrong byte order;
            // the record's own length still finds its successor.
            pos = packedEnd;
        } else {
            throw schema::Error(
                schema::ErrorKind::kParse, where(offsetAt),
                fmt::format("record {} points {} bytes on, outside the parameter section "
                            "(bytes {} to {})",
                            name, next, start, end));
        }
    }
    C3dParameters result;
    for (RawParameter& r : raw) {
        const auto group = groups.find(r.groupId);
        r.parameter.group =
            group == groups.end() ? fmt::format("GROUP{}", r.groupId) : group->second;
        std::string key = r.parameter.group + ":" + r.parameter.name;
        result.m_byKey.emplace(std::move(key), std::move(r.parameter));
    }
    for (const auto& [id, name] : groups) {
        // Remember empty groups too, so that hasGroup sees them.
        result.m_byKey.try_emplace(name + ":", C3dParameter{name, "", 0, {}, {}, {}, 0});
    }
    return result;
}

const C3dParameter* C3dParameters::find(const std::string& group, const std::string& name) const {
    const auto it = m_byKey.find(group + ":" + name);
    return it == m_byKey.end() ? nullptr : &it->second;
}

std::optional<double> C3dParameters::number(const std::string& group,
                                            const std::string& name) const {
    const C3dParameter* p = find(group, name);
    if (p == nullptr || p->numbers.empty()) return std::nullopt;
    return p->numbers.front();
}

std::optional<double> C3dParameters::count(const std::string& group,
                                           const std::string& name) const {
    const C3dParameter* p = find(group, name);
    if (p == nullptr || p->numbers.empty()) return std::nullopt;
    const double v = p->numbers.front();
    if (p->type == 2 && v < 0) return v + 65536.0;
    return v;
}

std::vector<std::string> C3dParameters::strings(const std::string& group,
                                                const std::string& name) const {
    std::vector<std::string> out;
    for (int k = 1;; ++k) {
        const C3dParameter* p = find(group, k == 1 ? name : fmt::format("{}{}", name, k));
        if (p == nullptr) break;
        const auto part = p->strings();
        out.insert(out.end(), part.begin(), part.end());
    }
    return out;
}

std::vector<double> C3dParameters::numbers(const std::string& group,
                                           const std::string& name) const {
    std::vector<double> out;
    for (int k = 1;; ++k) {
        const C3dParameter* p = find(group, k == 1 ? name : fmt::format("{}{}", name, k));
        if (p == nullptr) break;
        out.insert(out.end(), p->numbers.begin(), p->numbers.end());
    }
    return out;
}

bool C3dParameters::hasGroup(const std::string& group) const {
    const auto it = m_byKey.lower_bound(group + ":");
    return it != m_byKey.end() && it->first.compare(0, group.size() + 1, group + ":") == 0;
}

}  // namespace prosodb::importers
