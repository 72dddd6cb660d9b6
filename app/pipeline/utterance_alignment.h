// app/pipeline/utterance_alignment.h: Festival's utterance of a prompt retimed to a recording of
// it, by the HMM aligner or by DTW against Festival's own rendering.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "dsp/sound.h"
#include "importers/festival_utterance.h"
#include "schema/acoustic_model.h"

namespace prosodb::pipeline {

enum class AlignerKind {
    kHmm,  // Viterbi over CMU Sphinx's US English triphone HMMs (dsp/hmm_aligner.h).
    kDtw,  // The thesis's (Festvox's) way: DTW of the recording against Festival's rendering.
};

// "hmm", "dtw" and back; nullopt for another name.
const char* alignerName(AlignerKind kind);
std::optional<AlignerKind> alignerFromName(const std::string& name);

// How far below the recording's loudest frame speech starts, for the pause refinement (dB).
// 40 dB measured best of 25-40 on the ae recordings and on Festival speech (docs/segmentation.md).
constexpr double kPauseRefinementDb = 40.0;

// The utterance with its segments' end times moved to the recording's (its rate and samples
// the recording's) and a confidence per segment for the boundary at its start (nullopt for
// the first, which starts with the recording).
struct RetimedUtterance {
    importers::FestivalUtterance utterance;
    std::vector<std::optional<double>> startConfidence;  // One per segment.
};

// HMM: the utterance's phones (pauses left out; el, em, en as two phones) aligned with optional
// silences between words; the pauses are the silences the aligner found (Festival's predicted
// ones are dropped), each a "pau" segment. `model` is needed.
// DTW: `festivalWave` (Festival's rendering, whose times the utterance holds) and the recording,
// both at 16 kHz, as Sphinx cepstra with deltas and batch CMN; every segment end carried
// through the warp, pauses as Festival put them; segments kept at least 10 ms long.
// Then, unless `pauseRefinementDb` is 0, each boundary between a pause and speech moves into the
// speech (by at most 80 ms) to the first (or, at the speech's end, the last) frame whose intensity
// (Praat's, 16 ms window, 2 ms step) is within pauseRefinementDb of the recording's loudest: both
// aligners put a pause's edges in the silence, where transcribers put them at the speech.
// Errors: kInvalidArgument for an utterance without phones or a recording shorter than 10 ms
// per segment; the aligner's own (dsp::AlignmentDoesNotConverge when no path fits).
RetimedUtterance retimeUtterance(const importers::FestivalUtterance& utterance,
                                 const dsp::Sound& recording,
                                 AlignerKind aligner,
                                 const schema::AcousticModel* model,
                                 const std::filesystem::path& festivalWave,
                                 double pauseRefinementDb = kPauseRefinementDb);

// The pause refinement of retimeUtterance on segments whose ends are in seconds on the
// recording's axis (pauses: syllable < 0). Does nothing for a recording shorter than 16 ms.
void refinePauseEdges(std::vector<importers::FestivalSegment>& segments,
                      const dsp::Sound& recording,
                      double thresholdDb);

}  // namespace prosodb::pipeline
