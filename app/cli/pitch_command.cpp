// app/cli/pitch_command.cpp: `prosodb pitch FILE` and `prosodb intensity FILE`, Praat's analyses
// of one audio file outside a corpus, printed at Praat's frame times.
#include <iostream>
#include <memory>

#include <fmt/format.h>

#include "app/cli/commands.h"
#include "app/cli/dsp_options.h"
#include "app/cli/output.h"
#include "app/pipeline/analyse.h"

namespace prosodb::cli {

namespace {

// Times to the microsecond would round Praat's 16 kHz half-sample times; nine decimals keep them.
void printTrack(const std::string& file,
                const schema::Track& track,
                const std::string& column,
                TrackFormat format) {
    const auto frames = static_cast<std::size_t>(track.frames());
    const double step = 1.0 / track.frameRate;
    if (format == TrackFormat::kJson) {
        nlohmann::json times = nlohmann::json::array(), values = nlohmann::json::array();
        for (std::size_t i = 0; i < frames; ++i) {
            times.push_back(track.startTime + static_cast<double>(i) * step);
            values.push_back(track.values[i]);
        }
        printJson(std::cout, {{"file", file},
                              {"algorithm", track.algorithm},
                              {"settings", nlohmann::json::parse(track.settings)},
                              {"unit", track.unit},
                              {"first_time", track.startTime},
                              {"time_step", step},
                              {"time", times},
                              {column, values}});
        return;
    }
    std::string out = "time," + column + "\n";
    for (std::size_t i = 0; i < frames; ++i)
        out += fmt::format("{:.9f},{:.6f}\n", track.startTime + static_cast<double>(i) * step,
                           track.values[i]);
    std::cout << out;
}

void addPitchCommand(CLI::App& app) {
    struct Options {
        std::string file;
        PitchOptions pitch;
        int jobs = 1;
        TrackFormat format = TrackFormat::kCsv;
    };
    auto o = std::make_shared<Options>();
    CLI::App* command = app.add_subcommand(
        "pitch",
        "Print F0 of an audio file as Praat's To Pitch computes it: time,f0 (0 = unvoiced)");
    command->add_option("FILE", o->file, "Audio file")->required();
    addPitchOptions(*command, o->pitch);
    command->add_option("--jobs", o->jobs, "Threads, each taking a stretch of the file")
        ->default_str("1")
        ->check(CLI::PositiveNumber);
    addTrackFormatOption(*command, o->format);
    command->callback([o] {
        const dsp::PitchSettings settings = o->pitch.settings();
        const dsp::Sound sound = pipeline::loadSound(o->file);
        printTrack(o->file,
                   pipeline::f0Track(dsp::analysePitch(sound, settings, o->jobs), settings), "f0",
                   o->format);
    });
}

void addIntensityCommand(CLI::App& app) {
    struct Options {
        std::string file;
        IntensityOptions intensity;
        TrackFormat format = TrackFormat::kCsv;
    };
    auto o = std::make_shared<Options>();
    CLI::App* command = app.add_subcommand("intensity",
                                           "Print the intensity of an audio file (dB) as Praat's "
                                           "To Intensity computes it: time,intensity");
    command->add_option("FILE", o->file, "Audio file")->required();
    addIntensityOptions(*command, o->intensity, "");
    addTrackFormatOption(*command, o->format);
    command->callback([o] {
        const dsp::IntensitySettings settings = o->intensity.settings();
        const dsp::Sound sound = pipeline::loadSound(o->file);
        printTrack(o->file,
                   pipeline::intensityTrack(dsp::analyseIntensity(sound, settings), settings),
                   "intensity", o->format);
    });
}

const CommandRegistration kPitch{"", 60, addPitchCommand};
const CommandRegistration kIntensity{"", 61, addIntensityCommand};

}  // namespace

}  // namespace prosodb::cli
