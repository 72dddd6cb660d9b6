// app/cli/dsp_options.cpp: Praat's parameters as options.
#include "app/cli/dsp_options.h"

namespace prosodb::cli {

dsp::PitchSettings PitchOptions::settings() const {
    dsp::PitchSettings s =
        method == "filtered-ac" ? dsp::PitchSettings::filteredAcDefaults() : dsp::PitchSettings{};
    auto apply = [](auto& target, const auto& value) {
        if (value) target = *value;
    };
    apply(s.timeStep, timeStep);
    apply(s.pitchFloor, pitchFloor);
    apply(s.pitchCeiling, pitchCeiling);
    apply(s.maxCandidates, maxCandidates);
    apply(s.silenceThreshold, silenceThreshold);
    apply(s.voicingThreshold, voicingThreshold);
    apply(s.octaveCost, octaveCost);
    apply(s.octaveJumpCost, octaveJumpCost);
    apply(s.voicedUnvoicedCost, voicedUnvoicedCost);
    apply(s.attenuationAtTop, attenuationAtTop);
    s.veryAccurate = veryAccurate;
    s.validate();
    return s;
}

void addPitchOptions(CLI::App& command,
                     PitchOptions& o,
                     const std::string& methodOption,
                     const std::string& timeStepOption) {
    command
        .add_option(
            methodOption, o.method,
            "Pitch method: ac (Praat's raw autocorrelation) or filtered-ac (Praat 6.4's filtered "
            "autocorrelation; its defaults: floor 50, ceiling 800, silence 0.09, voicing 0.5, "
            "octave cost 0.055)")
        ->check(CLI::IsMember({"ac", "filtered-ac"}))
        ->default_str("ac");
    command
        .add_option(timeStepOption, o.timeStep,
                    "Pitch time step in seconds; 0 = 0.75 / pitch floor")
        ->default_str("0");
    command.add_option("--pitch-floor", o.pitchFloor,
                       "Pitch floor in Hz (ac: 75, filtered-ac: 50)");
    command.add_option("--pitch-ceiling", o.pitchCeiling,
                       "Pitch ceiling (filtered-ac: top) in Hz (ac: 600, filtered-ac: 800)");
    command
        .add_option("--max-candidates", o.maxCandidates, "Maximum number of candidates per frame")
        ->default_str("15");
    command.add_flag("--very-accurate", o.veryAccurate,
                     "Gaussian window of 6 periods instead of Hanning of 3");
    command.add_option("--silence-threshold", o.silenceThreshold,
                       "Silence threshold (ac: 0.03, filtered-ac: 0.09)");
    command.add_option("--voicing-threshold", o.voicingThreshold,
                       "Voicing threshold (ac: 0.45, filtered-ac: 0.50)");
    command.add_option("--octave-cost", o.octaveCost,
                       "Octave cost per octave (ac: 0.01, filtered-ac: 0.055)");
    command.add_option("--octave-jump-cost", o.octaveJumpCost, "Octave-jump cost")
        ->default_str("0.35");
    command.add_option("--voiced-unvoiced-cost", o.voicedUnvoicedCost, "Voiced/unvoiced cost")
        ->default_str("0.14");
    command
        .add_option("--attenuation-at-top", o.attenuationAtTop,
                    "Filtered-ac only: low-pass gain at the top")
        ->default_str("0.03");
}

dsp::IntensitySettings IntensityOptions::settings() const {
    dsp::IntensitySettings s;
    s.minimumPitch = minimumPitch;
    s.timeStep = timeStep;
    s.subtractMean = !keepMean;
    s.validate();
    return s;
}

void addIntensityOptions(CLI::App& command, IntensityOptions& o, const std::string& prefix) {
    command
        .add_option("--" + prefix + "minimum-pitch", o.minimumPitch,
                    "Intensity: minimum pitch in Hz (window 6.4 / it)")
        ->default_str("100");
    command
        .add_option("--" + prefix + "time-step", o.timeStep,
                    "Intensity: time step in seconds; 0 = 0.8 / minimum pitch")
        ->default_str("0");
    command.add_flag("--" + prefix + "keep-mean", o.keepMean,
                     "Intensity: do not subtract each window's mean");
}

dsp::FormantSettings FormantOptions::settings() const {
    values.validate();
    return values;
}

void addFormantOptions(CLI::App& command, FormantOptions& o, const std::string& prefix) {
    dsp::FormantSettings& s = o.values;
    command
        .add_option("--" + prefix + "time-step", s.timeStep,
                    "Formants: time step in seconds; 0 = window / 4")
        ->default_str("0");
    command
        .add_option("--max-formants", s.maxFormants,
                    "Formants: maximum number per frame (LPC order twice it; 5.5 allowed)")
        ->default_str("5");
    command
        .add_option("--" + prefix + "ceiling", s.ceiling,
                    "Formants: ceiling in Hz (Praat: 5000 for men, 5500 for women)")
        ->default_str("5500");
    command
        .add_option("--" + prefix + "window", s.windowLength,
                    "Formants: window length in seconds (the Gaussian lasts twice it)")
        ->default_str("0.025");
    command.add_option("--pre-emphasis", s.preEmphasisFrom, "Formants: pre-emphasis from Hz")
        ->default_str("50");
}

void addTrackFormatOption(CLI::App& command, TrackFormat& format) {
    command
        .add_option_function<std::string>(
            "--format",
            [&format](const std::string& name) {
                format = name == "json" ? TrackFormat::kJson : TrackFormat::kCsv;
            },
            "Output format: csv or json")
        ->check(CLI::IsMember({"csv", "json"}))
        ->default_str("csv");
}

}  // namespace prosodb::cli
