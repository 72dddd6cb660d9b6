// app/analysis/vowel_space.h: F1 and F2 of a query's segments from the fm track, grouped (by
// phoneme, phoneme and stress, condition or speaker) with their means, sds and ellipses.
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "app/analysis/speaker_normalisation.h"
#include "app/analysis/track_source.h"
#include "db/corpus.h"
#include "db/eql/result.h"

namespace prosodb::analysis {

enum class VowelGrouping {
    kPhoneme,        // The label without a trailing ARPAbet stress digit (AH1 -> AH).
    kPhonemeStress,  // The label as it is (AH0, AH1).
    kCondition,      // The session's condition (normal, loud, ...).
    kSpeaker,        // The session's speaker (kNoSpeaker when it has none).
};
enum class VowelMeasure { kMid, kMean };  // At the temporal midpoint, or the segment's mean.

struct VowelOptions {
    VowelGrouping grouping = VowelGrouping::kPhoneme;
    VowelMeasure at = VowelMeasure::kMid;
    // kNone (Hz), kBark, kLobanov or kNearey; F0's normalisations are kInvalidArgument.
    Normalisation normalisation = Normalisation::kNone;
    std::string track = "fm";  // Columns 0 and 1 are F1 and F2 in Hz.
};

struct VowelToken {
    std::size_t row = 0;  // Index into the result list.
    std::string group;
    double f1 = 0.0, f2 = 0.0;  // In the unit of VowelSpace.
};

struct VowelGroup {
    std::string label;
    std::size_t n = 0;
    double meanF1 = 0.0, meanF2 = 0.0;
    double sdF1 = 0.0, sdF2 = 0.0;  // Sample sds (n − 1); NaN when n < 2.
    double covariance = 0.0;        // Sample covariance of F1 and F2; NaN when n < 2.
};

// An ellipse in the (F2, F1) plane: centre, semi-axes (>= 0) and the angle of the first axis
// from the F2 axis, radians.
struct Ellipse {
    double centreF2 = 0.0, centreF1 = 0.0;
    double semiAxis1 = 0.0, semiAxis2 = 0.0;
    double angle = 0.0;
};

struct VowelSpace {
    std::string unit;  // "Hz", "Bark", "z" or "ln".
    Normalisation normalisation = Normalisation::kNone;
    VowelOptions options;
    std::vector<VowelToken> tokens;   // In row order.
    std::vector<VowelGroup> groups;   // Sorted by label.
    std::vector<std::size_t> missed;  // Rows without times, or without F1 or F2 there.
    // The hand-corrected tracks the source has read (TrackSource::correctedTracks).
    std::vector<std::string> correctedTracks;
};

// The tokens and groups of `rows`: each SEGMENT row's F1 and F2 (track columns 0 and 1)
// linearly interpolated at its midpoint (kMid) or averaged over its frames (kMean, frames
// where the formant is missing left out; each frame normalised first). kInvalidArgument for an
// F0 normalisation or a track with fewer than two columns; TrackSource's errors propagate.
VowelSpace measureVowels(db::Corpus& corpus,
                         TrackSource& source,
                         const db::eql::ResultList& rows,
                         const VowelOptions& options);

// Groups tokens by VowelToken::group, sorted by label.
std::vector<VowelGroup> groupStatistics(std::span<const VowelToken> tokens);

// The ellipse of the group's covariance scaled by k: k = 2 gives the 2-sd ellipse (an axis
// is 2 sd of the data along it). Axes 0 when n < 2.
Ellipse sdEllipse(const VowelGroup& group, double k = 2.0);
// The 95 % confidence ellipse of the mean: the covariance / n scaled by the chi-square
// quantile with 2 degrees of freedom (5.991; a large-sample approximation of Hotelling's T²).
Ellipse confidenceEllipse(const VowelGroup& group);

// A group label from a result label: kPhoneme strips one trailing digit 0..2.
std::string vowelGroupLabel(VowelGrouping grouping, const std::string& label);

}  // namespace prosodb::analysis
