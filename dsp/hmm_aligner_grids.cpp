// dsp/hmm_aligner_grids.cpp: alignHmm: the sound's features, the adaptation to it, and the
// alignments on shifted frame grids merged.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>

#include "dsp/hmm_aligner.h"
#include "dsp/internal/senone_scorer.h"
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

// Frames each side of a boundary that judge where it is in the fine-tuning.
constexpr int kFineTuneFrames = 3;

// The sound from `skip` samples on, on the same time axis.
Sound alignSkipped(const Sound& sound, std::size_t skip) {
    const auto x = sound.channel(0);
    return Sound(std::vector<double>(x.begin() + static_cast<std::ptrdiff_t>(skip), x.end()), 1,
                 sound.rateHz(),
                 sound.firstSampleTime() + static_cast<double>(skip) / sound.rateHz(),
                 sound.endTime());
}

// Each boundary between two segments moved within ±settings.fineTuneMs (1 ms steps, each
// segment kept a frame long) to where the frames around it, on the frame grid whose windows
// start there, score best as the left segment's last state before and the right one's first
// state after.
void alignFineTune(const schema::AcousticModel& model,
                   const Sound& sound,
                   const FeatureMatrix& primary,
                   HmmAlignment& a,
                   const HmmAlignSettings& settings,
                   const SpeakerAdaptation* speaker) {
    const int radius = settings.fineTuneMs;
    if (radius <= 0 || a.segments.size() < 2 || sound.channels() == 0) return;
    const double rate = sound.rateHz();
    const double window = std::round(model.frontEnd.windowSeconds * rate) / rate;
    const double step = primary.step;
    const int sub =
        std::max(1, static_cast<int>(std::lround(step * 1000.0)));  // Grids, 1 ms apart.
    std::vector<FeatureMatrix> grids;
    grids.push_back(primary);
    for (int k = 1; k < sub; ++k) {
        const auto skip = static_cast<std::size_t>(std::lround(rate * 0.001 * k));
        if (skip >= sound.channel(0).size()) return;
        grids.push_back(computeSphinxFeatures(alignSkipped(sound, skip), model.frontEnd));
    }
    const float* means =
        speaker != nullptr && !speaker->means.empty() ? speaker->means.data() : nullptr;
    SenoneScorer scorer(model, settings.topN, means);
    const auto windowStart = [&](const FeatureMatrix& f, int j) {
        return f.firstTime - 0.5 * window + j * f.step;
    };
    std::vector<double> moved(a.segments.size(), 0.0);
    for (std::size_t i = 1; i < a.segments.size(); ++i) {
        const double t0 = a.segments[i].start;
        const int f = static_cast<int>(std::lround((t0 - windowStart(primary, 0)) / step));
        if (f < 1 || f >= primary.frames) continue;
        const int sa = a.frameSenones[static_cast<std::size_t>(f - 1)];
        const int sb = a.frameSenones[static_cast<std::size_t>(f)];
        const int lo = std::max(
            -radius, static_cast<int>(std::ceil((a.segments[i - 1].start + step - t0) * 1000.0)));
        const int hi = std::min(
            radius, static_cast<int>(std::floor((a.segments[i].end - step - t0) * 1000.0)));
        // Frames each side that stay inside the two segments as the aligner placed them.
        const int before =
            std::clamp(static_cast<int>(std::floor((t0 - a.segments[i - 1].start) / step + 1e-6)),
                       1, kFineTuneFrames);
        const int after =
            std::clamp(static_cast<int>(std::floor((a.segments[i].end - t0) / step + 1e-6)), 1,
                       kFineTuneFrames);
        double bestScore = -std::numeric_limits<double>::infinity();
        int best = 0;
        for (int d = lo; d <= hi; ++d) {
            const int k = ((d % sub) + sub) % sub;
            const FeatureMatrix& g = grids[static_cast<std::size_t>(k)];
            const double t = t0 + d * 0.001;
            const int j0 = static_cast<int>(std::lround((t - windowStart(g, 0)) / step));
            if (j0 - before < 0 || j0 + after > g.frames) continue;
            double score = 0.0;
            for (int j = j0 - before; j < j0 + after; ++j) {
                scorer.setFrame(g.row(j).data());
                // The evidence for each side, not the frames' likelihoods, which differ from
                // frame to frame and grid to grid by more than the boundary moves them.
                const double ab = static_cast<double>(scorer.score(sa)) - scorer.score(sb);
                score += j < j0 ? ab : -ab;
            }
            if (score > bestScore || (score == bestScore && std::abs(d) < std::abs(best))) {
                bestScore = score;
                best = d;
            }
        }
        moved[i] = best * 0.001;
    }
    for (std::size_t i = 1; i < a.segments.size(); ++i) {
        a.segments[i].start += moved[i];
        a.segments[i - 1].end = a.segments[i].start;
    }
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
    if (grids == 1 || sound16k.channels() == 0) {
        alignFineTune(model, sound16k, features, primary, settings, speaker);
        return primary;
    }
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
