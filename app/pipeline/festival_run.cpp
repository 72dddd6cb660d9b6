// app/pipeline/festival_run.cpp: the script written, Festival run, its dump read back.
#include "app/pipeline/festival_run.h"

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <system_error>

#include <fmt/format.h>
#include <unistd.h>

#include "app/platform/subprocess.h"
#include "schema/error.h"

namespace prosodb::pipeline {

namespace fs = std::filesystem;
using schema::Error;
using schema::ErrorKind;

namespace {

std::string festivalDumpText(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) throw Error(ErrorKind::kIo, file.string(), "cannot be opened for reading");
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

}  // namespace

std::optional<fs::path> findFestival() {
    if (const char* env = std::getenv("PROSODB_FESTIVAL"); env && *env) {
        if (::access(env, X_OK) == 0) return fs::path(env);
        return std::nullopt;
    }
    const char* path = std::getenv("PATH");
    std::istringstream dirs(path ? path : "/usr/bin:/bin");
    std::string dir;
    while (std::getline(dirs, dir, ':')) {
        const fs::path candidate = fs::path(dir.empty() ? "." : dir) / "festival";
        if (::access(candidate.c_str(), X_OK) == 0) return candidate;
    }
    return std::nullopt;
}

fs::path requireFestival(const fs::path& configured) {
    if (!configured.empty()) return configured;
    const auto found = findFestival();
    if (!found)
        throw Error(ErrorKind::kNotFound, "festival",
                    "is not installed or not on PATH (apt install festival festlex-cmu)");
    return *found;
}

void requireThesisLevels(const schema::HierarchyDef& def, const std::string& command) {
    for (const char* name : {"Utterance", "Phrase", "Word", "Syllable", "Phoneme", "Phonetic"}) {
        const schema::LevelDef* level = def.findLevel(name);
        if (!level)
            throw Error(
                ErrorKind::kInvalidArgument, command,
                fmt::format("the corpus has no level {} (Festival fills the thesis hierarchy)",
                            name));
        const bool segment = level->type == schema::LevelType::kSegment;
        if (segment != (std::string(name) == "Phonetic")) {
            throw Error(
                ErrorKind::kInvalidArgument, command,
                fmt::format("level {} is {}, not the thesis hierarchy's {}", name,
                            schema::levelTypeName(level->type), segment ? "ITEM" : "SEGMENT"));
        }
    }
}

void keepKnownAttributes(schema::Annotation& a, const schema::HierarchyDef& def) {
    for (schema::Item& item : a.items) {
        const schema::LevelDef* level = def.findLevel(item.level);
        std::vector<schema::Label> kept;
        for (schema::Label& l : item.labels) {
            for (const schema::AttributeDef& attribute : level->attributes) {
                if (attribute.name == l.attribute) {
                    kept.push_back(std::move(l));
                    break;
                }
            }
        }
        item.labels = std::move(kept);
    }
}

FestivalRun runFestival(const fs::path& festival,
                        const std::vector<std::string>& texts,
                        const importers::FestivalControls& controls,
                        const fs::path& dir) {
    FestivalRun run;
    std::vector<importers::FestivalLine> lines;
    for (std::size_t i = 0; i < texts.size(); ++i) {
        run.waves.push_back(dir / fmt::format("{}.wav", i + 1));
        lines.push_back({texts[i], run.waves.back()});
    }
    const fs::path script = dir / "synthesise.scm", dump = dir / "structure.txt",
                   log = dir / "festival.log";
    {
        std::ofstream out(script, std::ios::binary);
        out << importers::festivalScript(lines, dump, controls);
        if (!out) throw Error(ErrorKind::kIo, script.string(), "cannot write Festival's script");
    }
    platform::runProgram(festival, {"--batch", script.string()}, log);
    std::error_code ec;
    if (!fs::exists(dump, ec))
        throw Error(ErrorKind::kIo, festival.string(),
                    "wrote no structure: " + platform::logTail(log, 600));
    try {
        run.utterances = importers::parseFestivalDump(festivalDumpText(dump), "festival output");
    } catch (const Error& e) {
        if (e.kind() == ErrorKind::kUnsupported) throw;
        throw Error(e.kind(), e.where(),
                    e.message() + "; festival said: " + platform::logTail(log, 400));
    }
    if (run.utterances.size() != texts.size()) {
        throw Error(ErrorKind::kIo, festival.string(),
                    fmt::format("timed {} of {} lines: {}", run.utterances.size(), texts.size(),
                                platform::logTail(log, 400)));
    }
    return run;
}

}  // namespace prosodb::pipeline
