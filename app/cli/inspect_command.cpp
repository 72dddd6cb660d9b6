// app/cli/inspect_command.cpp: `prosodb inspect FILE`, a summary of any file prosodb reads.
#include <iostream>
#include <memory>

#include <fmt/format.h>

#include "app/cli/commands.h"
#include "app/cli/output.h"
#include "importers/audio_file.h"
#include "importers/file_hash.h"

namespace prosodb::cli {

namespace {

using nlohmann::json;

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

}  // namespace

void addInspectCommand(CLI::App& app) {
    struct Options {
        std::string file;
        Format format = Format::kTable;
    };
    auto options = std::make_shared<Options>();
    CLI::App* command = app.add_subcommand(
        "inspect", "Summarise a file prosodb can read (today: audio through libsndfile)");
    command->add_option("FILE", options->file, "File to inspect")->required();
    addFormatOption(*command, options->format);
    command->callback([options] {
        const json summary = inspectAudio(options->file);
        if (options->format == Format::kJson) {
            printJson(std::cout, summary);
            return;
        }
        Table table({"field", "value"});
        for (const auto& [key, value] : summary.items()) {
            if (value.is_array()) {
                std::string text;
                for (const json& v : value) text += (text.empty() ? "" : " ") + formatNumber(v.get<double>(), 4);
                table.add({key, text});
            } else if (value.is_string()) {
                table.add({key, value.get<std::string>()});
            } else if (value.is_number_integer()) {
                table.add({key, std::to_string(value.get<std::int64_t>())});
            } else {
                table.add({key, formatNumber(value.get<double>())});
            }
        }
        table.print(std::cout);
    });
}

}  // namespace prosodb::cli
