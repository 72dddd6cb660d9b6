// dsp/hmm_aligner_speaker.cpp: the passes of unsupervised speaker adaptation (align, adapt,
// align again) over one speaker's utterances.
#include <fmt/format.h>

#include "dsp/hmm_aligner.h"
#include "dsp/sphinx_features.h"

namespace prosodb::dsp {

SpeakerAdaptation adaptHmmSpeaker(const schema::AcousticModel& model,
                                  const std::vector<SpeakerUtterance>& utterances,
                                  const HmmAlignSettings& settings,
                                  int* skipped) {
    SpeakerAdaptation adaptation;
    // The passes need only the frames' senones: no boundary confidences (a window of 0).
    HmmAlignSettings passSettings = settings;
    passSettings.confidenceWindow = 0;
    int failed = 0;
    for (int pass = 0; pass < settings.adaptationPasses; ++pass) {
        std::vector<AdaptationFrames> frames;
        failed = 0;
        for (const SpeakerUtterance& u : utterances) {
            try {
                HmmAlignment a = alignHmmFeatures(model, *u.features, u.endTime, u.words,
                                                  passSettings, &adaptation);
                frames.push_back({u.features, std::move(a.frameSenones)});
            } catch (const schema::Error&) {
                ++failed;  // Its own alignment reports why; the others still adapt.
            }
        }
        if (frames.empty()) break;
        adaptation = adaptSpeaker(model, frames, settings.adaptation, &adaptation);
    }
    if (skipped != nullptr) *skipped = failed;
    return adaptation;
}

std::vector<HmmAlignment> alignHmmSpeaker(const schema::AcousticModel& model,
                                          const std::vector<Sound>& sounds16k,
                                          const std::vector<std::vector<AlignmentWord>>& words,
                                          const HmmAlignSettings& settings) {
    if (sounds16k.size() != words.size())
        throw schema::Error(
            schema::ErrorKind::kInvalidArgument, "speaker alignment",
            fmt::format("{} sounds but {} word lists", sounds16k.size(), words.size()));
    std::vector<FeatureMatrix> features;
    features.reserve(sounds16k.size());
    for (const Sound& sound : sounds16k)
        features.push_back(computeSphinxFeatures(sound, model.frontEnd));
    std::vector<SpeakerUtterance> utterances;
    for (std::size_t i = 0; i < sounds16k.size(); ++i)
        utterances.push_back({&features[i], sounds16k[i].endTime(), words[i]});
    const SpeakerAdaptation adaptation = adaptHmmSpeaker(model, utterances, settings);
    std::vector<HmmAlignment> out;
    for (std::size_t i = 0; i < sounds16k.size(); ++i)
        out.push_back(alignHmm(model, sounds16k[i], words[i], settings, &adaptation));
    return out;
}

}  // namespace prosodb::dsp
