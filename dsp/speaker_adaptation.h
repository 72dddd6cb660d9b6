// dsp/speaker_adaptation.h: unsupervised speaker adaptation of a Sphinx model's Gaussian means
// (an MLLR transform per stream, then MAP) from the frames an alignment gave each senone.
#pragma once

#include <vector>

#include "dsp/feature_matrix.h"
#include "schema/acoustic_model.h"

namespace prosodb::dsp {

struct AdaptationSettings {
    // A mean transform μ' = A μ + b per feature stream (MLLR, Leggetter & Woodland 1995): one
    // for the speech codebooks and, with separateSilence, another for the fillers' (silence,
    // noise), whose frames are the recording's background rather than the speaker. A class with
    // fewer than minTransformFrames frames shares the other's transform; with fewer in all, no
    // transform is estimated.
    bool mllr = true;
    bool separateSilence = true;
    int minTransformFrames = 100;
    // Then MAP of each Gaussian's mean (Gauvain & Lee 1994): μ'' = (τ μ' + Σγx) / (τ + Σγ),
    // τ = mapRelevance frames (>= 0; 0 = no MAP). Variances and weights are kept.
    double mapRelevance = 0.0;
};

// A speaker's adapted means, in the layout of model.gaussians.means ([codebook][stream]
// [density][dim]); empty = the model's own. The rest of the model is shared, so that one model
// serves many speakers.
struct SpeakerAdaptation {
    std::vector<float> means;
    int frames = 0;  // Frames the adaptation was estimated from.
};

// One utterance's frames and the senone the alignment put on each (senones.size() ==
// features.frames, each in [0, model.senones)).
struct AdaptationFrames {
    const FeatureMatrix* features = nullptr;
    std::vector<int> senones;
};

// Estimates the adaptation from the utterances' aligned frames. Each frame's Gaussians of its
// senone's codebook share the frame by their posteriors under `current` (nullptr or empty: the
// model's own means); the transform and MAP start from the model's own means, so that passes
// do not compound. Features must have the model's total stream length. kInvalidArgument
// (schema::Error) for a senone count that is not the frame count, a senone out of range or
// features of the wrong width; no frames give an empty adaptation (the model's means).
SpeakerAdaptation adaptSpeaker(const schema::AcousticModel& model,
                               const std::vector<AdaptationFrames>& data,
                               const AdaptationSettings& settings = {},
                               const SpeakerAdaptation* current = nullptr);

// The average per frame of the log-likelihood of each frame under its senone (natural log;
// every density of the codebook, not the aligner's top N), with the adapted means (nullptr:
// the model's). For tests and for judging an adaptation on the data it came from.
double alignedLogLikelihood(const schema::AcousticModel& model,
                            const std::vector<AdaptationFrames>& data,
                            const SpeakerAdaptation* adaptation = nullptr);

}  // namespace prosodb::dsp
