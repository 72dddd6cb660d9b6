// importers/hlb_file.cpp: hlb blocks and link lines, with every id checked.
#include "importers/hlb_file.h"

#include <unordered_set>

#include <fmt/format.h>

#include "importers/internal/label_text.h"
#include "schema/error.h"

namespace prosodb::importers {

using schema::Error;
using schema::ErrorKind;

namespace {

constexpr std::string_view kHeader = "**EMU hierarchical labels**";

// Far above any real id, and low enough that id + 1 and id + item counts never overflow.
constexpr std::int64_t kMaxId = std::int64_t{1} << 53;

std::int64_t idField(std::string_view field, const std::string& here, const char* what) {
    std::int64_t id = 0;
    if (!parseInt64(field, id) || id < 0 || id > kMaxId) {
        throw Error(ErrorKind::kParse, here,
                    fmt::format("{} '{}' is not a whole number from 0 to {}", what, field, kMaxId));
    }
    return id;
}

bool isNumber(std::string_view field) {
    std::int64_t ignored = 0;
    return parseInt64(field, ignored);
}

}  // namespace

std::string HlbLevel::attributeOf(std::size_t k) const {
    if (k == 0) return name;
    std::size_t seen = 0;
    for (const std::string& h : header) {
        if (h == name) continue;
        if (++seen == k) return h;
    }
    return {};
}

const HlbLevel* HlbFile::findLevel(const std::string& name) const {
    for (const HlbLevel& level : levels) {
        if (level.name == name) return &level;
    }
    return nullptr;
}

HlbFile parseHlbFile(std::string_view text, const std::string& where) {
    const std::vector<std::string_view> lines = textLines(text);
    auto here = [&](std::size_t i) { return fmt::format("{}:{}", where, i + 1); };
    if (lines.empty() || trimmed(lines[0]) != kHeader) {
        throw Error(ErrorKind::kParse, here(0),
                    fmt::format("no \"{}\" header: not an EMU hlb file", kHeader));
    }
    if (lines.size() < 2)
        throw Error(ErrorKind::kParse, here(1), "truncated: no largest-id line after the header");
    HlbFile file;
    file.maxId = idField(trimmed(lines[1]), here(1), "largest id");
    std::unordered_set<std::int64_t> ids;
    HlbLevel* current = nullptr;
    for (std::size_t i = 2; i < lines.size(); ++i) {
        const std::vector<std::string_view> f = whitespaceFields(lines[i]);
        if (f.empty()) {
            current = nullptr;
            continue;
        }
        if (!isNumber(f[0])) {
            const std::string name(f[0]);
            if (file.findLevel(name))
                throw Error(ErrorKind::kParse, here(i),
                            fmt::format("level {} has a second block", name));
            HlbLevel level;
            level.name = name;
            level.lineNumber = static_cast<int>(i + 1);
            for (std::size_t k = 1; k < f.size(); ++k) level.header.emplace_back(f[k]);
            file.levels.push_back(std::move(level));
            current = &file.levels.back();
            continue;
        }
        if (current) {
            HlbItem item;
            item.id = idField(f[0], here(i), "item id");
            item.lineNumber = static_cast<int>(i + 1);
            if (!ids.insert(item.id).second)
                throw Error(ErrorKind::kParse, here(i),
                            fmt::format("item id {} is used twice", item.id));
            for (std::size_t k = 1; k < f.size(); ++k) item.labels.emplace_back(f[k]);
            current->items.push_back(std::move(item));
            continue;
        }
        HlbLinkLine link;
        link.from = idField(f[0], here(i), "link source id");
        link.lineNumber = static_cast<int>(i + 1);
        for (std::size_t k = 1; k < f.size(); ++k)
            link.to.push_back(idField(f[k], here(i), "link target id"));
        file.links.push_back(std::move(link));
    }
    for (const HlbLinkLine& link : file.links) {
        // EMU writes a trailing "0" line even when no item has id 0; a line without targets says
        // nothing.
        if (link.to.empty()) continue;
        const std::string at = fmt::format("{}:{}", where, link.lineNumber);
        if (!ids.count(link.from))
            throw Error(ErrorKind::kParse, at,
                        fmt::format("link from id {}, which no item has", link.from));
        for (std::int64_t to : link.to) {
            if (!ids.count(to))
                throw Error(ErrorKind::kParse, at,
                            fmt::format("link from {} to id {}, which no item has", link.from, to));
        }
    }
    return file;
}

HlbFile readHlbFile(const std::filesystem::path& path) {
    return parseHlbFile(readBoundedText(path, kMaxHlbFileBytes), path.string());
}

}  // namespace prosodb::importers
