// app/cli/inspect_legacy.cpp: `prosodb inspect` for ESPS/xlabel label files and EMU legacy .hlb and
// .tpl files.
#include <fstream>

#include "app/cli/inspectors.h"
#include "importers/hlb_file.h"
#include "importers/lab_file.h"
#include "importers/legacy_template.h"

namespace prosodb::cli {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string leadingBytes(const fs::path& path, std::size_t n) {
    std::ifstream in(path, std::ios::binary);
    std::string s(n, '\0');
    in.read(s.data(), static_cast<std::streamsize>(n));
    s.resize(static_cast<std::size_t>(in.gcount()));
    return s;
}

json inspectLab(const fs::path& file) {
    const importers::LabFile lab = importers::readLabFile(file);
    json header = json::object();
    for (const auto& [key, value] : lab.header) header[key] = value;
    json out = {{"file", file.string()},
                {"kind", "xlabel"},
                {"header", header},
                {"marks", lab.lines.size()}};
    if (!lab.lines.empty()) {
        out["first_time"] = lab.lines.front().time;
        out["last_time"] = lab.lines.back().time;
        json labels = json::array();
        for (std::size_t i = 0; i < lab.lines.size() && i < 10; ++i)
            labels.push_back(lab.lines[i].label);
        out["first_labels"] = labels;
    }
    return out;
}

json inspectHlb(const fs::path& file) {
    const importers::HlbFile hlb = importers::readHlbFile(file);
    json levels = json::array();
    for (const auto& level : hlb.levels) {
        std::string header;
        for (const std::string& h : level.header) header += (header.empty() ? "" : " ") + h;
        levels.push_back(level.name + " (" + header + "): " + std::to_string(level.items.size()) +
                         " items");
    }
    std::size_t links = 0;
    for (const auto& line : hlb.links) links += line.to.size();
    return {{"file", file.string()},
            {"kind", "emu-hlb"},
            {"max_id", hlb.maxId},
            {"levels", levels},
            {"link_pairs", links}};
}

json inspectTemplate(const fs::path& file) {
    const importers::LegacyTemplate tpl = importers::readLegacyTemplate(file);
    json levels = json::array();
    for (const auto& l : tpl.hierarchy.levels) {
        std::string attributes;
        for (std::size_t i = 1; i < l.attributes.size(); ++i)
            attributes += (i > 1 ? ", " : "") + l.attributes[i].name;
        levels.push_back(l.name + " " + schema::levelTypeName(l.type) +
                         (attributes.empty() ? "" : " (" + attributes + ")"));
    }
    json links = json::array();
    for (const auto& l : tpl.hierarchy.links)
        links.push_back(l.superLevel + "->" + l.subLevel + " " + schema::linkTypeName(l.type));
    json labfiles = json::array();
    for (const auto& l : tpl.labFiles)
        labfiles.push_back(l.level + " ." + l.extension + " (time factor " +
                           std::to_string(l.timeFactor) + ")");
    json tracks = json::array();
    for (const auto& t : tpl.tracks) tracks.push_back(t.name + " ." + t.extension);
    json paths = json::object();
    for (const auto& [key, folder] : tpl.paths) paths[key] = folder;
    return {{"file", file.string()},
            {"kind", "emu-template"},
            {"name", tpl.name},
            {"levels", levels},
            {"links", links},
            {"labfiles", labfiles},
            {"tracks", tracks},
            {"paths", paths},
            {"media_extension", tpl.mediaExtension()}};
}

bool hasExtension(const fs::path& p, const char* ext) {
    return p.extension() == ext;
}

const InspectorRegistration kHlb{"emu-hlb", 33,
                                 [](const fs::path& p) {
                                     return leadingBytes(p, 28) == "**EMU hierarchical labels**" ||
                                            hasExtension(p, ".hlb");
                                 },
                                 inspectHlb};
const InspectorRegistration kTemplate{
    "emu-template", 34, [](const fs::path& p) { return hasExtension(p, ".tpl"); }, inspectTemplate};
const InspectorRegistration kLab{"xlabel", 35,
                                 [](const fs::path& p) {
                                     return hasExtension(p, ".lab") || hasExtension(p, ".tone") ||
                                            leadingBytes(p, 7) == "signal ";
                                 },
                                 inspectLab};

}  // namespace

}  // namespace prosodb::cli
