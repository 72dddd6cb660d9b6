// app/cli/formants_command.cpp: `prosodb formants FILE`, Praat's "To Formant (burg)..." of one
// audio file outside a corpus, one row per frame at Praat's frame times.
#include <cmath>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>

#include <fmt/format.h>

#include "app/cli/commands.h"
#include "app/cli/delimited_output.h"
#include "app/cli/dsp_options.h"
#include "app/cli/output.h"
#include "app/pipeline/analyse.h"

namespace prosodb::cli {

namespace {

enum class FormantsFormat { kTable, kCsv, kTsv, kJson };

std::vector<std::string> formantsHeader(int columns) {
    std::vector<std::string> header{"time"};
    for (int k = 1; k <= columns; ++k) {
        header.push_back(fmt::format("F{}", k));
        header.push_back(fmt::format("B{}", k));
    }
    return header;
}

// Times to nine decimals (Praat's 16 kHz half-sample times need them); Hz to six in data, one
// in the table; a formant the frame does not have is an empty cell.
std::vector<std::string> formantsRow(const dsp::FormantTrack& t, std::int64_t f, bool table) {
    const int timeDigits = table ? 6 : 9, hzDigits = table ? 1 : 6;
    std::vector<std::string> row{fmt::format("{:.{}f}", t.time(f), timeDigits)};
    for (int k = 0; k < t.maxFormants; ++k) {
        const bool has = k < t.count(f);
        row.push_back(has ? fmt::format("{:.{}f}", t.frequency(f, k), hzDigits) : "");
        row.push_back(has ? fmt::format("{:.{}f}", t.bandwidth(f, k), hzDigits) : "");
    }
    return row;
}

void printFormants(const std::string& file,
                   const dsp::FormantTrack& t,
                   const dsp::FormantSettings& settings,
                   FormantsFormat format) {
    const std::vector<std::string> header = formantsHeader(t.maxFormants);
    if (format == FormantsFormat::kJson) {
        using Json = nlohmann::ordered_json;
        Json out{{"file", file},
                 {"algorithm", "praat-burg"},
                 {"settings", Json::parse(settings.toJson())},
                 {"first_time", t.firstTime},
                 {"time_step", t.timeStep}};
        Json times = Json::array();
        for (std::int64_t f = 0; f < t.frames(); ++f) times.push_back(t.time(f));
        out["time"] = times;
        for (int k = 0; k < t.maxFormants; ++k)
            for (const bool bandwidth : {false, true}) {
                Json column = Json::array();
                for (std::int64_t f = 0; f < t.frames(); ++f) {
                    if (k >= t.count(f))
                        column.push_back(nullptr);
                    else
                        column.push_back(bandwidth ? t.bandwidth(f, k) : t.frequency(f, k));
                }
                out[fmt::format("{}{}", bandwidth ? 'B' : 'F', k + 1)] = column;
            }
        std::cout << out.dump(2) << "\n";
        return;
    }
    if (format == FormantsFormat::kTable) {
        Table table(header, std::vector<bool>(header.size(), true));
        for (std::int64_t f = 0; f < t.frames(); ++f) table.add(formantsRow(t, f, true));
        table.print(std::cout);
        return;
    }
    const Delimited kind = format == FormantsFormat::kCsv ? Delimited::kCsv : Delimited::kTsv;
    std::ostringstream text;
    writeDelimitedLine(text, header, kind);
    for (std::int64_t f = 0; f < t.frames(); ++f)
        writeDelimitedLine(text, formantsRow(t, f, false), kind);
    std::cout << text.str();
}

void addFormantsCommand(CLI::App& app) {
    struct Options {
        std::string file;
        FormantOptions formants;
        int jobs = 1;
        FormantsFormat format = FormantsFormat::kTable;
    };
    auto o = std::make_shared<Options>();
    CLI::App* command = app.add_subcommand(
        "formants",
        "Print the formants of an audio file as Praat's To Formant (burg) computes them: time, "
        "F1, B1, ... in Hz, empty where a frame has no such formant");
    command->add_option("FILE", o->file, "Audio file")->required();
    addFormantOptions(*command, o->formants, "");
    command->add_option("--jobs", o->jobs, "Threads, each taking a stretch of the file")
        ->default_str("1")
        ->check(CLI::PositiveNumber);
    const std::map<std::string, FormantsFormat> names{{"table", FormantsFormat::kTable},
                                                      {"csv", FormantsFormat::kCsv},
                                                      {"tsv", FormantsFormat::kTsv},
                                                      {"json", FormantsFormat::kJson}};
    command->add_option("--format", o->format, "Output format: table, csv, tsv or json")
        ->transform(CLI::CheckedTransformer(names, CLI::ignore_case))
        ->default_str("table");
    command->callback([o] {
        const dsp::FormantSettings settings = o->formants.settings();
        const dsp::Sound sound = pipeline::loadSound(o->file);
        printFormants(o->file, dsp::analyseFormants(sound, settings, o->jobs), settings, o->format);
    });
}

const CommandRegistration kFormants{"", 62, addFormantsCommand};

}  // namespace

}  // namespace prosodb::cli
