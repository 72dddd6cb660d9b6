// dsp/intensity.h: intensity in dB SPL as Praat's "To Intensity..." computes it.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "dsp/sound.h"

namespace prosodb::dsp {

struct IntensitySettings {
    double minimumPitch = 100.0;  // Hz, > 0; the Kaiser window lasts 6.4 / minimumPitch s.
    double timeStep = 0.0;        // Seconds, >= 0; 0 = automatic, 0.8 / minimumPitch.
    bool subtractMean = true;     // Remove each window's (unweighted) mean before squaring.

    // Throws kInvalidArgument (schema::Error) naming the setting out of range.
    void validate() const;
    std::string toJson() const;  // With Praat's names, for a track's provenance.
};

struct IntensityTrack {
    double firstTime = 0.0;  // Seconds, centre of frame 0.
    double timeStep = 0.0;   // Seconds.
    std::vector<double> db;  // dB re 2e-5 (samples taken as pascals); -300 for silence.

    std::int64_t frames() const { return static_cast<std::int64_t>(db.size()); }
};

// kInvalidArgument for bad settings or a sound shorter than the window. Channels' energies
// are pooled as Praat pools them.
IntensityTrack analyseIntensity(const Sound& sound, const IntensitySettings& settings);

// Praat's polynomial approximation of the modified Bessel function I0 (Abramowitz & Stegun
// 9.8.1-2, relative error < 2e-7), which shapes its window; x >= 0.
double besselI0Approx(double x);

}  // namespace prosodb::dsp
