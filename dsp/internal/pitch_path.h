// dsp/internal/pitch_path.h: the candidate table of the pitch analysis and its Viterbi path finder,
// private to dsp.
#pragma once

#include <vector>

#include "dsp/pitch.h"

namespace prosodb::dsp::pitch_detail {

struct Candidate {
    double frequency = 0.0;  // Hz; 0 = the unvoiced candidate.
    double strength = 0.0;
};

// Candidates per frame, fixed stride, as the path finder reads them.
struct CandidateTable {
    int stride = 0;                     // = maximum candidates per frame.
    std::vector<int> count;             // Per frame, >= 1 (the unvoiced candidate is always first).
    std::vector<Candidate> candidates;  // frames × stride.
    std::vector<double> intensity;      // Per frame: local peak / global peak, [0, 1].
};

// Praat's Pitch_pathFinder: Viterbi over the candidates; fills frequency/strength.
void findPath(const CandidateTable& table,
              double timeStep,
              double ceiling,
              const PitchSettings& settings,
              PitchTrack& track);

}  // namespace prosodb::dsp::pitch_detail
