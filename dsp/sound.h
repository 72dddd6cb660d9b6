// dsp/sound.h: samples as the analyses read them (double, one row per channel, Praat's time axis).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

namespace prosodb::dsp {

// A sampled sound in Praat's convention: the domain is [0, frames / rateHz] seconds and sample k
// (0-based) sits at (k + 0.5) / rateHz, so frame times match Praat's for the same file.
class Sound {
public:
    Sound() = default;
    // `interleaved` holds frames × channels values (as read from a file). kInvalidArgument
    // (schema::Error) for a non-positive rate or channel count, or a partial last frame.
    Sound(std::span<const float> interleaved, int channels, double rateHz);
    // One channel.
    Sound(std::vector<double> mono, double rateHz);
    // `channelMajor` holds `channels` rows of equal length, with Praat's time axis given
    // explicitly (as a resampled sound has it): sample k at firstSampleTime + k / rateHz, the
    // domain [0, endTime]. kInvalidArgument as above, or when the rows are ragged.
    Sound(std::vector<double> channelMajor,
          int channels,
          double rateHz,
          double firstSampleTime,
          double endTime);

    int channels() const { return m_channels; }
    std::int64_t frames() const { return m_frames; }
    double rateHz() const { return m_rateHz; }
    double samplePeriod() const { return 1.0 / m_rateHz; }  // Praat's dx, seconds.
    double duration() const { return samplePeriod() * static_cast<double>(m_frames); }
    // Praat's x1, seconds: 0.5 / rateHz unless given.
    double firstSampleTime() const { return m_firstSampleTime; }
    // Praat's xmax, seconds: frames / rateHz (as Praat computes it on reading a file) unless
    // given; duration() is nx * dx, which Praat's frame placement uses instead.
    double endTime() const { return m_endTime; }
    std::span<const double> channel(int c) const;
    std::span<double> channel(int c);

private:
    std::vector<double> m_samples;  // Channel-major.
    std::int64_t m_frames = 0;
    int m_channels = 0;
    double m_rateHz = 0.0;
    double m_firstSampleTime = 0.0;
    double m_endTime = 0.0;
};

// Frames placed as Praat's Sampled_shortTermAnalysis places them: as many windows of
// `windowSeconds` as fit, `stepSeconds` apart, centred in the sound. `count` is 0 when the
// window is longer than the sound.
struct FrameGrid {
    std::int64_t count = 0;
    double firstTime = 0.0;  // Seconds, centre of frame 0.
    double step = 0.0;       // Seconds.

    double time(std::int64_t frame) const { return firstTime + static_cast<double>(frame) * step; }
};

FrameGrid shortTermFrames(const Sound& sound, double windowSeconds, double stepSeconds);

}  // namespace prosodb::dsp
