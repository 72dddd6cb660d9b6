// app/cli/dsp_options.h: Praat's pitch and intensity parameters as command-line options, shared
// by `prosodb pitch`, `prosodb intensity` and `prosodb analyse`.
#pragma once

#include <optional>
#include <string>

#include <CLI/CLI.hpp>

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

enum class TrackFormat { kCsv, kJson };

// --format csv|json, csv by default.
void addTrackFormatOption(CLI::App& command, TrackFormat& format);

}  // namespace prosodb::cli
