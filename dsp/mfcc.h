// dsp/mfcc.h: mel-frequency cepstra computed as sphinxbase's front end (sphinx_fe) computes them.
#pragma once

#include "dsp/feature_matrix.h"
#include "dsp/sound.h"
#include "schema/acoustic_model.h"

namespace prosodb::dsp {

enum class CepstralTransform {
    kLegacy,  // Sphinx's original DCT (c0 = mean log energy, others / nfilters).
    kDct,     // Orthonormal DCT-II.
    kHtk,     // HTK's DCT (c0 scaled by sqrt(2/N) as the others).
};

// sphinxbase's defaults (sphinx_fe without options); each value's unit is in its name.
struct MfccSettings {
    double frameRateHz = 100.0;
    double windowSeconds = 0.025625;  // Hamming window; rounded to whole samples.
    int fftSize = 512;                // A power of two >= the window in samples.
    double preEmphasis = 0.97;        // 0 = none.
    double lowerHz = 133.33334;
    double upperHz = 6855.4976;  // <= half the sample rate.
    int filters = 40;
    int cepstra = 13;  // 1..filters.
    CepstralTransform transform = CepstralTransform::kLegacy;
    int lifter = 0;  // Sinusoidal lifter length; 0 = none.
    bool unitArea = true;
    bool roundFilters = true;
    bool removeDc = false;
    // sphinxbase's spectral subtraction on the mel energies (sphinx_fe's -remove_noise, on by
    // default there and in pocketsphinx's decoder).
    bool removeNoise = false;
    // Samples are multiplied by this before analysis: sphinx_fe reads 16-bit integers, and a
    // dsp::Sound holds [-1, 1], so 32768 gives sphinx_fe's cepstra for the same file.
    double inputScale = 32768.0;
};

// The model's front end as MfccSettings; kUnsupported for an unknown transform.
MfccSettings mfccSettingsFor(const schema::AcousticFrontEnd& frontEnd);

// Cepstra of channel 0 (dither off, no silence removal: sphinx_fe with -dither no
// -remove_silence no, and -remove_noise as settings.removeNoise). Frame k starts at sample k ×
// shift (shift = round(rate / frameRate)) and spans round(window × rate) samples, zero-padded at
// the end; there is one frame per started shift while samples remain after the last whole frame, as
// sphinx_fe ends an utterance. Pre-emphasis runs over the whole signal (x[-1] = 0). Times are frame
// centres. kInvalidArgument for settings out of range (the message names the setting); an empty
// matrix for a sound shorter than one window.
FeatureMatrix computeMfcc(const Sound& sound, const MfccSettings& settings);

}  // namespace prosodb::dsp
