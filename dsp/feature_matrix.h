// dsp/feature_matrix.h: frames of feature vectors (MFCC and their derivatives) with frame times.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

namespace prosodb::dsp {

// frames × dims floats, row-major; frame i is centred at firstTime + i × step seconds on the
// sound's time axis (dsp::Sound's Praat convention).
struct FeatureMatrix {
    int frames = 0;
    int dims = 0;
    double firstTime = 0.0;  // Seconds.
    double step = 0.0;       // Seconds.
    std::vector<float> values;

    std::span<const float> row(int frame) const {
        return {values.data() + static_cast<std::size_t>(frame) * static_cast<std::size_t>(dims),
                static_cast<std::size_t>(dims)};
    }
    std::span<float> row(int frame) {
        return {values.data() + static_cast<std::size_t>(frame) * static_cast<std::size_t>(dims),
                static_cast<std::size_t>(dims)};
    }
    double time(int frame) const { return firstTime + step * frame; }
};

}  // namespace prosodb::dsp
