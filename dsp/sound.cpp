// dsp/sound.cpp: the sound container and Praat's frame placement.
#include "dsp/sound.h"

#include <cmath>

#include <fmt/format.h>

#include "schema/error.h"

namespace prosodb::dsp {

using schema::Error;
using schema::ErrorKind;

namespace {

void checkSoundShape(int channels, double rateHz) {
    if (channels <= 0)
        throw Error(ErrorKind::kInvalidArgument, "sound",
                    fmt::format("{} channels is not positive", channels));
    if (!(rateHz > 0.0))
        throw Error(ErrorKind::kInvalidArgument, "sound",
                    fmt::format("sample rate {} Hz is not positive", rateHz));
}

}  // namespace

Sound::Sound(std::span<const float> interleaved, int channels, double rateHz)
    : m_channels(channels), m_rateHz(rateHz) {
    checkSoundShape(channels, rateHz);
    if (interleaved.size() % static_cast<std::size_t>(channels) != 0)
        throw Error(ErrorKind::kInvalidArgument, "sound",
                    fmt::format("{} samples are not a whole number of {}-channel frames",
                                interleaved.size(), channels));
    m_frames = static_cast<std::int64_t>(interleaved.size() / static_cast<std::size_t>(channels));
    m_firstSampleTime = 0.5 / rateHz;
    m_endTime = static_cast<double>(m_frames) / rateHz;
    m_samples.resize(interleaved.size());
    const auto n = static_cast<std::size_t>(m_frames);
    for (std::size_t i = 0; i < n; ++i)
        for (std::size_t c = 0; c < static_cast<std::size_t>(channels); ++c)
            m_samples[c * n + i] =
                static_cast<double>(interleaved[i * static_cast<std::size_t>(channels) + c]);
}

Sound::Sound(std::vector<double> mono, double rateHz)
    : m_samples(std::move(mono)), m_channels(1), m_rateHz(rateHz) {
    checkSoundShape(1, rateHz);
    m_frames = static_cast<std::int64_t>(m_samples.size());
    m_firstSampleTime = 0.5 / rateHz;
    m_endTime = static_cast<double>(m_frames) / rateHz;
}

Sound::Sound(std::vector<double> channelMajor,
             int channels,
             double rateHz,
             double firstSampleTime,
             double endTime)
    : m_samples(std::move(channelMajor)),
      m_channels(channels),
      m_rateHz(rateHz),
      m_firstSampleTime(firstSampleTime),
      m_endTime(endTime) {
    checkSoundShape(channels, rateHz);
    if (m_samples.size() % static_cast<std::size_t>(channels) != 0)
        throw Error(ErrorKind::kInvalidArgument, "sound",
                    fmt::format("{} samples do not make {} rows of equal length", m_samples.size(),
                                channels));
    m_frames = static_cast<std::int64_t>(m_samples.size() / static_cast<std::size_t>(channels));
}

std::span<const double> Sound::channel(int c) const {
    const auto n = static_cast<std::size_t>(m_frames);
    return {m_samples.data() + static_cast<std::size_t>(c) * n, n};
}

std::span<double> Sound::channel(int c) {
    const auto n = static_cast<std::size_t>(m_frames);
    return {m_samples.data() + static_cast<std::size_t>(c) * n, n};
}

FrameGrid shortTermFrames(const Sound& sound, double windowSeconds, double stepSeconds) {
    FrameGrid grid;
    grid.step = stepSeconds;
    // Praat computes the duration through a volatile so that it is rounded to double; the same
    // expressions in the same order keep frame times bit-identical to its.
    const volatile double duration = sound.samplePeriod() * static_cast<double>(sound.frames());
    if (windowSeconds > duration) return grid;
    grid.count =
        static_cast<std::int64_t>(std::floor((duration - windowSeconds) / stepSeconds)) + 1;
    const double dx = sound.samplePeriod();
    const double ourMidTime = sound.firstSampleTime() - 0.5 * dx + 0.5 * duration;
    const double thyDuration = static_cast<double>(grid.count) * stepSeconds;
    grid.firstTime = ourMidTime - 0.5 * thyDuration + 0.5 * stepSeconds;
    return grid;
}

}  // namespace prosodb::dsp
