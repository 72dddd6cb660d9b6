// dsp/internal/senone_scorer.cpp: Gaussian densities per codebook, top-N, mixture log-sums.
#include "dsp/internal/senone_scorer.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "schema/error.h"

namespace prosodb::dsp {

SenoneScorer::SenoneScorer(const schema::AcousticModel& model, int topN, const float* means)
    : m_model(model),
      m_means(means != nullptr ? means : model.gaussians.means.data()),
      m_topN(std::clamp(topN, 1, std::clamp(model.gaussians.densities, 1, 64))),
      m_streams(model.gaussians.streams()) {
    const auto& fe = model.frontEnd;
    int offset = 0;
    for (int s = 0; s < m_streams; ++s) {
        m_streamOffsets.push_back(offset);
        const int length = model.gaussians.streamLengths[static_cast<std::size_t>(s)];
        for (int i = 0; i < length; ++i)
            m_gather.push_back(
                fe.subvectors.empty()
                    ? offset + i
                    : fe.subvectors[static_cast<std::size_t>(s)][static_cast<std::size_t>(i)]);
        offset += length;
    }
    m_x.resize(m_gather.size());
    m_codebookStamp.assign(static_cast<std::size_t>(model.gaussians.codebooks), 0);
    m_senoneStamp.assign(static_cast<std::size_t>(model.senones), 0);
    m_senoneScore.assign(static_cast<std::size_t>(model.senones), 0.0f);
    const std::size_t slots = static_cast<std::size_t>(model.gaussians.codebooks) *
                              static_cast<std::size_t>(m_streams) *
                              static_cast<std::size_t>(m_topN);
    m_topDensity.assign(slots, 0);
    m_topScore.assign(slots, 0.0f);
}

void SenoneScorer::setFrame(const float* row) {
    for (std::size_t i = 0; i < m_gather.size(); ++i)
        m_x[i] = row[static_cast<std::size_t>(m_gather[i])];
    ++m_stamp;
}

void SenoneScorer::evaluateCodebook(int cb) {
    const auto& g = m_model.gaussians;
    const std::size_t nd = static_cast<std::size_t>(g.densities);
    std::size_t valueOffset = static_cast<std::size_t>(cb) * nd * m_x.size();
    for (int s = 0; s < m_streams; ++s) {
        const int length = g.streamLengths[static_cast<std::size_t>(s)];
        const float* x = m_x.data() + m_streamOffsets[static_cast<std::size_t>(s)];
        const std::size_t base =
            (static_cast<std::size_t>(cb) * static_cast<std::size_t>(m_streams) +
             static_cast<std::size_t>(s)) *
            static_cast<std::size_t>(m_topN);
        int* topD = m_topDensity.data() + base;
        float* topS = m_topScore.data() + base;
        int filled = 0;
        const float* norm = g.logNormalisers.data() +
                            (static_cast<std::size_t>(cb) * static_cast<std::size_t>(m_streams) +
                             static_cast<std::size_t>(s)) *
                                nd;
        for (std::size_t d = 0; d < nd; ++d) {
            const float* mean = m_means + valueOffset;
            const float* prec = g.halfPrecisions.data() + valueOffset;
            valueOffset += static_cast<std::size_t>(length);
            float v = norm[d];
            const float worst =
                filled == m_topN ? topS[m_topN - 1] : -std::numeric_limits<float>::infinity();
            int i = 0;
            for (; i < length; ++i) {
                const float diff = x[i] - mean[i];
                v -= diff * diff * prec[i];
                if (v < worst) break;  // Cannot enter the top N (pocketsphinx stops early too).
            }
            if (i < length) continue;
            int k = filled < m_topN ? filled++ : m_topN - 1;
            while (k > 0 && topS[k - 1] < v) {
                topS[k] = topS[k - 1];
                topD[k] = topD[k - 1];
                --k;
            }
            topS[k] = v;
            topD[k] = static_cast<int>(d);
        }
    }
    m_codebookStamp[static_cast<std::size_t>(cb)] = m_stamp;
}

float SenoneScorer::score(int senone) {
    const std::size_t sen = static_cast<std::size_t>(senone);
    if (m_senoneStamp[sen] == m_stamp) return m_senoneScore[sen];
    const int cb = m_model.senoneCodebook[sen];
    if (m_codebookStamp[static_cast<std::size_t>(cb)] != m_stamp) evaluateCodebook(cb);
    float total = 0.0f;
    const std::size_t nd = static_cast<std::size_t>(m_model.gaussians.densities);
    for (int s = 0; s < m_streams; ++s) {
        const std::size_t base =
            (static_cast<std::size_t>(cb) * static_cast<std::size_t>(m_streams) +
             static_cast<std::size_t>(s)) *
            static_cast<std::size_t>(m_topN);
        const float* weights =
            m_model.logMixtureWeights.data() +
            (sen * static_cast<std::size_t>(m_streams) + static_cast<std::size_t>(s)) * nd;
        float best = -std::numeric_limits<float>::infinity();
        float terms[64];
        const int n = std::min(m_topN, 64);
        for (int j = 0; j < n; ++j) {
            terms[j] = weights[m_topDensity[base + static_cast<std::size_t>(j)]] +
                       m_topScore[base + static_cast<std::size_t>(j)];
            best = std::max(best, terms[j]);
        }
        float sum = 0.0f;
        for (int j = 0; j < n; ++j) sum += std::exp(terms[j] - best);
        total += best + std::log(sum);
    }
    m_senoneStamp[sen] = m_stamp;
    m_senoneScore[sen] = total;
    return total;
}

}  // namespace prosodb::dsp
