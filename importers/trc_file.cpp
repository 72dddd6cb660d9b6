// importers/trc_file.cpp: TRC text parsing and writing.
#include "importers/trc_file.h"

#include <charconv>
#include <cmath>
#include <fstream>
#include <map>

#include <fmt/format.h>

#include "schema/error.h"

namespace prosodb::importers {

namespace {

using schema::Error;
using schema::ErrorKind;

std::vector<std::string> splitTabs(const std::string& line) {
    std::vector<std::string> cells;
    std::size_t start = 0;
    while (true) {
        const std::size_t tab = line.find('\t', start);
        cells.push_back(
            line.substr(start, tab == std::string::npos ? std::string::npos : tab - start));
        if (tab == std::string::npos) break;
        start = tab + 1;
    }
    return cells;
}

std::string trim(const std::string& s) {
    const std::size_t a = s.find_first_not_of(" \r\n");
    if (a == std::string::npos) return "";
    const std::size_t b = s.find_last_not_of(" \r\n");
    return s.substr(a, b - a + 1);
}

class LineReader {
public:
    explicit LineReader(const std::filesystem::path& path)
        : m_in(path, std::ios::binary), m_file(path.string()) {
        if (!m_in) throw Error(ErrorKind::kIo, m_file, "cannot open the TRC file");
    }
    bool next(std::string& line) {
        if (!std::getline(m_in, line)) return false;
        if (!line.empty() && line.back() == '\r') line.pop_back();
        ++m_line;
        return true;
    }
    std::string where() const { return fmt::format("{}:{}", m_file, m_line); }
    std::string header(const char* what) {
        std::string line;
        if (!next(line))
            throw Error(ErrorKind::kParse, where(),
                        fmt::format("file ends before the {} line", what));
        return line;
    }

private:
    std::ifstream m_in;
    std::string m_file;
    std::size_t m_line = 0;
};

// Parses a number cell; false for an empty or NaN cell (an unseen marker).
bool trcNumber(const std::string& raw, double& value, const LineReader& in, std::size_t column) {
    const std::string cell = trim(raw);
    if (cell.empty()) return false;
    const char* begin = cell.data();
    if (*begin == '+') ++begin;
    const auto [end, ec] = std::from_chars(begin, cell.data() + cell.size(), value);
    if (ec != std::errc() || end != cell.data() + cell.size()) {
        throw Error(ErrorKind::kParse, in.where(),
                    fmt::format("column {}: '{}' is not a number", column + 1, cell));
    }
    return std::isfinite(value);
}

}  // namespace

TrcData readTrc(const std::filesystem::path& path) {
    LineReader in(path);
    TrcData d;
    const std::string first = in.header("PathFileType");
    if (first.rfind("PathFileType", 0) != 0)
        throw Error(ErrorKind::kParse, in.where(), "not a TRC file: no PathFileType");
    const std::vector<std::string> keys = splitTabs(in.header("DataRate keys"));
    const std::vector<std::string> values = splitTabs(in.header("DataRate values"));
    std::map<std::string, std::string> header;
    for (std::size_t i = 0; i < keys.size() && i < values.size(); ++i)
        header[trim(keys[i])] = trim(values[i]);
    const auto headerNumber = [&](const char* key, double fallback) {
        const auto it = header.find(key);
        double v = fallback;
        if (it != header.end() && !it->second.empty() && !trcNumber(it->second, v, in, 0))
            v = fallback;
        return v;
    };
    d.dataRate = headerNumber("DataRate", 0.0);
    if (!(d.dataRate > 0))
        throw Error(ErrorKind::kParse, in.where(),
                    fmt::format("DataRate {} Hz is not positive", d.dataRate));
    d.cameraRate = headerNumber("CameraRate", d.dataRate);
    if (header.count("Units") && !header["Units"].empty()) d.units = header["Units"];
    d.firstFrame = static_cast<std::int64_t>(headerNumber("OrigDataStartFrame", 1.0));
    const std::vector<std::string> names = splitTabs(in.header("Frame# and marker names"));
    if (names.size() < 2 || trim(names[0]) != "Frame#")
        throw Error(ErrorKind::kParse, in.where(), "the fourth line does not start with Frame#");
    for (std::size_t c = 2; c < names.size(); c += 3) {
        const std::string name = trim(names[c]);
        if (!name.empty()) d.markers.push_back(name);
    }
    // NumMarkers may name markers the name line leaves blank, but only as many as the X/Y/Z
    // line has columns for: a count from the file never sizes anything by itself.
    const std::size_t columns = splitTabs(in.header("X1 Y1 Z1")).size();
    const double declared =
        std::min(headerNumber("NumMarkers", 0.0), static_cast<double>(columns / 3));
    for (std::size_t m = d.markers.size(); static_cast<double>(m) < declared; ++m)
        d.markers.push_back(fmt::format("Marker{}", m + 1));
    const std::size_t markers = d.markers.size();
    std::string line;
    bool firstRow = true;
    while (in.next(line)) {
        if (trim(line).empty()) continue;
        const std::vector<std::string> cells = splitTabs(line);
        if (cells.size() > 2 + 3 * markers && !trim(cells.back()).empty()) {
            throw Error(ErrorKind::kParse, in.where(),
                        fmt::format("{} cells for {} markers", cells.size(), markers));
        }
        double frame = 0, time = 0;
        if (!trcNumber(cells[0], frame, in, 0))
            throw Error(ErrorKind::kParse, in.where(), "empty frame number");
        if (cells.size() < 2 || !trcNumber(cells[1], time, in, 1)) time = NAN;
        if (firstRow) d.firstFrame = static_cast<std::int64_t>(frame);
        firstRow = false;
        d.times.push_back(time);
        for (std::size_t m = 0; m < markers; ++m) {
            double xyz[3] = {0, 0, 0};
            bool seen = true;
            for (std::size_t k = 0; k < 3; ++k) {
                const std::size_t c = 2 + 3 * m + k;
                seen = (c < cells.size() && trcNumber(cells[c], xyz[k], in, c)) && seen;
            }
            d.valid.push_back(seen ? 1 : 0);
            for (double v : xyz) d.positions.push_back(seen ? static_cast<float>(v) : 0.0f);
        }
        ++d.frames;
    }
    return d;
}

void writeTrc(const std::filesystem::path& path, const TrcData& d) {
    const std::size_t m = d.markerCount();
    const auto frames = static_cast<std::size_t>(d.frames);
    if (d.frames < 0 || d.positions.size() != frames * m * 3 || d.valid.size() != frames * m ||
        !(d.times.empty() || d.times.size() == frames) || !(d.dataRate > 0)) {
        throw Error(ErrorKind::kInvalidArgument, path.string(),
                    "TRC data disagree with their frame and marker counts");
    }
    std::string out;
    out += fmt::format("PathFileType\t4\t(X/Y/Z)\t{}\n", path.filename().string());
    out +=
        "DataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\tOrigDataRate\tOrigDataStartFrame\tOrig"
        "NumFrames\n";
    const double camera = d.cameraRate > 0 ? d.cameraRate : d.dataRate;
    out += fmt::format("{}\t{}\t{}\t{}\t{}\t{}\t{}\t{}\n", d.dataRate, camera, frames, m, d.units,
                       d.dataRate, d.firstFrame, frames);
    out += "Frame#\tTime";
    for (const std::string& name : d.markers) out += fmt::format("\t{}\t\t", name);
    out += "\n\t";
    for (std::size_t i = 1; i <= m; ++i) out += fmt::format("\tX{0}\tY{0}\tZ{0}", i);
    out += "\n\n";
    for (std::size_t f = 0; f < frames; ++f) {
        const double t = d.times.empty() ? static_cast<double>(f) / d.dataRate : d.times[f];
        out += fmt::format("{}\t{}", d.firstFrame + static_cast<std::int64_t>(f), t);
        for (std::size_t i = 0; i < m; ++i) {
            if (!d.valid[f * m + i]) {
                out += "\t\t\t";
                continue;
            }
            const float* p = &d.positions[(f * m + i) * 3];
            out += fmt::format("\t{}\t{}\t{}", p[0], p[1], p[2]);
        }
        out += '\n';
    }
    std::ofstream file(path, std::ios::binary | std::ios::trunc);
    file << out;
    if (!file) throw Error(ErrorKind::kIo, path.string(), "cannot write the TRC file");
}

bool looksLikeTrc(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    char head[12] = {};
    if (!in.read(head, 12)) return false;
    return std::string(head, 12) == "PathFileType";
}

}  // namespace prosodb::importers
