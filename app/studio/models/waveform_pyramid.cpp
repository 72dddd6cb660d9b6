// app/studio/models/waveform_pyramid.cpp: building and reading the min/max pyramid.
#include "app/studio/models/waveform_pyramid.h"

#include <algorithm>
#include <cmath>

namespace prosodb::studio {

namespace {

MinMax merge(MinMax a, MinMax b) {
    return {std::min(a.min, b.min), std::max(a.max, b.max)};
}

}  // namespace

WaveformPyramid::WaveformPyramid(std::vector<float> samples) : m_samples(std::move(samples)) {
    const auto n = static_cast<std::int64_t>(m_samples.size());
    std::vector<MinMax> base;
    base.reserve(static_cast<std::size_t>(n / kBaseBlock + 1));
    for (std::int64_t b = 0; b * kBaseBlock < n; ++b) {
        base.push_back(sampleRange(b * kBaseBlock, std::min(n, (b + 1) * kBaseBlock)));
    }
    if (base.empty()) return;
    m_levels.push_back(std::move(base));
    while (m_levels.back().size() > 1) {
        const std::vector<MinMax>& below = m_levels.back();
        std::vector<MinMax> up((below.size() + 1) / 2);
        for (std::size_t i = 0; i < up.size(); ++i) {
            up[i] = 2 * i + 1 < below.size() ? merge(below[2 * i], below[2 * i + 1]) : below[2 * i];
        }
        m_levels.push_back(std::move(up));
    }
}

MinMax WaveformPyramid::sampleRange(std::int64_t first, std::int64_t last) const {
    if (first >= last) return {};
    MinMax r{m_samples[static_cast<std::size_t>(first)],
             m_samples[static_cast<std::size_t>(first)]};
    for (std::int64_t i = first + 1; i < last; ++i) {
        const float v = m_samples[static_cast<std::size_t>(i)];
        r.min = std::min(r.min, v);
        r.max = std::max(r.max, v);
    }
    return r;
}

MinMax WaveformPyramid::blockRange(int level,
                                   std::int64_t firstBlock,
                                   std::int64_t lastBlock) const {
    const std::vector<MinMax>& blocks = m_levels[static_cast<std::size_t>(level)];
    lastBlock = std::min<std::int64_t>(lastBlock, static_cast<std::int64_t>(blocks.size()));
    if (firstBlock >= lastBlock) return {};
    MinMax r = blocks[static_cast<std::size_t>(firstBlock)];
    for (std::int64_t b = firstBlock + 1; b < lastBlock; ++b)
        r = merge(r, blocks[static_cast<std::size_t>(b)]);
    return r;
}

MinMax WaveformPyramid::range(std::int64_t first, std::int64_t last) const {
    first = std::max<std::int64_t>(first, 0);
    last = std::min(last, samples());
    if (first >= last) return {};
    const std::int64_t firstBlock = (first + kBaseBlock - 1) / kBaseBlock;
    const std::int64_t lastBlock = last / kBaseBlock;
    if (firstBlock >= lastBlock) return sampleRange(first, last);
    // Whole blocks: climb while a pair of the level below can be merged, as in a segment tree.
    MinMax r = merge(sampleRange(first, firstBlock * kBaseBlock),
                     sampleRange(lastBlock * kBaseBlock, last));
    bool any = first < firstBlock * kBaseBlock || lastBlock * kBaseBlock < last;
    std::int64_t lo = firstBlock;
    std::int64_t hi = lastBlock;
    for (int level = 0; level < levels() && lo < hi; ++level) {
        if (lo & 1) {
            const MinMax b = blockRange(level, lo, lo + 1);
            r = any ? merge(r, b) : b;
            any = true;
            ++lo;
        }
        if (hi & 1) {
            const MinMax b = blockRange(level, hi - 1, hi);
            r = any ? merge(r, b) : b;
            any = true;
            --hi;
        }
        lo /= 2;
        hi /= 2;
    }
    return r;
}

std::vector<MinMax> WaveformPyramid::columns(double first, double last, int columns) const {
    std::vector<MinMax> out;
    if (columns <= 0) return out;
    out.resize(static_cast<std::size_t>(columns));
    const double perColumn = (last - first) / columns;
    // The coarsest level whose blocks fit in a column: its block edges are where columns are cut.
    std::int64_t grain = 1;
    int level = -1;
    while (level + 1 < levels() && static_cast<double>(kBaseBlock << (level + 1)) <= perColumn) {
        ++level;
        grain = kBaseBlock << level;
    }
    for (int c = 0; c < columns; ++c) {
        const double a = first + c * perColumn;
        const double b = a + perColumn;
        auto lo = static_cast<std::int64_t>(std::floor(a / static_cast<double>(grain))) * grain;
        auto hi = static_cast<std::int64_t>(std::floor(b / static_cast<double>(grain))) * grain;
        if (hi <= lo) hi = lo + grain;
        // Below one sample per column the column shows the sample it falls in.
        if (level < 0 && hi - lo < 1) hi = lo + 1;
        out[static_cast<std::size_t>(c)] = range(lo, hi);
    }
    return out;
}

}  // namespace prosodb::studio
