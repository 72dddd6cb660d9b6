// importers/c3d_writer.cpp: C3dData into C3D bytes.
#include "importers/c3d_writer.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <string>

#include <fmt/format.h>

#include "importers/internal/c3d_codec.h"
#include "schema/error.h"

namespace prosodb::importers {

namespace {

using schema::Error;
using schema::ErrorKind;

constexpr const char* kWhere = "C3D writer";

// Parameter records of one section; offsets are fixed up when the next record is added.
class ParameterSection {
public:
    explicit ParameterSection(C3dByteWriter& out) : m_out(out) {}

    void group(int id, const std::string& name, const std::string& description) {
        beginRecord(name, static_cast<std::int8_t>(-id));
        m_out.u8(static_cast<std::uint8_t>(description.size()));
        m_out.text(description);
    }
    // Returns the byte offset of the first value, for patching.
    std::size_t int16s(int group,
                       const std::string& name,
                       const std::vector<int>& values,
                       bool array = true) {
        header(group, name, 2,
               array ? std::vector<int>{static_cast<int>(values.size())} : std::vector<int>{});
        const std::size_t at = m_out.size();
        for (int v : values) m_out.i16(static_cast<std::int16_t>(v));
        end();
        return at;
    }
    void floats(int group,
                const std::string& name,
                const std::vector<float>& values,
                std::vector<int> dims) {
        header(group, name, 4, std::move(dims));
        for (float v : values) m_out.f32(v);
        end();
    }
    void scalar(int group, const std::string& name, float value) {
        floats(group, name, {value}, {});
    }
    // Char arrays of more than 255 strings go on as NAME2, NAME3...
    void strings(int group, const std::string& name, const std::vector<std::string>& values) {
        std::size_t width = 1;
        for (const std::string& s : values) width = std::max(width, s.size());
        if (width > 255)
            throw Error(ErrorKind::kInvalidArgument, kWhere,
                        fmt::format("a {} entry is longer than 255 characters", name));
        std::size_t done = 0;
        int part = 1;
        do {
            const std::size_t n = std::min<std::size_t>(255, values.size() - done);
            header(group, part == 1 ? name : fmt::format("{}{}", name, part), -1,
                   {static_cast<int>(width), static_cast<int>(n)});
            for (std::size_t i = 0; i < n; ++i) {
                std::string s = values[done + i];
                s.resize(width, ' ');
                m_out.text(s);
            }
            end();
            done += n;
            ++part;
        } while (done < values.size());
    }
    void text(int group, const std::string& name, const std::string& value) {
        header(group, name, -1, {static_cast<int>(value.size())});
        m_out.text(value);
        end();
    }
    // Ends the section: the last record's offset is 0.
    void finish() {
        if (m_lastOffset != 0) m_out.patchU16(m_lastOffset, 0);
    }

private:
    void beginRecord(const std::string& name, std::int8_t id) {
        if (m_lastOffset != 0)
            m_out.patchU16(m_lastOffset, static_cast<std::uint16_t>(m_out.size() - m_lastOffset));
        m_out.i8(static_cast<std::int8_t>(name.size()));
        m_out.i8(id);
        m_out.text(name);
        m_lastOffset = m_out.size();
        m_out.u16(0);
    }
    void header(int group, const std::string& name, int type, std::vector<int> dims) {
        beginRecord(name, static_cast<std::int8_t>(group));
        m_out.i8(static_cast<std::int8_t>(type));
        m_out.u8(static_cast<std::uint8_t>(dims.size()));
        for (int d : dims) {
            if (d > 255)
                throw Error(ErrorKind::kInvalidArgument, kWhere,
                            fmt::format("{} needs a dimension of {}, above 255", name, d));
            m_out.u8(static_cast<std::uint8_t>(d));
        }
    }
    void end() { m_out.u8(0); }  // No description.

