// app/pipeline/utterance_alignment.cpp: the aligners' segments mapped back onto Festival's.
#include "app/pipeline/utterance_alignment.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "app/pipeline/analyse.h"
#include "dsp/dtw.h"
#include "dsp/hmm_aligner.h"
#include "dsp/intensity.h"
#include "dsp/resample.h"
#include "dsp/sphinx_features.h"
#include "schema/error.h"

namespace prosodb::pipeline {

using importers::FestivalSegment;
using importers::FestivalUtterance;
using schema::Error;
using schema::ErrorKind;

namespace {

constexpr double kAlignRateHz = 16000.0;
constexpr double kMinSegmentSeconds = 0.010;

dsp::Sound atAlignRate(const dsp::Sound& sound) {
    const dsp::Sound mono =
        sound.channels() == 1
            ? sound
            : dsp::Sound(std::vector<double>(sound.channel(0).begin(), sound.channel(0).end()),
                         sound.rateHz());
    if (std::fabs(mono.rateHz() - kAlignRateHz) < 1e-6) return mono;
    return dsp::resample(mono, kAlignRateHz);
}

// The en-us model's front end (its feat.params), for DTW when no model is at hand.
schema::AcousticFrontEnd dtwFrontEnd() {
    schema::AcousticFrontEnd fe;
    fe.lowerHz = 130;
    fe.upperHz = 6800;
    fe.filters = 25;
    fe.transform = "dct";
    fe.lifter = 22;
    return fe;
}

FestivalUtterance retimedShell(const FestivalUtterance& u, const dsp::Sound& recording) {
    FestivalUtterance out = u;
    out.sampleRate = recording.rateHz();
    out.samples = recording.frames();
    out.segments.clear();
    return out;
}

// Ends strictly increasing by at least kMinSegmentSeconds, the last at the recording's end.
void keepSegmentsApart(std::vector<FestivalSegment>& segments, double duration) {
    const auto n = static_cast<double>(segments.size());
    if (duration < n * kMinSegmentSeconds) {
        throw Error(ErrorKind::kInvalidArgument, "segment",
                    fmt::format("the recording's {:.3f} s cannot hold {} segments of {} ms",
                                duration, segments.size(), kMinSegmentSeconds * 1000));
    }
    double previous = 0.0;
    for (FestivalSegment& s : segments) {
        s.end = std::max(s.end, previous + kMinSegmentSeconds);
        previous = s.end;
    }
    double next = duration;
    for (auto it = segments.rbegin(); it != segments.rend(); ++it) {
        it->end = std::min(it->end, next);
        next = it->end - kMinSegmentSeconds;
    }
    segments.back().end = duration;
}

RetimedUtterance retimeByHmm(const FestivalUtterance& u,
                             const dsp::Sound& recording,
                             const schema::AcousticModel& model) {
    // The words' phones, and for each non-pause segment how many of them it spans.
    std::vector<dsp::AlignmentWord> words;
    std::vector<std::ptrdiff_t> lastWord;
    for (const FestivalSegment& seg : u.segments) {
        if (seg.syllable < 0) continue;
        const std::size_t w = u.syllables[static_cast<std::size_t>(seg.syllable)].word;
        if (lastWord.empty() || lastWord.back() != static_cast<std::ptrdiff_t>(w)) {
            words.emplace_back();
            lastWord.push_back(static_cast<std::ptrdiff_t>(w));
        }
        for (const importers::ArpabetPhone& p : seg.phonemes) {
            words.back().phones.emplace_back(
                importers::arpabetPhonemes()[static_cast<std::size_t>(p.phoneme)]);
        }
    }
    if (words.empty())
        throw Error(ErrorKind::kInvalidArgument, "segment", "the prompt has no phones to align");
    const dsp::HmmAlignment alignment = dsp::alignHmm(model, atAlignRate(recording), words);

    RetimedUtterance out{retimedShell(u, recording), {}};
    std::size_t next = 0;      // The next non-pause Festival segment.
    std::size_t consumed = 0;  // Its phones aligned so far.
    std::optional<double> firstConfidence;
    const auto advanceToPhone = [&] {
        while (next < u.segments.size() && u.segments[next].syllable < 0) ++next;
    };
    advanceToPhone();
    for (const dsp::AlignedSegment& a : alignment.segments) {
        const std::optional<double> confidence = out.utterance.segments.empty() && consumed == 0
                                                     ? std::nullopt
                                                     : std::optional(a.startConfidence);
        if (a.word < 0) {
            FestivalSegment pause;
            pause.name = "pau";
            pause.end = a.end;
            out.utterance.segments.push_back(pause);
            out.startConfidence.push_back(confidence);
            continue;
        }
        if (next >= u.segments.size())
            throw Error(ErrorKind::kInvalidArgument, "segment",
                        "the aligner returned extra phones");
        if (consumed == 0) firstConfidence = confidence;
        if (++consumed < u.segments[next].phonemes.size()) continue;
        FestivalSegment seg = u.segments[next];
        seg.end = a.end;
        out.utterance.segments.push_back(seg);
        out.startConfidence.push_back(firstConfidence);
        consumed = 0;
        ++next;
        advanceToPhone();
    }
    if (next < u.segments.size())
        throw Error(ErrorKind::kInvalidArgument, "segment", "the aligner left phones out");
    keepSegmentsApart(out.utterance.segments, recording.duration());
    return out;
}

RetimedUtterance retimeByDtw(const FestivalUtterance& u,
                             const dsp::Sound& recording,
                             const schema::AcousticModel* model,
                             const std::filesystem::path& festivalWave) {
    if (u.segments.empty())
        throw Error(ErrorKind::kInvalidArgument, "segment", "the prompt has no segments");
    const schema::AcousticFrontEnd frontEnd = model ? model->frontEnd : dtwFrontEnd();
    const dsp::FeatureMatrix reference =
        dsp::computeSphinxFeatures(atAlignRate(loadSound(festivalWave)), frontEnd);
    const dsp::FeatureMatrix query = dsp::computeSphinxFeatures(atAlignRate(recording), frontEnd);
    if (reference.frames == 0 || query.frames == 0)
        throw Error(ErrorKind::kInvalidArgument, "segment", "a recording is shorter than a frame");
    const dsp::DtwPath path = dsp::warp(reference, query);

    RetimedUtterance out{retimedShell(u, recording), {}};
    for (std::size_t k = 0; k < u.segments.size(); ++k) {
        FestivalSegment seg = u.segments[k];
        std::optional<double> confidence;
        if (k > 0) {
            const dsp::WarpedBoundary b =
                dsp::warpBoundary(path, reference, query, u.segments[k - 1].end);
            confidence = b.confidence;
        }
        if (k + 1 < u.segments.size())
            seg.end = dsp::warpBoundary(path, reference, query, seg.end).time;
        out.utterance.segments.push_back(seg);
        out.startConfidence.push_back(confidence);
    }
    keepSegmentsApart(out.utterance.segments, recording.duration());
    return out;
}

}  // namespace

void refinePauseEdges(std::vector<FestivalSegment>& segments,
                      const dsp::Sound& recording,
                      double thresholdDb) {
    constexpr double kReach = 0.080;
    dsp::IntensitySettings settings;
    settings.minimumPitch = 400.0;  // A 16 ms window: short enough to find an onset.
    settings.timeStep = 0.002;
    if (recording.duration() < 6.4 / settings.minimumPitch) return;
    const dsp::IntensityTrack intensity = dsp::analyseIntensity(recording, settings);
    if (intensity.db.empty()) return;
    const double loud = *std::max_element(intensity.db.begin(), intensity.db.end()) - thresholdDb;
    const auto time = [&](std::size_t i) {
        return intensity.firstTime + intensity.timeStep * static_cast<double>(i);
    };
    const auto isPause = [&](std::size_t k) { return segments[k].syllable < 0; };
    for (std::size_t k = 0; k + 1 < segments.size(); ++k) {
        const double boundary = segments[k].end;
        const double floor = (k == 0 ? 0.0 : segments[k - 1].end) + kMinSegmentSeconds;
        const double ceiling = segments[k + 1].end - kMinSegmentSeconds;
        if (isPause(k) && !isPause(k + 1)) {
            for (std::size_t i = 0; i < intensity.db.size(); ++i) {
                const double t = time(i);
                if (t < boundary) continue;
                if (t > boundary + kReach || t > ceiling) break;
                if (intensity.db[i] >= loud) {
                    segments[k].end = t;
                    break;
                }
            }
        } else if (!isPause(k) && isPause(k + 1)) {
            for (std::size_t i = intensity.db.size(); i-- > 0;) {
                const double t = time(i);
                if (t > boundary) continue;
                if (t < boundary - kReach || t < floor) break;
                if (intensity.db[i] >= loud) {
                    segments[k].end = t;
                    break;
                }
            }
        }
    }
}

const char* alignerName(AlignerKind kind) {
    return kind == AlignerKind::kHmm ? "hmm" : "dtw";
}

std::optional<AlignerKind> alignerFromName(const std::string& name) {
    if (name == "hmm") return AlignerKind::kHmm;
    if (name == "dtw") return AlignerKind::kDtw;
    return std::nullopt;
}

RetimedUtterance retimeUtterance(const FestivalUtterance& utterance,
                                 const dsp::Sound& recording,
                                 AlignerKind aligner,
                                 const schema::AcousticModel* model,
                                 const std::filesystem::path& festivalWave,
                                 double pauseRefinementDb) {
    if (aligner == AlignerKind::kHmm && !model)
        throw Error(ErrorKind::kInvalidArgument, "segment", "the HMM aligner needs a model");
    RetimedUtterance out = aligner == AlignerKind::kHmm
                               ? retimeByHmm(utterance, recording, *model)
                               : retimeByDtw(utterance, recording, model, festivalWave);
    if (pauseRefinementDb > 0)
        refinePauseEdges(out.utterance.segments, recording, pauseRefinementDb);
    return out;
}

}  // namespace prosodb::pipeline
