// dsp/pitch.h: F0 by Praat's autocorrelation method (Boersma 1993), raw and filtered.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "dsp/sound.h"

namespace prosodb::dsp {

enum class PitchMethod {
    kRawAc,       // Praat's "To Pitch (raw autocorrelation)..." ("To Pitch (ac)..." before 6.4).
    kFilteredAc,  // Praat 6.4's "To Pitch (filtered autocorrelation)...": Gaussian low-pass first.
};

// Praat's parameters by their names in its forms. Defaults are those of the raw-ac form;
// PitchSettings::filteredAcDefaults() gives the filtered-ac form's.
struct PitchSettings {
    PitchMethod method = PitchMethod::kRawAc;
    double timeStep = 0.0;           // Seconds; 0 = automatic, 0.75 / pitchFloor. >= 0.
    double pitchFloor = 75.0;        // Hz, > 0; sets the window (3 periods, 6 when very accurate).
    double pitchCeiling = 600.0;     // Hz, > pitchFloor; clipped to the Nyquist frequency.
    int maxCandidates = 15;          // >= 2; raised to ceiling / floor when smaller.
    bool veryAccurate = false;       // Gaussian window of 6 periods instead of Hanning of 3.
    double silenceThreshold = 0.03;  // Fraction of the global peak, [0, 1].
    double voicingThreshold = 0.45;  // Autocorrelation strength, [0, 1].
    double octaveCost = 0.01;        // Per octave, >= 0.
    double octaveJumpCost = 0.35;    // >= 0.
    double voicedUnvoicedCost = 0.14;  // >= 0.
    double attenuationAtTop =
        0.03;  // Filtered ac only: gain of the low-pass at pitchCeiling, (0, 1).

    static PitchSettings filteredAcDefaults();
    // Throws kInvalidArgument (schema::Error) naming the first setting out of its range.
    void validate() const;
    // The settings as JSON text with Praat's names, for a track's provenance.
    std::string toJson() const;
};

// One value per frame; frame i is centred at firstTime + i * timeStep seconds.
struct PitchTrack {
    double firstTime = 0.0;         // Seconds.
    double timeStep = 0.0;          // Seconds.
    double ceiling = 0.0;           // Hz, after clipping to Nyquist.
    std::vector<double> frequency;  // Hz; 0 = unvoiced.
    std::vector<double>
        strength;  // Autocorrelation strength of the chosen candidate (0 when unvoiced).

    std::int64_t frames() const { return static_cast<std::int64_t>(frequency.size()); }
};

// Runs the analysis. kInvalidArgument for bad settings or a sound shorter than one window
// (Praat: "minimum pitch must not be less than ..."); an all-zero sound gives all-unvoiced
// frames. Channels are pooled as Praat pools them (their power spectra are summed).
// `threads` > 1 splits the frames into that many stretches (at least 20 frames each); the
// result does not depend on it.
PitchTrack analysePitch(const Sound& sound, const PitchSettings& settings, int threads = 1);

}  // namespace prosodb::dsp
