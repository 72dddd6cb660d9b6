// dsp/hmm_aligner.h: forced alignment of a sound to its words' phones by Viterbi over a Sphinx
// acoustic model's triphone HMMs (pocketsphinx-en-us), with optional silences between words.
#pragma once

#include <string>
#include <vector>

#include "dsp/feature_matrix.h"
#include "dsp/sound.h"
#include "dsp/speaker_adaptation.h"
#include "schema/acoustic_model.h"
#include "schema/error.h"

namespace prosodb::dsp {

// One word of the prompt: its phones as the model's CI phones ("DH", "AH"; no stress digits).
struct AlignmentWord {
    std::vector<std::string> phones;  // At least one.
};

struct HmmAlignSettings {
    // An optional silence (the model's SIL) at both ends and between words, left out when the
    // path through it scores worse.
    bool optionalSilence = true;
    // Natural-log penalty added each time an optional silence between words is taken (<= 0).
    double silencePenalty = -5.0;
    // A boundary before frame f is put where f's window starts (f × 10 ms: pocketsphinx's and
    // Kaldi's convention), else half-way between the centres of frames f-1 and f (7.8 ms later
    // at 16 kHz, which measured later than the reference on both the ae and Festival speech).
    bool frameStartBoundaries = true;
    // Boundary refinement: the sound is analysed on this many frame grids, shifted by
    // 10 ms / gridOffsets from each other, each aligned, and every boundary averaged over them
    // (silences and confidences come from the unshifted grid). 1 = one grid, no refinement; the
    // time grows in proportion. alignHmm only (alignHmmFeatures has one grid).
    int gridOffsets = 1;
    // Gaussians kept per codebook and stream: pocketsphinx's -topn is 4; 8 measured 0.2-1.5
    // points better on the ae and Festival boundaries.
    int topN = 8;
    double beam = 400.0;  // Nats below the frame's best state; 0 = no pruning.
    // Confidence of a boundary: the posterior of its being within ±confidenceTolerance frames of
    // where it is, over placements ±confidenceWindow frames, the two neighbouring states' scores
    // scaled by confidenceScale (acoustic scores of neighbouring frames are not independent).
    int confidenceWindow = 5;
    int confidenceTolerance = 1;
    double confidenceScale = 0.1;
    // Unsupervised speaker adaptation: align, adapt the model's means to the aligned frames
    // (dsp/speaker_adaptation.h), align again; this many times (0 = none). alignHmm and
    // alignHmmFeatures adapt to the one utterance they are given; alignHmmSpeaker to all of a
    // speaker's. Each pass costs about one alignment more. 1 measured best (docs/hmm-aligner.md:
    // +4.7, +0.4 and +2.0 points within 20 ms on ae, clean and noisy Festival speech; 2 passes
    // gave back part of it).
    int adaptationPasses = 1;
    AdaptationSettings adaptation;
};

struct AlignedSegment {
    std::string phone;   // The model's CI phone ("AH", "SIL").
    int word = -1;       // Index into the words; -1 for a silence.
    double start = 0.0;  // Seconds on the sound's time axis.
    double end = 0.0;
    double startConfidence = 0.0;  // In [0, 1], of the boundary at start (1 for the first).
};

struct HmmAlignment {
    std::vector<AlignedSegment> segments;  // In time order, covering the whole sound.
    double logLikelihood = 0.0;            // Of the best path, natural log.
    int frames = 0;
    std::vector<int> frameSenones;  // Per frame, the senone of the best path's state.
};

// No path reached the end of the sound: the audio and the phones do not match well enough for
// the beam even when the beam is lifted. Its kind is kInvalidArgument.
class AlignmentDoesNotConverge : public schema::Error {
public:
    using schema::Error::Error;
};

// Aligns `sound` (at the model's rate, 16 kHz for en-us) to the words. Word-position-dependent
// triphones with cross-word context (silence at the ends), backing off to the CI phone when the
// model lacks a triphone. Boundaries fall on 10 ms frames (see frameStartBoundaries); the first
// segment starts at 0 and the last ends at the sound's duration. Errors: kInvalidArgument
// (schema::Error) for no words, a word without phones, a phone the model lacks (the message names
// it and the word), a sound at another rate or shorter than the phones' minimum duration;
// AlignmentDoesNotConverge as above. The model must be one readSphinxModel returned.
// `speaker`, when given, is the speaker's adaptation (adaptHmmSpeaker) and is used as it is:
// settings.adaptationPasses then adds none (an empty one aligns with the model's own means).
HmmAlignment alignHmm(const schema::AcousticModel& model,
                      const Sound& sound16k,
                      const std::vector<AlignmentWord>& words,
                      const HmmAlignSettings& settings = {},
                      const SpeakerAdaptation* speaker = nullptr);

// The same on features already computed (computeSphinxFeatures), for tests and callers that
// align several prompts to one sound. `endTime` is where the last segment ends (seconds).
HmmAlignment alignHmmFeatures(const schema::AcousticModel& model,
                              const FeatureMatrix& features,
                              double endTime,
                              const std::vector<AlignmentWord>& words,
                              const HmmAlignSettings& settings = {},
                              const SpeakerAdaptation* speaker = nullptr);

// One of a speaker's utterances: its features (computeSphinxFeatures), where its sound ends
// (seconds) and its words.
struct SpeakerUtterance {
    const FeatureMatrix* features = nullptr;
    double endTime = 0.0;
    std::vector<AlignmentWord> words;
};

// The speaker's adaptation after settings.adaptationPasses passes over all the utterances
// (each pass aligns every utterance with the adaptation so far and re-estimates it from all
// their aligned frames); empty for 0 passes. An utterance that fails to align (the errors of
// alignHmmFeatures) is left out of the adaptation and counted in `skipped` when given; the
// others still adapt the model.
SpeakerAdaptation adaptHmmSpeaker(const schema::AcousticModel& model,
                                  const std::vector<SpeakerUtterance>& utterances,
                                  const HmmAlignSettings& settings = {},
                                  int* skipped = nullptr);

// A speaker's several sounds (16 kHz) aligned together: adaptHmmSpeaker over all, then each
// aligned with the speaker's adaptation. words[i] are sounds[i]'s. kInvalidArgument when the
// two lists differ in length; otherwise the errors of alignHmm for the first sound that fails.
std::vector<HmmAlignment> alignHmmSpeaker(const schema::AcousticModel& model,
                                          const std::vector<Sound>& sounds16k,
                                          const std::vector<std::vector<AlignmentWord>>& words,
                                          const HmmAlignSettings& settings = {});

}  // namespace prosodb::dsp