    C3dByteWriter& m_out;
    std::size_t m_lastOffset = 0;
};

std::int16_t toInt16(double v, const char* what, std::size_t index) {
    const double r = std::round(v);
    if (!(r >= -32768.0 && r <= 32767.0)) {
        throw Error(
            ErrorKind::kInvalidArgument, kWhere,
            fmt::format("{} {} is {} steps, outside 16 bits; use float storage or a larger scale",
                        what, index, r));
    }
    return static_cast<std::int16_t>(r);
}

void check(const C3dData& d) {
    const std::size_t cells = static_cast<std::size_t>(d.frames) * d.points();
    const std::size_t analog = static_cast<std::size_t>(d.frames) *
                               static_cast<std::size_t>(d.analog.samplesPerFrame) *
                               d.analog.channels();
    const bool ok = d.frames >= 0 && d.positions.size() == cells * 3 && d.valid.size() == cells &&
                    (d.residuals.empty() || d.residuals.size() == cells) &&
                    (d.cameraMasks.empty() || d.cameraMasks.size() == cells) &&
                    d.analog.raw.size() == analog && d.analog.scale.size() == d.analog.channels() &&
                    d.analog.offset.size() == d.analog.channels() && d.frameRate > 0;
    if (!ok)
        throw Error(ErrorKind::kInvalidArgument, kWhere,
                    "arrays disagree with the frame, point or channel counts");
    if (d.headerEvents.size() > 18)
        throw Error(ErrorKind::kInvalidArgument, kWhere,
                    fmt::format("{} header events; at most 18 fit", d.headerEvents.size()));
    if (d.events.size() > 255)
        throw Error(ErrorKind::kInvalidArgument, kWhere,
                    fmt::format("{} events; at most 255 are written", d.events.size()));
}

float chooseScale(const C3dData& d, const C3dWriteOptions& o) {
    if (o.scale > 0) return o.scale;
    if (d.scale > 0) return d.scale;
    if (o.floatStorage) return 0.1f;
    float peak = 0;
    for (std::size_t i = 0; i < d.positions.size(); ++i) {
        if (d.valid[i / 3]) peak = std::max(peak, std::abs(d.positions[i]));
    }
    return peak > 0 ? peak / 32000.0f : 0.1f;
}

void writeHeader(C3dByteWriter& out, const C3dData& d, float signedScale, std::size_t dataBlock) {
    out.u8(2);
    out.u8(0x50);
    out.u16(static_cast<std::uint16_t>(d.points()));
    out.u16(static_cast<std::uint16_t>(d.analog.channels() *
                                       static_cast<std::size_t>(d.analog.samplesPerFrame)));
    const std::int64_t last = d.firstFrame + d.frames - 1;
    out.u16(static_cast<std::uint16_t>(std::clamp<std::int64_t>(d.firstFrame, 1, 65535)));
    out.u16(static_cast<std::uint16_t>(std::clamp<std::int64_t>(last, 1, 65535)));
    out.u16(static_cast<std::uint16_t>(std::clamp(d.maxInterpolationGap, 0, 65535)));
    out.f32(signedScale);
    out.u16(static_cast<std::uint16_t>(dataBlock));
    out.u16(static_cast<std::uint16_t>(d.analog.samplesPerFrame));
    out.f32(static_cast<float>(d.frameRate));
    while (out.size() < 2 * 149) out.u16(0);
    out.u16(d.headerEvents.empty() ? 0 : 12345);
    out.u16(static_cast<std::uint16_t>(d.headerEvents.size()));
    out.u16(0);
    for (std::size_t i = 0; i < 18; ++i)
        out.f32(i < d.headerEvents.size() ? static_cast<float>(d.headerEvents[i].timeSeconds)
                                          : 0.0f);
    for (std::size_t i = 0; i < 18; ++i) out.u8(i < d.headerEvents.size() ? 1 : 0);
    out.u16(0);
    for (std::size_t i = 0; i < 18; ++i) {
        std::string label = i < d.headerEvents.size() ? d.headerEvents[i].label : "";
        label.resize(4, ' ');
        out.text(label);
    }
    out.padBlock();
}

std::vector<int> splitFrame(std::int64_t frame) {
    return {static_cast<int>(static_cast<std::int16_t>(frame & 0xffff)),
            static_cast<int>(static_cast<std::int16_t>((frame >> 16) & 0xffff))};
}

}  // namespace

std::vector<std::uint8_t> encodeC3d(const C3dData& d, const C3dWriteOptions& o) {
    check(d);
    const float scale = chooseScale(d, o);
    const float signedScale = o.floatStorage ? -scale : scale;
    const std::size_t channels = d.analog.channels();

    C3dByteWriter params(o.processor);
    params.u8(1);
    params.u8(0x50);
    params.u8(0);  // Block count, patched below.
    params.u8(static_cast<std::uint8_t>(o.processor));
    ParameterSection section(params);
    section.group(1, "POINT", "3-D point parameters");
    section.int16s(1, "USED", {static_cast<int>(d.points())}, false);
    section.scalar(1, "SCALE", signedScale);
    section.scalar(1, "RATE", static_cast<float>(d.frameRate));
    const std::size_t dataStartAt = section.int16s(1, "DATA_START", {0}, false);
    section.int16s(
        1, "FRAMES",
        {static_cast<int>(static_cast<std::int16_t>(std::min<std::int64_t>(d.frames, 65535)))},
        false);
    if (d.frames > 65535) section.scalar(1, "LONG_FRAMES", static_cast<float>(d.frames));
    section.strings(1, "LABELS", d.labels);
    std::vector<std::string> descriptions = d.descriptions;
    descriptions.resize(d.points());
    section.strings(1, "DESCRIPTIONS", descriptions);
    section.text(1, "UNITS", d.units);
    section.group(2, "ANALOG", "Analog data parameters");
    section.int16s(2, "USED", {static_cast<int>(channels)}, false);
    section.scalar(2, "RATE", static_cast<float>(d.analog.rate));
    section.scalar(2, "GEN_SCALE", d.analog.genScale);
    if (channels > 0) {
        section.floats(2, "SCALE", d.analog.scale, {static_cast<int>(channels)});
        std::vector<int> offsets;
        for (float v : d.analog.offset)
            offsets.push_back(static_cast<std::int16_t>(static_cast<int>(std::lround(v))));
        section.int16s(2, "OFFSET", offsets);
        section.strings(2, "LABELS", d.analog.labels);
        std::vector<std::string> units = d.analog.units;
        units.resize(channels);
        section.strings(2, "UNITS", units);
    }
    section.text(2, "FORMAT", d.analog.unsignedFormat ? "UNSIGNED" : "SIGNED");
    section.group(3, "TRIAL", "Trial parameters");
    section.int16s(3, "ACTUAL_START_FIELD", splitFrame(d.firstFrame));
    section.int16s(3, "ACTUAL_END_FIELD",
                   splitFrame(d.firstFrame + std::max<std::int64_t>(d.frames, 1) - 1));
    if (!d.events.empty()) {
        section.group(4, "EVENT", "Events");
        section.int16s(4, "USED", {static_cast<int>(d.events.size())}, false);
        std::vector<std::string> labels, contexts;
        std::vector<float> times;
        for (const C3dEvent& e : d.events) {
            labels.push_back(e.label);
            contexts.push_back(e.context);
            const double minutes = std::floor(e.timeSeconds / 60.0);
            times.push_back(static_cast<float>(minutes));
            times.push_back(static_cast<float>(e.timeSeconds - minutes * 60.0));
        }
        section.strings(4, "LABELS", labels);
        section.strings(4, "CONTEXTS", contexts);
        section.floats(4, "TIMES", times, {2, static_cast<int>(d.events.size())});
    }
    section.finish();
    params.u8(0);
    params.padBlock();
    const std::size_t paramBlocks = params.size() / 512;
    if (paramBlocks > 255)
        throw Error(ErrorKind::kInvalidArgument, kWhere, "parameter section exceeds 255 blocks");
    params.bytes()[2] = static_cast<std::uint8_t>(paramBlocks);
    const std::size_t dataBlock = 2 + paramBlocks;
    if (dataBlock > 32767)
        throw Error(ErrorKind::kInvalidArgument, kWhere,
                    "data section would start past block 32767");
    params.patchU16(dataStartAt, static_cast<std::uint16_t>(dataBlock));

    C3dByteWriter out(o.processor);
    writeHeader(out, d, signedScale, dataBlock);
    out.bytes().insert(out.bytes().end(), params.bytes().begin(), params.bytes().end());
    const std::size_t analogPerFrame =
        channels * static_cast<std::size_t>(d.analog.samplesPerFrame);
    const std::size_t word = o.floatStorage ? 4 : 2;
    out.bytes().reserve(
        out.size() + static_cast<std::size_t>(d.frames) * (d.points() * 4 + analogPerFrame) * word +
        512);
    for (std::size_t f = 0; f < static_cast<std::size_t>(d.frames); ++f) {
        for (std::size_t p = 0; p < d.points(); ++p) {
            const std::size_t i = f * d.points() + p;
            const bool valid = d.valid[i] != 0;
            const double residual = d.residuals.empty() ? 0.0 : d.residuals[i];
            const int mask = d.cameraMasks.empty() ? 0 : d.cameraMasks[i] & 0x7f;
            const int fourth = valid ? (mask << 8) | static_cast<int>(std::clamp(
                                                         std::lround(residual / scale), 0L, 255L))
                                     : -1;
            for (int k = 0; k < 3; ++k) {
                const float v = valid ? d.positions[3 * i + static_cast<std::size_t>(k)] : 0.0f;
                if (o.floatStorage)
                    out.f32(v);
                else
                    out.i16(toInt16(v / scale, "coordinate of sample", i));
            }
            if (o.floatStorage)
                out.f32(static_cast<float>(fourth));
            else
                out.i16(static_cast<std::int16_t>(fourth));
        }
        for (std::size_t s = 0; s < analogPerFrame; ++s) {
            const float v = d.analog.raw[f * analogPerFrame + s];
            if (o.floatStorage)
                out.f32(v);
            else if (d.analog.unsignedFormat)
                out.i16(toInt16(v - 32768.0, "unsigned analog sample", s) ^
                        static_cast<std::int16_t>(0x8000));
            else
                out.i16(toInt16(v, "analog sample", s));
        }
    }
    out.padBlock();
    return std::move(out.bytes());
}

void writeC3d(const std::filesystem::path& path,
              const C3dData& data,
              const C3dWriteOptions& options) {
    const std::vector<std::uint8_t> bytes = encodeC3d(data, options);
    std::ofstream file(path, std::ios::binary | std::ios::trunc);
    file.write(reinterpret_cast<const char*>(bytes.data()),
               static_cast<std::streamsize>(bytes.size()));
    if (!file) throw Error(ErrorKind::kIo, path.string(), "cannot write the C3D file");
}

}  // namespace prosodb::importers
