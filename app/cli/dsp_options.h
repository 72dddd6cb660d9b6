// app/cli/dsp_options.h: Praat's pitch, intensity and formant parameters as command-line options,
// shared by `prosodb pitch`, `prosodb intensity`, `prosodb formants` and `prosodb analyse`.
#pragma once

#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "dsp/formant.h"
#include "dsp/intensity.h"
#include "dsp/pitch.h"

namespace prosodb::cli {

// Options left unset take the chosen method's Praat defaults (raw ac and filtered ac differ).
struct PitchOptions {
    std::string method = "ac";  // "ac" or "filtered-ac".
    std::optional<double> timeStep, pitchFloor, pitchCeiling, silenceThreshold, voicingThreshold,
        octaveCost, octaveJumpCost, voicedUnvoicedCost, attenuationAtTop;
    std::optional<int> maxCandidates;
    bool veryAccurate = false;

    // kInvalidArgument (schema::Error) for values out of range.
    dsp::PitchSettings settings() const;
};

// --method (or `methodOption`, e.g. "--f0-method"), --time-step, --pitch-floor, --pitch-ceiling,
// --max-candidates, --very-accurate, --silence-threshold, --voicing-threshold, --octave-cost,
// --octave-jump-cost, --voiced-unvoiced-cost, --attenuation-at-top.
void addPitchOptions(CLI::App& command,
                     PitchOptions& options,
                     const std::string& methodOption = "--method",
                     const std::string& timeStepOption = "--time-step");

struct IntensityOptions {
    double minimumPitch = 100.0;
    double timeStep = 0.0;
    bool keepMean = false;

    dsp::IntensitySettings settings() const;
};

// `prefix` is "" for `prosodb intensity` (--minimum-pitch, --time-step, --keep-mean) and
// "intensity-" for `prosodb analyse` (--intensity-minimum-pitch, ...).
void addIntensityOptions(CLI::App& command, IntensityOptions& options, const std::string& prefix);

// Praat's "To Formant (burg)..." defaults: 0 (auto), 5, 5500 Hz, 0.025 s, 50 Hz.
struct FormantOptions {
    dsp::FormantSettings values;

    // kInvalidArgument (schema::Error) for values out of range (dsp::FormantSettings::validate).
    dsp::FormantSettings settings() const;
};

// `prefix` is "" for `prosodb formants` (--time-step, --max-formants, --ceiling, --window,
// --pre-emphasis) and "formant-" for `prosodb analyse` (--formant-time-step, --max-formants,
// --formant-ceiling, --formant-window, --pre-emphasis).
void addFormantOptions(CLI::App& command, FormantOptions& options, const std::string& prefix);

enum class TrackFormat { kCsv, kJson };

// --format csv|json, csv by default.
void addTrackFormatOption(CLI::App& command, TrackFormat& format);

}  // namespace prosodb::cli
