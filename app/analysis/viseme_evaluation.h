// app/analysis/viseme_evaluation.h: leave-one-word-out evaluation of a viseme library: held-out
// words predicted through the coarticulation model and the rig.
#pragma once

#include <array>
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "app/analysis/viseme_library.h"

namespace prosodb::analysis {

// Which library group predicts a held-out vowel: its own stress (the normal case), or the
// other stress (0 → 1, 1 and 2 → 0), to measure what stress is worth. Only meaningful with a
// grouping by stress; consonants (no digit) always use their own group.
enum class StressChoice { kMatching, kOpposite };

struct VisemeEvaluationOptions {
    StressChoice stress = StressChoice::kMatching;
    // The viseme-target table that gives dominance, rest, silences and the scalings the
    // library does not measure (the CLI loads the shipped one, see loadVisemeTargets).
    fitting::VisemeTable targets;
    std::string targetsName = "default";  // Where `targets` came from, for the description.
};

// Squared-error sums over the compared frames, and their RMS.
struct PredictionError {
    std::size_t frames = 0;  // Frames with all 19 fitted values.
    std::array<double, fitting::kRigParameters> parameterRms{};  // Per parameter, its units.
    double parameterRmsAll = 0.0;   // Over frames and all 19 parameters.
    std::size_t markerSamples = 0;  // (frame, marker) pairs measured.
    double markerRmsMm = 0.0;       // Prediction vs measured markers, mm.
    double fitMarkerRmsMm = 0.0;    // Fitted parameters vs measured: the floor.

    // Accumulators behind the RMS values (finish() turns them into the RMS fields).
    std::array<double, fitting::kRigParameters> sumSq{};
    double markerSumSq = 0.0;
    double fitMarkerSumSq = 0.0;
    void add(const PredictionError& other);
    void finish();
};

struct WordEvaluation {
    std::string word;          // The word's text (grouping key across bundles).
    std::size_t tokens = 0;    // Its items in the corpus that were predicted.
    std::size_t segments = 0;  // Their phonemes.
    // Phonemes predicted without their own library group: from the phoneme pooled over
    // stress and condition, or from the targets table (or rest when it lacks them too).
    std::size_t pooledFallbacks = 0;
    std::size_t tableFallbacks = 0;
    std::size_t hitsLeftOut = 0;  // Library hits that belonged to this word.
    PredictionError error;
};

struct PhonemeEvaluation {
    std::string key;  // The held-out segment's group key ("AH1").
    std::size_t segments = 0;
    PredictionError error;
};

struct VisemeEvaluation {
    VisemeGrouping grouping = VisemeGrouping::kPhoneme;
    StressChoice stress = StressChoice::kMatching;
    std::string compared;  // What was compared, in words (frames, markers, units).
    std::vector<std::string>
        markers;  // The rig markers the marker errors are over (first fit's rig).
    std::vector<WordEvaluation> words;        // By word.
    std::vector<PhonemeEvaluation> phonemes;  // By key.
    PredictionError overall;
    std::size_t hitsWithoutWord = 0;  // Hits with no word (in every library, never predicted).
};

// Leave one word out: for each word text, the library is rebuilt (summariseVisemeHits) from the
// hits of every other word, turned into a table (visemeTableFromLibrary), and each token of the
// word is predicted from its bundle's phoneme timings on the hits' level (neighbouring words'
// phonemes as context, silences at rest) by fitting::Coarticulation at the frames of the fit,
// clamped to the fit's rig bounds, and rendered through that rig. The prediction is compared
// with the fitted parameters and with the take's measured markers (mapped into the rig frame by
// the fit's calibration), frame by frame within the word (emuR's frame rule). kInvalidArgument
// when the corpus has no options.wordLevel level or no hit has a word; the errors of
// buildVisemeLibrary otherwise.
VisemeEvaluation evaluateVisemeLibrary(const std::filesystem::path& corpusFile,
                                       const VisemeLibraryOptions& library,
                                       const VisemeEvaluationOptions& options = {});

}  // namespace prosodb::analysis
