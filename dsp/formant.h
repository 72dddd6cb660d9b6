// dsp/formant.h: formants by Praat's "To Formant (burg)..." (LPC by Burg's method, roots of
// the predictor polynomial), with Praat 6.3's frame times and numbers.
#pragma once

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "dsp/sound.h"

namespace prosodb::dsp {

// Praat's parameters by their names in its form, with its defaults.
struct FormantSettings {
    double timeStep = 0.0;          // Seconds, >= 0; 0 = automatic, windowLength / 4.
    double maxFormants = 5.0;       // > 0, may be fractional: the LPC order is round(2 × this),
                                    // in [1, 100]; a frame holds up to (order + 1) / 2 formants.
    double ceiling = 5500.0;        // Hz, > 0: the sound is resampled to twice this first.
    double windowLength = 0.025;    // Seconds, > 0: Praat's; the Gaussian window lasts twice this.
    double preEmphasisFrom = 50.0;  // Hz, > 0: +6 dB/octave above this.

    // The LPC order (Praat's number of poles), round(2 × maxFormants).
    int order() const { return static_cast<int>(std::floor(2.0 * maxFormants + 0.5)); }
    // Throws kInvalidArgument (schema::Error) naming the first setting out of its range.
    void validate() const;
    // The settings as JSON text with Praat's names, for a track's provenance.
    std::string toJson() const;
};

// One analysis: frame i is centred at firstTime + i × timeStep seconds and holds count(i)
// formants, lowest first (0 where the frame is silent or no root is in range).
struct FormantTrack {
    double firstTime = 0.0;           // Seconds.
    double timeStep = 0.0;            // Seconds.
    int maxFormants = 0;              // Columns per frame: (order + 1) / 2.
    std::vector<int> counts;          // Per frame, in [0, maxFormants].
    std::vector<double> frequencies;  // frames × maxFormants, Hz; NaN past count(i).
    std::vector<double> bandwidths;   // frames × maxFormants, Hz; NaN past count(i).
    // Per frame, as Praat stores it: the largest squared sample of the resampled,
    // pre-emphasised sound within the frame (before windowing); 0 for silence.
    std::vector<double> intensity;

    std::int64_t frames() const { return static_cast<std::int64_t>(counts.size()); }
    double time(std::int64_t frame) const {
        return firstTime + static_cast<double>(frame) * timeStep;
    }
    int count(std::int64_t frame) const { return counts[static_cast<std::size_t>(frame)]; }
    // Formant k (0-based) of a frame, Hz; NaN when k >= count(frame).
    double frequency(std::int64_t frame, int k) const { return at(frequencies, frame, k); }
    double bandwidth(std::int64_t frame, int k) const { return at(bandwidths, frame, k); }

private:
    double at(const std::vector<double>& v, std::int64_t frame, int k) const {
        return v[static_cast<std::size_t>(frame) * static_cast<std::size_t>(maxFormants) +
                 static_cast<std::size_t>(k)];
    }
};

// Runs the analysis as Praat's Sound_to_Formant_burg does: the channels averaged, resampled
// to 2 × ceiling (dsp/resample.h, precision 50), pre-emphasised, each frame's samples under a
// Gaussian window of 2 × windowLength, Burg's LPC of order round(2 × maxFormants), the roots
// of the predictor polynomial (polished by Newton's method as Praat polishes them, those
// outside the unit circle reflected into it), and of those above the real axis the ones from
// 50 Hz to ceiling − 50 Hz kept, with bandwidth −ln|z| × 2 ceiling / π. As in Praat, a sound
// shorter than the window gives one frame over the whole sound. kInvalidArgument for bad
// settings, an empty sound, or a window of fewer samples than order + 1 (Praat's "Window too
// short"). `threads` > 1 splits the frames into that many stretches; the result does not
// depend on it.
FormantTrack analyseFormants(const Sound& sound, const FormantSettings& settings, int threads = 1);

}  // namespace prosodb::dsp
