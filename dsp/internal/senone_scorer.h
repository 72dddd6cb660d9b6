// dsp/internal/senone_scorer.h: senone log-likelihoods of feature frames under a Sphinx model,
// computed on demand, top-N Gaussians per codebook as pocketsphinx's PTM scorer does.
#pragma once

#include <cstdint>
#include <vector>

#include "dsp/feature_matrix.h"
#include "schema/acoustic_model.h"

namespace prosodb::dsp {

// Scores one frame at a time. For a frame, each codebook's densities are evaluated once (the
// first time a senone of it is asked for) and its topN best kept per stream; a senone's score is
// Σ over streams of ln Σ over those topN of weight × density, natural log. Features must have the
// model's total stream length; the model (and `means`) must outlive the scorer. `means`, when
// given, replaces the model's Gaussian means (a speaker's adaptation, in their layout).
class SenoneScorer {
public:
    SenoneScorer(const schema::AcousticModel& model, int topN, const float* means = nullptr);

    // Starts frame `row` (model.gaussians.totalLength() values, streams concatenated in
    // frontEnd.subvectors order or contiguously when there are none).
    void setFrame(const float* row);
    float score(int senone);

private:
    void evaluateCodebook(int codebook);

    const schema::AcousticModel& m_model;
    const float* m_means;
    int m_topN;
    int m_streams;
    std::vector<int> m_streamOffsets;  // Of each stream in the gathered vector.
    std::vector<int> m_gather;         // Feature dimension of each gathered value.
    std::vector<float> m_x;            // The frame, gathered by stream.
    std::uint32_t m_stamp = 0;
    std::vector<std::uint32_t> m_codebookStamp;
    std::vector<std::uint32_t> m_senoneStamp;
    std::vector<float> m_senoneScore;
    // Per codebook per stream, topN (density, log value) pairs, best first.
    std::vector<int> m_topDensity;
    std::vector<float> m_topScore;
};

}  // namespace prosodb::dsp
