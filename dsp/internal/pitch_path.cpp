// dsp/internal/pitch_path.cpp: Praat's Pitch_pathFinder (fon/Pitch.cpp), a Viterbi search that
// maximises candidate strengths minus octave-jump and voicing-change costs.
#include "dsp/internal/pitch_path.h"

#include <cmath>
#include <vector>

namespace prosodb::dsp::pitch_detail {

void findPath(const CandidateTable& table,
              double timeStep,
              double ceiling,
              const PitchSettings& settings,
              PitchTrack& track) {
    const std::size_t frames = table.count.size();
    const auto stride = static_cast<std::size_t>(table.stride);
    track.frequency.assign(frames, 0.0);
    track.strength.assign(frames, 0.0);
    if (frames == 0) return;
    // Praat's costs are per 10 ms; a finer time step would otherwise make jumps cheaper.
    const double timeStepCorrection = 0.01 / timeStep;
    const double octaveJumpCost = settings.octaveJumpCost * timeStepCorrection;
    const double voicedUnvoicedCost = settings.voicedUnvoicedCost * timeStepCorrection;
    auto voiced = [ceiling](double f) { return f > 0.0 && f < ceiling; };

    std::vector<double> delta(frames * stride);
    std::vector<int> psi(frames * stride, 0);
    // log2 of each voiced candidate's frequency, so that an octave jump is a difference rather
    // than a logarithm per pair of candidates (Praat's log2(f1 / f2), equal to the last bits).
    std::vector<double> octave(frames * stride, 0.0);
    for (std::size_t i = 0; i < frames; ++i)
        for (int c = 0; c < table.count[i]; ++c) {
            const double f = table.candidates[i * stride + static_cast<std::size_t>(c)].frequency;
            if (voiced(f)) octave[i * stride + static_cast<std::size_t>(c)] = std::log2(f);
        }
    for (std::size_t i = 0; i < frames; ++i) {
        double unvoicedStrength =
            settings.silenceThreshold <= 0.0
                ? 0.0
                : 2.0 - table.intensity[i] /
                            (settings.silenceThreshold / (1.0 + settings.voicingThreshold));
        unvoicedStrength = settings.voicingThreshold + std::max(0.0, unvoicedStrength);
        for (int c = 0; c < table.count[i]; ++c) {
            const Candidate& cand = table.candidates[i * stride + static_cast<std::size_t>(c)];
            const bool isVoiced = voiced(cand.frequency);
            delta[i * stride + static_cast<std::size_t>(c)] =
                isVoiced ? cand.strength - settings.octaveCost * std::log2(ceiling / cand.frequency)
                         : unvoicedStrength;
        }
    }
    for (std::size_t i = 1; i < frames; ++i) {
        const Candidate* prev = &table.candidates[(i - 1) * stride];
        const Candidate* cur = &table.candidates[i * stride];
        const double* prevOctave = &octave[(i - 1) * stride];
        const double* curOctave = &octave[i * stride];
        const double* prevDelta = &delta[(i - 1) * stride];
        double* curDelta = &delta[i * stride];
        for (int c2 = 0; c2 < table.count[i]; ++c2) {
            const double f2 = cur[c2].frequency;
            const bool currentVoiced = voiced(f2);
            double maximum = -1e30;
            int place = 0;
            for (int c1 = 0; c1 < table.count[i - 1]; ++c1) {
                const double f1 = prev[c1].frequency;
                const bool previousVoiced = voiced(f1);
                double transitionCost;
                if (previousVoiced != currentVoiced)
                    transitionCost = voicedUnvoicedCost;
                else if (!currentVoiced)
                    transitionCost = 0.0;
                else
                    transitionCost = octaveJumpCost * std::fabs(prevOctave[c1] - curOctave[c2]);
                const double value = prevDelta[c1] - transitionCost + curDelta[c2];
                if (value > maximum) {
                    maximum = value;
                    place = c1;
                }
            }
            curDelta[c2] = maximum;
            psi[i * stride + static_cast<std::size_t>(c2)] = place;
        }
    }
    int place = 0;
    double maximum = delta[(frames - 1) * stride];
    for (int c = 1; c < table.count[frames - 1]; ++c)
        if (delta[(frames - 1) * stride + static_cast<std::size_t>(c)] > maximum) {
            maximum = delta[(frames - 1) * stride + static_cast<std::size_t>(c)];
            place = c;
        }
    for (std::size_t i = frames; i-- > 0;) {
        const Candidate& winner = table.candidates[i * stride + static_cast<std::size_t>(place)];
        if (voiced(winner.frequency)) {
            track.frequency[i] = winner.frequency;
            track.strength[i] = winner.strength;
        }
        place = psi[i * stride + static_cast<std::size_t>(place)];
    }
}

}  // namespace prosodb::dsp::pitch_detail
