// importers/ssff_tracks.cpp: the settings JSON that lets an SSFF column become a track and return.
#include "importers/ssff_tracks.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "schema/error.h"

namespace prosodb::importers {

using json = nlohmann::json;
using schema::Error;
using schema::ErrorKind;

namespace {

// The "ssff" object of a track's settings, or null when it has none or settings are not JSON.
json ssffSettings(const schema::Track& track) {
    const json settings = json::parse(track.settings, nullptr, false);
    if (settings.is_object() && settings.contains("ssff") && settings["ssff"].is_object())
        return settings["ssff"];
    return nullptr;
}

}  // namespace

std::vector<schema::Track> tracksFromSsff(const SsffFile& file,
                                          const std::string& fileExtension,
                                          const std::vector<EmuSsffTrackDef>& definitions) {
    json variables = json::array();
    for (const SsffVariable& v : file.variables) {
        variables.push_back({{"name", v.name},
                             {"type", ssffTypeName(v.type)},
                             {"value", v.value},
                             {"columns_before", v.columnsBefore}});
    }
    std::vector<schema::Track> out;
    for (std::size_t i = 0; i < file.columns.size(); ++i) {
        const SsffColumn& c = file.columns[i];
        schema::Track t;
        t.name = fmt::format("{}.{}", fileExtension, c.name);
        for (const EmuSsffTrackDef& d : definitions) {
            if (d.fileExtension == fileExtension && d.columnName == c.name) t.name = d.name;
        }
        t.startTime = file.startTime;
        t.frameRate = file.recordFreq;
        t.columns = c.fields;
        t.valueType = ssffTypeName(c.type);
        t.algorithm = "ssff-import";
        const json settings = {{"ssff",
                                {{"file_extension", fileExtension},
                                 {"column", c.name},
                                 {"index", i},
                                 {"big_endian", file.bigEndian},
                                 {"variables", variables}}}};
        t.settings = settings.dump();
        t.values = c.values;
        out.push_back(std::move(t));
    }
    return out;
}

std::vector<schema::Track> readSsffTracks(const std::filesystem::path& file,
                                          const EmuSsffTrackDef& def,
                                          const std::vector<EmuSsffTrackDef>& definitions) {
    const SsffFile ssff = readSsff(file);
    if (!ssff.findColumn(def.columnName)) {
        throw Error(ErrorKind::kParse, file.string(),
                    fmt::format("has no column {} that track definition {} names", def.columnName,
                                def.name));
    }
    return tracksFromSsff(ssff, def.fileExtension, definitions);
}

SsffPlace ssffPlace(const schema::Track& track) {
    const json s = ssffSettings(track);
    if (s.is_object() && s.value("file_extension", json()).is_string() &&
        s.value("column", json()).is_string()) {
        return {s["file_extension"].get<std::string>(), s["column"].get<std::string>(),
                s.value("index", 0)};
    }
    return {track.name, track.name, 0};
}

SsffFile ssffFromTracks(const std::vector<const schema::Track*>& tracks) {
    if (tracks.empty())
        throw Error(ErrorKind::kInvalidArgument, "SSFF from tracks", "no tracks given");
    std::vector<const schema::Track*> sorted = tracks;
    std::stable_sort(sorted.begin(), sorted.end(),
                     [](auto* a, auto* b) { return ssffPlace(*a).index < ssffPlace(*b).index; });
    const schema::Track& first = *sorted.front();
    SsffFile file;
    file.recordFreq = first.frameRate;
    file.startTime = first.startTime;
    file.records = first.frames();
    const json s = ssffSettings(first);
    if (s.is_object()) {
        file.bigEndian = s.value("big_endian", false);
        for (const json& v : s.value("variables", json::array())) {
            const auto type = ssffTypeFromName(v.value("type", std::string()));
            if (!type || !v.value("name", json()).is_string()) continue;
            file.variables.push_back({v["name"].get<std::string>(), *type,
                                      v.value("value", std::string()),
                                      v.value("columns_before", 0)});
        }
    }
    for (const schema::Track* t : sorted) {
        if (t->frameRate != first.frameRate || t->startTime != first.startTime ||
            t->frames() != file.records) {
            throw Error(ErrorKind::kInvalidArgument, fmt::format("track {}", t->name),
                        fmt::format("differs from track {} in frame rate, start time or frame "
                                    "count, so they cannot share an SSFF file",
                                    first.name));
        }
        const auto type = ssffTypeFromName(t->valueType);
        file.columns.push_back(
            {ssffPlace(*t).column, type.value_or(SsffType::kDouble), t->columns, t->values});
    }
    return file;
}

}  // namespace prosodb::importers
