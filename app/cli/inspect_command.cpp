// app/cli/inspect_command.cpp: `prosodb inspect FILE`, a summary of any file prosodb reads,
// and the audio inspector.
#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>
#include <vector>

#include <fmt/format.h>

#include "app/cli/commands.h"
#include "app/cli/inspectors.h"
#include "app/cli/output.h"
#include "importers/audio_file.h"
#include "importers/file_hash.h"
#include "schema/error.h"

namespace prosodb::cli {

namespace {

using nlohmann::json;

struct Inspector {
    std::string kind;
    int order;
    InspectorRegistration::Accepts accepts;
    InspectorRegistration::Inspect inspect;
};

std::vector<Inspector>& inspectors() {
    static std::vector<Inspector> all;
    return all;
}

json inspectAudio(const std::filesystem::path& file) {
    const schema::AudioData audio = importers::readAudio(file);
    const schema::AudioInfo& info = audio.info;
    std::vector<float> peak(static_cast<std::size_t>(info.channels), 0.0f);
    for (std::size_t i = 0; i < audio.samples.size(); ++i) {
        float& p = peak[i % peak.size()];
        p = std::max(p, std::abs(audio.samples[i]));
    }
    return {{"file", file.string()},
            {"kind", "audio"},
            {"format", info.format},
            {"sample_rate", info.sampleRate},
            {"channels", info.channels},
            {"samples", info.frames},
            {"duration", info.durationSeconds()},
            {"peak", peak},
            {"size", std::filesystem::file_size(file)},
            {"sha256", importers::sha256File(file)}};
}

const InspectorRegistration kAudio{"audio", 1000, [](const std::filesystem::path&) { return true; },
                                   inspectAudio};

std::string cellText(const json& value) {
    if (value.is_string()) return value.get<std::string>();
    if (value.is_boolean()) return value.get<bool>() ? "yes" : "no";
    if (value.is_number_integer()) return std::to_string(value.get<std::int64_t>());
    if (value.is_number()) return formatNumber(value.get<double>());
    if (value.is_null()) return "-";
    if (value.is_array() &&
        std::all_of(value.begin(), value.end(), [](const json& v) { return v.is_primitive(); })) {
        std::string text;
        for (const json& v : value) text += (text.empty() ? "" : " ") + cellText(v);
        return text;
    }
    return value.dump();
}

void addInspectCommand(CLI::App& app) {
    struct Options {
        std::string file;
        Format format = Format::kTable;
    };
    auto options = std::make_shared<Options>();
    CLI::App* command = app.add_subcommand("inspect", "Summarise a file prosodb can read");
    command->add_option("FILE", options->file, "File to inspect")->required();
    addFormatOption(*command, options->format);
    command->callback([options] {
        const json summary = inspectFile(options->file);
        if (options->format == Format::kJson) {
            printJson(std::cout, summary);
            return;
        }
        Table table({"field", "value"});
        for (const auto& [key, value] : summary.items()) table.add({key, cellText(value)});
        table.print(std::cout);
    });
}

const CommandRegistration kInspect{"", 40, addInspectCommand};

}  // namespace

InspectorRegistration::InspectorRegistration(std::string kind,
                                             int order,
                                             Accepts accepts,
                                             Inspect inspect) {
    inspectors().push_back({std::move(kind), order, std::move(accepts), std::move(inspect)});
}

json inspectFile(const std::filesystem::path& path) {
    std::vector<Inspector> ordered = inspectors();
    std::stable_sort(ordered.begin(), ordered.end(),
                     [](const Inspector& a, const Inspector& b) { return a.order < b.order; });
    std::error_code ec;
    if (!std::filesystem::exists(path, ec))
        throw schema::Error(schema::ErrorKind::kIo, path.string(), "no such file");
    for (const Inspector& inspector : ordered) {
        if (inspector.accepts(path)) return inspector.inspect(path);
    }
    throw schema::Error(schema::ErrorKind::kParse, path.string(), "not a format prosodb reads");
}

}  // namespace prosodb::cli
