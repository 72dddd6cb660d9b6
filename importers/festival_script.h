// importers/festival_script.h: the Scheme program that has Festival synthesise lines and dump their
// structure.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "importers/cmu_dictionary.h"

namespace prosodb::importers {

// A pronunciation Festival is to use instead of its own (a user lexicon's entry).
struct FestivalLexiconEntry {
    std::string word;  // As Festival's tokeniser gives it: lower case.
    std::vector<CmuSyllable> syllables;
};

// Festival's own speaking-condition controls, applied to every line of a run.
struct FestivalControls {
    // Festival's Duration_Stretch parameter: every segment's duration is multiplied by it
    // (2 = half as fast). In (0.1, 10]; default 1.
    double durationStretch = 1.0;
    // The LR intonation model's target F0 mean and spread (int_lr_params' target_f0_mean and
    // target_f0_std), in Hz; nullopt keeps the voice's (kal_diphone: 105 and 14). Mean in
    // [20, 1000], range in [0, 500]. Voices without that model report it (the dump's "error"
    // record) instead of ignoring the setting.
    std::optional<double> f0Mean;
    std::optional<double> f0Range;
    // Linear factor on the waveform (Festival's utt.wave.rescale); 2 is +6 dB. Festival clips
    // samples that leave 16-bit range. In (0, 100]; default 1.
    double gain = 1.0;
    // A Festival voice name (voice_<name> is called), e.g. "kal_diphone"; empty: Festival's
    // default. Letters, digits and '_' only.
    std::string voice;
    // Entries added to the voice's lexicon (lex.add.entry) before any line is spoken; they take
    // precedence over Festival's CMU lexicon and its letter-to-sound rules.
    std::vector<FestivalLexiconEntry> lexicon;
};

// kInvalidArgument naming the control ("--duration-stretch 0") when one is out of its range.
void validateFestivalControls(const FestivalControls& controls);

struct FestivalLine {
    std::string text;            // One utterance; tabs and control characters become spaces.
    std::filesystem::path wave;  // Where Festival writes its RIFF (16-bit PCM) wave.
};

// A program for `festival --batch` that applies the controls, synthesises each line with
// Festival's text pipeline, saves its wave, and writes the utterance structure to `dump` in the
// format parseFestivalDump reads, ending with "done". When the F0 controls are set but the voice
// has no int_lr_params, the dump holds an "error <what>" record instead and Festival stops.
std::string festivalScript(const std::vector<FestivalLine>& lines,
                           const std::filesystem::path& dump,
                           const FestivalControls& controls);

// A string literal for Festival's Scheme reader: quoted, with '\' and '"' escaped.
std::string schemeString(const std::string& text);

}  // namespace prosodb::importers
