// app/pipeline/aligner_annotation.h: other aligners' output (MFA and WebMAUS TextGrids, BAS
// Partitur files) as the thesis hierarchy, stress and syllables from the CMU dictionary.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "importers/cmu_dictionary.h"
#include "importers/partitur.h"
#include "importers/textgrid.h"
#include "schema/hierarchy.h"

namespace prosodb::pipeline {

enum class PhoneAlphabet {
    kArpabet,  // MFA's English ARPA models: "AH0", "B".
    kSampa,    // WebMAUS: English SAMPA ("@", "aI", "tS"), "<p:>" for pauses.
};

struct TimedLabel {
    std::string text;
    double start = 0.0;  // Seconds.
    double end = 0.0;
};

// An aligner's words and phones. Pauses are phones without a word: empty, "sil", "sp" and
// "<p:>" intervals; gaps between intervals are pauses too.
struct AlignerTranscript {
    std::vector<TimedLabel> words;
    std::vector<TimedLabel> phones;
    PhoneAlphabet alphabet = PhoneAlphabet::kArpabet;
    std::string wordTier;  // Where they came from, for messages ("words", "ORT-MAU", "ORT").
    std::string phoneTier;
};

// The grid's aligner tiers: MFA's "words" and "phones" (or "SPEAKER - words" and "SPEAKER -
// phones" when there is one speaker), WebMAUS's "ORT-MAU" (or "ORT") and "MAU"; nullopt when
// it has no such pair. The alphabet is ARPAbet when every phone that is not a pause parses as
// ARPAbet with stress, else SAMPA.
std::optional<AlignerTranscript> alignerTranscript(const importers::TextGrid& grid);
// A Partitur file's ORT words timed by their MAU phones (SAMPA).
AlignerTranscript alignerTranscript(const importers::PartiturFile& file);

// The thesis hierarchy of a recording of `samples` at `rate` Hz: Utterance (the words joined),
// one Phrase, Word (the word in lower case, Text as written), Syllable ("S" when stressed, else
// "W"), Phoneme (ARPAbet with stress), Phonetic (the aligner's phones as written, pauses as
// "pau", from floor(start * rate)). Stress and syllables: the dictionary pronunciation whose
// phones (without stress) are the aligner's; else the aligner's own stress digits (ARPAbet), or
// the first pronunciation's stress vowel by vowel when the vowel counts agree, else stress on
// the first vowel; syllables by the maximal-onset rule. kParse naming `where` and the phone for
// a SAMPA phone with no ARPAbet counterpart, a phone of a word outside that word's time, or a
// phone shorter than one sample.
schema::Annotation alignerAnnotation(const AlignerTranscript& transcript,
                                     double rate,
                                     std::int64_t samples,
                                     const importers::CmuDictionary& dictionary,
                                     const std::string& where);

// English SAMPA (as WebMAUS's English models write it, Australian and American) in ARPAbet
// without stress ("aI" -> "AY"); nullopt for a symbol it has no counterpart for.
std::optional<std::string> sampaToArpabet(const std::string& sampa);

}  // namespace prosodb::pipeline
