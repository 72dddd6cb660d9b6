// app/pipeline/analyse.h: F0, intensity and formants of audio files and of a corpus's bundles,
// stored as tracks "f0", "intensity", "fm" and "bw" with the algorithm and settings that made them.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "db/corpus.h"
#include "dsp/formant.h"
#include "dsp/intensity.h"
#include "dsp/pitch.h"
#include "dsp/sound.h"
#include "schema/session.h"
#include "schema/track.h"

namespace prosodb::pipeline {

// Reads any audio file libsndfile reads; fails as importers::readAudio does (kIo, kParse).
dsp::Sound loadSound(const std::filesystem::path& file);
// A bundle's audio from its media file, or from its embedded bytes when `file` is empty (they
// go through a private temporary copy, since libsndfile reads files; `bytes` is emptied). Safe
// on worker threads: it touches no corpus. Fails as loadSound does.
dsp::Sound loadMediaSound(const std::filesystem::path& file,
                          std::vector<std::uint8_t>& bytes,
                          schema::RowId bundleId);

// The analyses as stored tracks: "f0" (Hz, 0 = unvoiced; algorithm "praat-ac" or
// "praat-filtered-ac") and "intensity" (dB; algorithm "praat-intensity"), one column,
// startTime = the first frame's centre, frameRate = 1 / time step.
schema::Track f0Track(const dsp::PitchTrack& pitch, const dsp::PitchSettings& settings);
schema::Track intensityTrack(const dsp::IntensityTrack& intensity,
                             const dsp::IntensitySettings& settings);

// Formants as emuR's forest stores them: "fm" (Hz) and "bw" (Hz), one column per formant
// (F1 first; FormantTrack::maxFormants columns, 5 by Praat's default), algorithm "praat-burg".
// A formant a frame does not have is NaN (emuR's forest writes 0 there).
schema::Track fmTrack(const dsp::FormantTrack& formants, const dsp::FormantSettings& settings);
schema::Track bwTrack(const dsp::FormantTrack& formants, const dsp::FormantSettings& settings);

// A speaker's sex from its metadata (a JSON object): "sex" (or "gender") m, male, man, M … is
// kMale; f, female, woman, w … is kFemale; anything else, or metadata that is not JSON, kUnknown.
enum class SpeakerSex { kUnknown, kMale, kFemale };
SpeakerSex speakerSex(const std::string& metadataJson);

// Praat's advice per sex: formant ceiling 5000 Hz (male) or 5500 Hz (female); pitch range
// 75–300 Hz (male) or 100–500 Hz (female). nullopt for kUnknown.
struct SpeakerDefaults {
    double formantCeiling = 5500.0;  // Hz.
    double pitchFloor = 75.0;        // Hz.
    double pitchCeiling = 600.0;     // Hz.
};
std::optional<SpeakerDefaults> speakerDefaults(SpeakerSex sex);

struct AnalyseOptions {
    bool f0 = true;
    bool intensity = true;
    bool formants = false;  // Tracks "fm" and "bw", stored and kept up to date together.
    // An fm or bw track made otherwise (an emuDB's imported forest formants) is replaced only
    // when this is set; else analyseCorpus fails (kInvalidArgument) naming it.
    bool replaceOtherFormants = false;
    // A track with hand corrections (db/track_editor.h) that other settings would replace is
    // replaced, corrections and all, only when this is set (`analyse --force`); else
    // analyseCorpus fails (kInvalidArgument) naming it. Up-to-date tracks keep their corrections.
    bool replaceCorrected = false;
    dsp::PitchSettings pitch;
    dsp::IntensitySettings intensitySettings;
    dsp::FormantSettings formantSettings;
    std::string bundlePattern;  // ECMAScript regex searched in "session/bundle"; empty = all.
    int jobs = 1;               // Bundles analysed at once, >= 1.
    // Per speaker of known sex (speakerSex of its metadata), speakerDefaults replace
    // formantSettings.ceiling unless formantCeilingGiven, and pitch.pitchFloor and
    // pitch.pitchCeiling unless pitchRangeGiven. Others keep the settings above.
    bool speakerSettings = true;
    bool formantCeilingGiven = false;
    bool pitchRangeGiven = false;
};

// The settings one speaker's bundles were analysed with.
struct SpeakerAnalysis {
    std::string speaker;  // kNoSpeaker-like "(no speaker)" for sessions without one.
    SpeakerSex sex = SpeakerSex::kUnknown;
    std::size_t bundles = 0;  // Matched bundles of the speaker.
    double formantCeiling = 0.0, pitchFloor = 0.0, pitchCeiling = 0.0;  // Hz.
    std::string from;  // Where they came from, e.g. "sex m", "options", "options (sex unknown)".
};

struct AnalyseReport {
    std::size_t bundles = 0;    // Bundles matched.
    std::size_t written = 0;    // Tracks stored (new or replacing other settings).
    std::size_t unchanged = 0;  // Tracks already there with the same algorithm and settings.
    std::vector<SpeakerAnalysis> speakers;  // By speaker name.
};

// (done, total, "session/bundle"), called from the calling thread.
using AnalyseProgress = std::function<void(std::size_t, std::size_t, const std::string&)>;

// Analyses every matching bundle's audio (a file beside the corpus, or embedded) and stores
// the tracks in one transaction: any failure (missing or changed media, an unreadable file,
// a bundle too short for the window, a bad regex, an fm or bw track made otherwise without
// replaceOtherFormants: kInvalidArgument) leaves the corpus as it was. A track with the same
// algorithm and settings is left alone; one with other settings is replaced.
AnalyseReport analyseCorpus(db::Corpus& corpus,
                            const AnalyseOptions& options,
                            const AnalyseProgress& progress = {});

}  // namespace prosodb::pipeline
