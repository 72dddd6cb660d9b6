// importers/c3d_reader.cpp: the C3D header, parameters and data section into C3dData.
#include "importers/c3d_reader.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <string>

#include <fmt/format.h>

#include "importers/file_hash.h"
#include "importers/internal/c3d_codec.h"
#include "importers/internal/c3d_parameters.h"
#include "schema/error.h"

namespace prosodb::importers {

namespace {

using schema::Error;
using schema::ErrorKind;

constexpr std::size_t kBlock = 512;

// A float's shortest decimal form as a double, so that 0.38f reads as 0.38, not 0.3799999952.
double shortestDecimal(float v) {
    const std::string text = fmt::format("{}", v);
    return std::strtod(text.c_str(), nullptr);  // Not stod: it throws on denormals.
}

std::string c3dPlace(const C3dBytes& bytes, std::size_t offset) {
    return fmt::format("{}: byte {}", bytes.file(), offset);
}

std::vector<C3dEvent> headerEvents(const C3dBytes& bytes) {
    std::vector<C3dEvent> events;
    const int count = bytes.i16(300, "header event count");
    if (count <= 0) return events;
    if (count > 18)
        throw Error(ErrorKind::kParse, c3dPlace(bytes, 300),
                    fmt::format("{} header events; at most 18 fit", count));
    for (int i = 0; i < count; ++i) {
        C3dEvent e;
        e.timeSeconds =
            shortestDecimal(bytes.f32(304 + 4 * static_cast<std::size_t>(i), "header event time"));
        std::string label =
            bytes.text(396 + 4 * static_cast<std::size_t>(i), 4, "header event label");
        while (!label.empty() && (label.back() == ' ' || label.back() == '\0')) label.pop_back();
        e.label = label;
        events.push_back(e);
    }
    return events;
}

std::vector<C3dEvent> groupEvents(const C3dParameters& params, const std::string& file) {
    std::vector<C3dEvent> events;
    const auto used = params.count("EVENT", "USED");
    if (!used || *used <= 0) return events;
    const auto labels = params.strings("EVENT", "LABELS");
    const auto contexts = params.strings("EVENT", "CONTEXTS");
    const auto times = params.numbers("EVENT", "TIMES");
    const auto n = static_cast<std::size_t>(*used);
    if (times.size() < 2 * n) {
        throw Error(ErrorKind::kParse, file,
                    fmt::format("EVENT:USED is {} but EVENT:TIMES holds {} values, not {}", n,
                                times.size(), 2 * n));
    }
    for (std::size_t i = 0; i < n; ++i) {
        C3dEvent e;
        e.label = i < labels.size() ? labels[i] : "";
        e.context = i < contexts.size() ? contexts[i] : "";
        e.timeSeconds = times[2 * i] * 60.0 + shortestDecimal(static_cast<float>(times[2 * i + 1]));
        events.push_back(e);
    }
    return events;
}

// TRIAL:ACTUAL_START_FIELD and END_FIELD hold a 32-bit frame number as two 16-bit words.
std::optional<std::int64_t> trialField(const C3dParameters& params, const char* name) {
    const C3dParameter* p = params.find("TRIAL", name);
    if (p == nullptr || p->numbers.size() < 2 || p->type != 2) return std::nullopt;
    const auto word = [](double v) { return static_cast<std::int64_t>(v < 0 ? v + 65536 : v); };
    return word(p->numbers[0]) + 65536 * word(p->numbers[1]);
}

void readAnalogSetup(const C3dParameters& params, std::size_t channels, C3dData& data) {
    C3dAnalog& a = data.analog;
    a.labels = params.strings("ANALOG", "LABELS");
    a.labels.resize(channels);
    for (std::size_t c = 0; c < channels; ++c) {
        if (a.labels[c].empty()) a.labels[c] = fmt::format("Analog{}", c + 1);
    }
    a.units = params.strings("ANALOG", "UNITS");
    a.units.resize(channels);
    const auto formats = params.strings("ANALOG", "FORMAT");
    a.unsignedFormat = !formats.empty() && formats.front() == "UNSIGNED";
    const auto scales = params.numbers("ANALOG", "SCALE");
    const auto offsets = params.numbers("ANALOG", "OFFSET");
    a.scale.assign(channels, 1.0f);
    a.offset.assign(channels, 0.0f);
    for (std::size_t c = 0; c < channels; ++c) {
        if (c < scales.size()) a.scale[c] = static_cast<float>(scales[c]);
        if (c < offsets.size()) {
            double o = offsets[c];
            if (a.unsignedFormat && o < 0) o += 65536.0;
            a.offset[c] = static_cast<float>(o);
        }
    }
    a.genScale = static_cast<float>(params.number("ANALOG", "GEN_SCALE").value_or(1.0));
}

void readDataSection(const C3dBytes& bytes,
                     std::size_t start,
                     std::int64_t declared,
                     std::size_t points,
                     std::size_t analogPerFrame,
                     const C3dReadOptions& options,
                     C3dData& data) {
    const std::size_t word = data.floatStorage ? 4 : 2;
    const std::size_t frameBytes = (points * 4 + analogPerFrame) * word;
    if (start > bytes.size()) {
        throw Error(
            ErrorKind::kParse, c3dPlace(bytes, start),
            fmt::format("data section starts past the end of the file ({} bytes)", bytes.size()));
    }
    std::int64_t frames = declared;
    if (frameBytes > 0) {
        const auto available = static_cast<std::int64_t>((bytes.size() - start) / frameBytes);
        if (available < declared) {
            if (!options.acceptTruncated) {
                throw Error(
                    ErrorKind::kParse,
                    c3dPlace(bytes, start + static_cast<std::size_t>(available) * frameBytes),
                    fmt::format(
                        "data section is truncated: frame {} of {} ends past the end of the file",
                        available + 1, declared));
            }
            frames = available;
        }
    } else if (declared > 0) {
        frames = 0;  // Nothing to read per frame: keep no phantom frames.
    }
    data.frames = frames;
    const auto nf = static_cast<std::size_t>(frames);
    data.positions.assign(nf * points * 3, 0.0f);
    data.valid.assign(nf * points, 0);
    data.residuals.assign(nf * points, -1.0f);
    data.cameraMasks.assign(nf * points, 0);
    data.analog.raw.assign(nf * analogPerFrame, 0.0f);
    const float step = data.scale;
    for (std::size_t f = 0; f < nf; ++f) {
        std::size_t pos = start + f * frameBytes;
        for (std::size_t p = 0; p < points; ++p, pos += 4 * word) {
            const std::size_t i = f * points + p;
            float xyz[3];
            int fourth = 0;
            if (data.floatStorage) {
                for (int k = 0; k < 3; ++k)
                    xyz[k] = bytes.f32At(pos + 4 * static_cast<std::size_t>(k));
                const float w = bytes.f32At(pos + 12);
                fourth =
                    std::isfinite(w) && w > -32768.0f && w < 32768.0f ? static_cast<int>(w) : -1;
                if (w < 0) fourth = -1;
            } else {
                for (int k = 0; k < 3; ++k)
                    xyz[k] = static_cast<std::int16_t>(
                                 bytes.u16At(pos + 2 * static_cast<std::size_t>(k))) *
                             step;
                fourth = static_cast<std::int16_t>(bytes.u16At(pos + 6));
            }
            if (fourth < 0 || !std::isfinite(xyz[0]) || !std::isfinite(xyz[1]) ||
                !std::isfinite(xyz[2]))
                continue;
            data.valid[i] = 1;
            std::copy(xyz, xyz + 3, data.positions.begin() + static_cast<std::ptrdiff_t>(3 * i));
            data.residuals[i] = static_cast<float>(fourth & 0xff) * step;
            data.cameraMasks[i] = static_cast<std::uint8_t>((fourth >> 8) & 0x7f);
        }
        for (std::size_t s = 0; s < analogPerFrame; ++s, pos += word) {
            float v = 0.0f;
            if (data.floatStorage)
                v = bytes.f32At(pos);
            else if (data.analog.unsignedFormat)
                v = bytes.u16At(pos);
            else
                v = static_cast<std::int16_t>(bytes.u16At(pos));
            data.analog.raw[f * analogPerFrame + s] = v;
        }
    }
}

}  // namespace

std::size_t C3dData::invalidSamples() const {
    return static_cast<std::size_t>(std::count(valid.begin(), valid.end(), std::uint8_t{0}));
}

C3dData readC3dBytes(std::span<const std::uint8_t> span,
                     const std::string& name,
                     const C3dReadOptions& options) {
    C3dBytes bytes(span, name);
    bytes.require(0, kBlock, "header block");
    if (bytes.u8(1, "header key") != 0x50) {
        throw Error(ErrorKind::kParse, c3dPlace(bytes, 1),
                    fmt::format("not a C3D file: header key is 0x{:02x}, not 0x50",
                                bytes.u8(1, "header key")));
    }
    const std::size_t paramBlock = bytes.u8(0, "parameter block");
    if (paramBlock < 2)
        throw Error(ErrorKind::kParse, c3dPlace(bytes, 0),
                    fmt::format("parameter block {} is not ≥ 2", paramBlock));
    const std::size_t paramStart = (paramBlock - 1) * kBlock;
    bytes.require(paramStart, 4, "parameter section header");
    const int processor = bytes.u8(paramStart + 3, "processor type");
    if (processor < 84 || processor > 86) {
        throw Error(
            ErrorKind::kParse, c3dPlace(bytes, paramStart + 3),
            fmt::format("processor type {} is not 84 (Intel), 85 (DEC) or 86 (MIPS)", processor));
    }
    C3dData data;
    data.processor = static_cast<C3dProcessor>(processor);
    bytes.setProcessor(data.processor);

    const C3dParameters params = C3dParameters::parse(bytes, paramStart);
    const float headerScale = bytes.f32(12, "header scale");
    const double scale = params.number("POINT", "SCALE").value_or(headerScale);
    data.floatStorage = scale < 0;
    data.scale = static_cast<float>(std::abs(scale));
    if (!data.floatStorage && !(data.scale > 0)) {
        throw Error(ErrorKind::kParse, name, "POINT:SCALE is 0 with integer storage");
    }
    data.frameRate = params.number("POINT", "RATE").value_or(bytes.f32(20, "header frame rate"));
    if (!(data.frameRate > 0) || !std::isfinite(data.frameRate)) {
        throw Error(ErrorKind::kParse, name,
                    fmt::format("point rate {} Hz is not positive", data.frameRate));
    }
    data.maxInterpolationGap = bytes.u16(10, "header interpolation gap");
    const auto points = static_cast<std::size_t>(
        params.count("POINT", "USED").value_or(bytes.u16(2, "header points")));
    data.labels = params.strings("POINT", "LABELS");
    data.labels.resize(points);
    for (std::size_t p = 0; p < points; ++p) {
        if (data.labels[p].empty()) data.labels[p] = fmt::format("Point{}", p + 1);
    }
    data.descriptions = params.strings("POINT", "DESCRIPTIONS");
    data.descriptions.resize(points);
    const auto units = params.strings("POINT", "UNITS");
    if (!units.empty() && !units.front().empty()) data.units = units.front();

    // Frames: the header's 16-bit range, POINT:FRAMES (unsigned int16 or float), and for long
    // takes LONG_FRAMES and the TRIAL fields, which are 32-bit.
    const std::int64_t headerFirst = bytes.u16(6, "header first frame");
    const std::int64_t headerLast = bytes.u16(8, "header last frame");
    data.firstFrame = trialField(params, "ACTUAL_START_FIELD").value_or(headerFirst);
    std::int64_t declared = headerLast >= headerFirst ? headerLast - headerFirst + 1 : 0;
    if (const auto pf = params.count("POINT", "FRAMES")) declared = static_cast<std::int64_t>(*pf);
    if (declared >= 65535) {
        const auto start = trialField(params, "ACTUAL_START_FIELD");
        const auto end = trialField(params, "ACTUAL_END_FIELD");
        if (start && end && *end >= *start)
            declared = *end - *start + 1;
        else if (const auto lf = params.number("POINT", "LONG_FRAMES"))
            declared = static_cast<std::int64_t>(*lf);
    }
    if (declared < 0)
        throw Error(ErrorKind::kParse, name, fmt::format("frame count {} is negative", declared));

    std::size_t analogPerFrame = bytes.u16(4, "header analog samples");
    const auto channels = static_cast<std::size_t>(params.count("ANALOG", "USED").value_or(0));
    if (channels > 0) {
        if (analogPerFrame % channels != 0) {
            throw Error(ErrorKind::kParse, c3dPlace(bytes, 4),
                        fmt::format("{} analog samples per frame do not divide among {} channels",
                                    analogPerFrame, channels));
        }
        readAnalogSetup(params, channels, data);
        data.analog.samplesPerFrame = static_cast<int>(analogPerFrame / channels);
        data.analog.rate =
            params.number("ANALOG", "RATE").value_or(data.frameRate * data.analog.samplesPerFrame);
    } else {
        analogPerFrame = 0;
    }
    std::size_t dataBlock =
        static_cast<std::size_t>(params.count("POINT", "DATA_START").value_or(0));
    if (dataBlock == 0) dataBlock = bytes.u16(16, "header data start");
    if (dataBlock < 2)
        throw Error(ErrorKind::kParse, c3dPlace(bytes, 16),
                    fmt::format("data start block {} is not ≥ 2", dataBlock));
    readDataSection(bytes, (dataBlock - 1) * kBlock, declared, points, analogPerFrame, options,
                    data);
    data.headerEvents = headerEvents(bytes);
    data.events = groupEvents(params, name);
    return data;
}

C3dData readC3d(const std::filesystem::path& path, const C3dReadOptions& options) {
    const std::vector<std::uint8_t> bytes = readFileBytes(path);
    return readC3dBytes(bytes, path.string(), options);
}

bool looksLikeC3d(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    unsigned char head[2] = {0, 0};
    if (!in.read(reinterpret_cast<char*>(head), 2)) return false;
    if (head[1] != 0x50 || head[0] < 2) return false;
    // A text file may start with "?P"; the processor type byte tells them apart.
    char processor = 0;
    in.seekg(static_cast<std::streamoff>((head[0] - 1) * kBlock + 3));
    if (!in.get(processor)) return false;
    return processor >= 84 && processor <= 86;
}

}  // namespace prosodb::importers
