// tests/support/praat.cpp: praat as a subprocess, for parity tests and benchmarks.
#include "tests/support/praat.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

#include <sndfile.h>
#include <unistd.h>

namespace prosodb::testing {

std::optional<std::filesystem::path> findPraat() {
    std::vector<std::filesystem::path> candidates;
    if (const char* env = std::getenv("PROSODB_PRAAT"); env && *env) candidates.emplace_back(env);
    candidates.emplace_back("/usr/bin/praat");
    for (const auto& c : candidates)
        if (::access(c.c_str(), X_OK) == 0) return c;
    return std::nullopt;
}

std::string praatQuoted(const std::filesystem::path& path) {
    std::string out = "\"";
    for (char ch : path.string()) {
        if (ch == '"') out += '"';
        out += ch;
    }
    return out + "\"";
}

std::vector<std::vector<double>> runPraatTable(const std::filesystem::path& praat,
                                               const std::string& scriptBody,
                                               const std::filesystem::path& workDir) {
    const auto script = workDir / "run.praat";
    const auto out = workDir / "out.csv";
    const auto err = workDir / "err.txt";
    std::filesystem::remove(out);
    {
        std::ofstream s(script);
        s << "out$ = " << praatQuoted(out) << "\n" << scriptBody << "\n";
    }
    const std::string command = "'" + praat.string() + "' --run '" + script.string() +
                                "' > /dev/null 2> '" + err.string() + "'";
    if (std::system(command.c_str()) != 0) {
        std::ifstream e(err);
        std::stringstream text;
        text << e.rdbuf();
        throw std::runtime_error("praat failed: " + text.str());
    }
    std::vector<std::vector<double>> rows;
    std::ifstream in(out);
    std::string line;
    while (std::getline(in, line)) {
        std::vector<double> row;
        std::stringstream cells(line);
        std::string cell;
        while (std::getline(cells, cell, ','))
            row.push_back(cell.find("undefined") != std::string::npos
                              ? std::numeric_limits<double>::quiet_NaN()
                              : std::stod(cell));
        rows.push_back(std::move(row));
    }
    return rows;
}

WavData readWav(const std::filesystem::path& path) {
    SF_INFO info{};
    SNDFILE* file = sf_open(path.c_str(), SFM_READ, &info);
    if (!file) throw std::runtime_error("cannot read " + path.string());
    WavData data;
    data.channels = info.channels;
    data.rate = info.samplerate;
    data.samples.resize(static_cast<std::size_t>(info.frames) *
                        static_cast<std::size_t>(info.channels));
    sf_readf_float(file, data.samples.data(), info.frames);
    sf_close(file);
    return data;
}

PraatSound readPraatShortTextSound(const std::filesystem::path& path) {
    std::ifstream in(path);
    std::string line;
    std::getline(in, line);
    if (line.find("ooTextFile") == std::string::npos)
        throw std::runtime_error(path.string() + " is not a Praat text file");
    std::getline(in, line);
    if (line.find("\"Sound") == std::string::npos)
        throw std::runtime_error(path.string() + " does not hold a Sound");
    PraatSound sound;
    double ymin = 0, ymax = 0, ny = 0, dy = 0, y1 = 0;
    if (!(in >> sound.xmin >> sound.xmax >> sound.nx >> sound.dx >> sound.x1 >> ymin >> ymax >>
          ny >> dy >> y1))
        throw std::runtime_error(path.string() + ": no Sound header");
    sound.channels = static_cast<int>(ny);
    sound.samples.resize(static_cast<std::size_t>(sound.nx) * static_cast<std::size_t>(ny));
    for (double& v : sound.samples)
        if (!(in >> v)) throw std::runtime_error(path.string() + ": fewer samples than stated");
    return sound;
}

}  // namespace prosodb::testing
