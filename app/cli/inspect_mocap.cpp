// app/cli/inspect_mocap.cpp: `prosodb inspect` for C3D and TRC motion-capture files.
#include <filesystem>

#include "app/cli/inspectors.h"
#include "app/pipeline/synth_mocap.h"
#include "importers/c3d_reader.h"
#include "importers/file_hash.h"
#include "importers/trc_file.h"

namespace prosodb::cli {

namespace {

using nlohmann::json;

// Missing samples of each marker that has any, by name.
json missingPerMarker(const std::vector<std::string>& names,
                      const std::vector<std::uint8_t>& valid,
                      std::int64_t frames) {
    json missing = json::object();
    const std::size_t m = names.size();
    for (std::size_t p = 0; p < m; ++p) {
        std::int64_t n = 0;
        for (std::int64_t f = 0; f < frames; ++f)
            n += valid[static_cast<std::size_t>(f) * m + p] == 0;
        if (n > 0) missing[names[p]] = n;
    }
    return missing;
}

json events(const std::vector<importers::C3dEvent>& list) {
    json out = json::array();
    for (const importers::C3dEvent& e : list) {
        json event = {{"label", e.label}, {"time", e.timeSeconds}};
        if (!e.context.empty()) event["context"] = e.context;
        out.push_back(event);
    }
    return out;
}

json inspectC3d(const std::filesystem::path& file) {
    const importers::C3dData d = importers::readC3d(file);
    json summary = {{"file", file.string()},
                    {"kind", "c3d"},
                    {"processor", importers::c3dProcessorName(d.processor)},
                    {"storage", d.floatStorage ? "float" : "integer"},
                    {"scale", d.scale},
                    {"rate", d.frameRate},
                    {"frames", d.frames},
                    {"first_frame", d.firstFrame},
                    {"duration", static_cast<double>(d.frames) / d.frameRate},
                    {"units", d.units},
                    {"markers", d.labels},
                    {"invalid_samples", d.invalidSamples()},
                    {"missing_per_marker", missingPerMarker(d.labels, d.valid, d.frames)},
                    {"header_events", events(d.headerEvents)},
                    {"events", events(d.events)},
                    {"analog_channels", d.analog.channels()}};
    if (d.analog.channels() > 0) {
        summary["analog_rate"] = d.analog.rate;
        summary["analog_samples_per_frame"] = d.analog.samplesPerFrame;
        summary["analog_labels"] = d.analog.labels;
    }
    summary["size"] = std::filesystem::file_size(file);
    summary["sha256"] = importers::sha256File(file);
    // A take made by prosodb synth-mocap says so in its point descriptions.
    if (auto note = pipeline::syntheticNote(d)) summary["synthetic"] = *note;
    return summary;
}

json inspectTrc(const std::filesystem::path& file) {
    const importers::TrcData d = importers::readTrc(file);
    std::size_t invalid = 0;
    for (std::uint8_t v : d.valid) invalid += v == 0;
    return {{"file", file.string()},
            {"kind", "trc"},
            {"rate", d.dataRate},
            {"camera_rate", d.cameraRate},
            {"frames", d.frames},
            {"first_frame", d.firstFrame},
            {"duration", static_cast<double>(d.frames) / d.dataRate},
            {"units", d.units},
            {"markers", d.markers},
            {"invalid_samples", invalid},
            {"missing_per_marker", missingPerMarker(d.markers, d.valid, d.frames)},
            {"size", std::filesystem::file_size(file)},
            {"sha256", importers::sha256File(file)}};
}

const InspectorRegistration kC3d{"c3d", 20, importers::looksLikeC3d, inspectC3d};
const InspectorRegistration kTrc{"trc", 21, importers::looksLikeTrc, inspectTrc};

}  // namespace

}  // namespace prosodb::cli
