// app/studio/models/waveform_pyramid.h: min/max summaries of a signal at halving resolutions, so
// the waveform draws in time proportional to its width in pixels at any zoom.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

namespace prosodb::studio {

struct MinMax {
    float min = 0.0f;
    float max = 0.0f;
};

// Level 0 summarises blocks of kBaseBlock samples; level k blocks of kBaseBlock << k. Building
// costs one pass over the samples plus half as much for the upper levels; the pyramid takes
// about 2/kBaseBlock of the signal's memory.
class WaveformPyramid {
public:
    static constexpr std::int64_t kBaseBlock = 64;

    WaveformPyramid() = default;
    explicit WaveformPyramid(std::vector<float> samples);

    std::int64_t samples() const { return static_cast<std::int64_t>(m_samples.size()); }
    std::span<const float> raw() const { return m_samples; }
    int levels() const { return static_cast<int>(m_levels.size()); }

    // The minimum and maximum of samples [first, last) (clamped to the signal; {0, 0} when
    // empty). Exact: reads whole blocks from the pyramid and the ragged ends from the samples.
    MinMax range(std::int64_t first, std::int64_t last) const;

    // `columns` min/max pairs over [first, last) split evenly (column c covers
    // [first + c*(last-first)/columns, first + (c+1)*(last-first)/columns)). Column edges are
    // rounded to the coarsest level whose blocks are no wider than a column, so a column is
    // exact to within one block of that level. columns <= 0 gives an empty vector.
    std::vector<MinMax> columns(double first, double last, int columns) const;

private:
    MinMax blockRange(int level, std::int64_t firstBlock, std::int64_t lastBlock) const;
    MinMax sampleRange(std::int64_t first, std::int64_t last) const;

    std::vector<float> m_samples;
    std::vector<std::vector<MinMax>> m_levels;
};

}  // namespace prosodb::studio
