// app/cli/inspect_annotations.cpp: `prosodb inspect` for SSFF tracks, TextGrids and emuDB files.
#include <fstream>

#include "app/cli/inspectors.h"
#include "importers/emudb.h"
#include "importers/ssff.h"
#include "importers/textgrid.h"

namespace prosodb::cli {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string firstBytes(const fs::path& path, std::size_t n) {
    std::ifstream in(path, std::ios::binary);
    std::string s(n, '\0');
    in.read(s.data(), static_cast<std::streamsize>(n));
    s.resize(static_cast<std::size_t>(in.gcount()));
    return s;
}

bool endsWith(const std::string& s, const std::string& suffix) {
    return s.size() >= suffix.size() &&
           s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

json inspectSsff(const fs::path& file) {
    const importers::SsffFile f = importers::readSsff(file);
    json columns = json::array();
    for (const auto& c : f.columns)
        columns.push_back(c.name + " " + importers::ssffTypeName(c.type) + " " +
                          std::to_string(c.fields));
    json out = {{"file", file.string()},
                {"kind", "ssff"},
                {"byte_order", f.bigEndian ? "big" : "little"},
                {"record_freq", f.recordFreq},
                {"start_time", f.startTime},
                {"records", f.records},
                {"columns", columns}};
    if (auto rate = f.originalFreq()) out["original_freq"] = *rate;
    return out;
}

json inspectTextGrid(const fs::path& file) {
    const importers::TextGrid g = importers::readTextGrid(file);
    json tiers = json::array();
    for (const auto& t : g.tiers) {
        tiers.push_back(t.name + (t.interval
                                      ? " (intervals " + std::to_string(t.intervals.size()) + ")"
                                      : " (points " + std::to_string(t.points.size()) + ")"));
    }
    return {{"file", file.string()},
            {"kind", "textgrid"},
            {"xmin", g.xmin},
            {"xmax", g.xmax},
            {"tiers", tiers}};
}

json inspectEmuDbConfig(const fs::path& file) {
    const importers::EmuDbConfig c = importers::readEmuDbConfig(file);
    json levels = json::array();
    for (const auto& l : c.hierarchy.levels)
        levels.push_back(l.name + " " + schema::levelTypeName(l.type));
    json links = json::array();
    for (const auto& l : c.hierarchy.links)
        links.push_back(l.superLevel + "->" + l.subLevel + " " + schema::linkTypeName(l.type));
    json tracks = json::array();
    for (const auto& t : c.ssffTracks)
        tracks.push_back(t.name + " (." + t.fileExtension + ":" + t.columnName + ")");
    return {{"file", file.string()}, {"kind", "emudb-config"}, {"name", c.name},  {"uuid", c.uuid},
            {"levels", levels},      {"links", links},         {"tracks", tracks}};
}

const InspectorRegistration kSsff{
    "ssff", 30, [](const fs::path& p) { return firstBytes(p, 17) == "SSFF -- (c) SHLRC"; },
    inspectSsff};
const InspectorRegistration kTextGrid{"textgrid", 31,
                                      [](const fs::path& p) {
                                          const std::string head = firstBytes(p, 64);
                                          return head.find("ooTextFile") != std::string::npos ||
                                                 endsWith(p.filename().string(), ".TextGrid");
                                      },
                                      inspectTextGrid};
const InspectorRegistration kEmuDbConfig{
    "emudb-config", 32,
    [](const fs::path& p) { return endsWith(p.filename().string(), "_DBconfig.json"); },
    inspectEmuDbConfig};

}  // namespace

}  // namespace prosodb::cli
