// dsp/hmm_aligner_grids.cpp: alignHmm: the sound's features, the adaptation to it, and the
// alignments on shifted frame grids merged.
#include <algorithm>
#include <cmath>

#include "dsp/hmm_aligner.h"
#include "dsp/sphinx_features.h"

namespace prosodb::dsp {

namespace {

// The alignments of one sound on several grids merged: each phone's start and end averaged,
// silences kept where the first alignment has them and they keep a positive length.
HmmAlignment alignMergeGrids(const std::vector<HmmAlignment>& runs, double endTime) {
    const HmmAlignment& primary = runs.front();
    struct PhoneSpan {
        double start = 0.0, end = 0.0;
    };
    std::vector<PhoneSpan> mean;
    for (const HmmAlignment& run : runs) {
        std::size_t i = 0;
        for (const AlignedSegment& seg : run.segments) {
            if (seg.word < 0) continue;
            if (mean.size() <= i) mean.resize(i + 1);
            mean[i].start += seg.start / static_cast<double>(runs.size());
            mean[i].end += seg.end / static_cast<double>(runs.size());
            ++i;
        }
    }
    HmmAlignment out;
    out.logLikelihood = primary.logLikelihood;
    out.frames = primary.frames;
    std::size_t phone = 0;
    const AlignedSegment* pendingSilence = nullptr;
    for (const AlignedSegment& seg : primary.segments) {
        if (seg.word < 0) {
            pendingSilence = &seg;
            continue;
        }
        const double previousEnd = phone == 0 ? 0.0 : mean[phone - 1].end;
        double start = mean[phone].start;
        if (pendingSilence != nullptr && previousEnd < start) {
            AlignedSegment silence = *pendingSilence;
            silence.start = previousEnd;
            silence.end = start;
            if (!out.segments.empty()) out.segments.back().end = previousEnd;
            out.segments.push_back(silence);
        } else {
            start = phone == 0 ? 0.0 : 0.5 * (previousEnd + start);
            if (!out.segments.empty()) out.segments.back().end = start;
        }
        pendingSilence = nullptr;
        AlignedSegment merged = seg;
        merged.start = out.segments.empty() ? 0.0 : start;
        out.segments.push_back(merged);
        ++phone;
    }
    const double lastEnd = mean.empty() ? endTime : mean.back().end;
    if (pendingSilence != nullptr && lastEnd < endTime) {
        out.segments.back().end = lastEnd;
        AlignedSegment silence = *pendingSilence;
        silence.start = lastEnd;
        out.segments.push_back(silence);
    }
    out.segments.back().end = endTime;
    return out;
}

}  // namespace

HmmAlignment alignHmm(const schema::AcousticModel& model,
                      const Sound& sound16k,
                      const std::vector<AlignmentWord>& words,
                      const HmmAlignSettings& settings,
                      const SpeakerAdaptation* speaker) {
    const FeatureMatrix features = computeSphinxFeatures(sound16k, model.frontEnd);
    SpeakerAdaptation own;
    if (speaker == nullptr && settings.adaptationPasses > 0) {
        own = adaptHmmSpeaker(model, {{&features, sound16k.endTime(), words}}, settings);
        speaker = &own;
    }
    HmmAlignment primary =
        alignHmmFeatures(model, features, sound16k.endTime(), words, settings, speaker);
    const int grids = std::clamp(settings.gridOffsets, 1, 10);
    if (grids == 1 || sound16k.channels() == 0) return primary;
    std::vector<HmmAlignment> runs = {std::move(primary)};
    const double shift = sound16k.rateHz() / model.frontEnd.frameRateHz;
    const auto x = sound16k.channel(0);
    for (int k = 1; k < grids; ++k) {
        const auto skip = static_cast<std::size_t>(std::lround(shift * k / grids));
        if (skip >= x.size()) break;
        const Sound shifted(
            std::vector<double>(x.begin() + static_cast<std::ptrdiff_t>(skip), x.end()), 1,
            sound16k.rateHz(),
            sound16k.firstSampleTime() + static_cast<double>(skip) / sound16k.rateHz(),
            sound16k.endTime());
        try {
            runs.push_back(alignHmmFeatures(model, computeSphinxFeatures(shifted, model.frontEnd),
                                            sound16k.endTime(), words, settings, speaker));
        } catch (const schema::Error&) {
            break;  // A grid one frame short of the phones' minimum: refine with the others.
        }
    }
    return alignMergeGrids(runs, sound16k.endTime());
}

}  // namespace prosodb::dsp
