// dsp/speaker_adaptation.cpp: Gaussian occupancies of the aligned frames, the MLLR mean
// transform per stream and regression class (one row at a time, diagonal covariances), MAP.
#include "dsp/speaker_adaptation.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "schema/error.h"

namespace prosodb::dsp {

using schema::Error;
using schema::ErrorKind;

namespace {

// Posteriors below this share of a frame are left out of the statistics: they move no mean.
constexpr double kAdaptMinPosterior = 1e-5;
// Ridge toward the identity transform, relative to each diagonal element of the normal
// equations (so that it weighs the bias and the scales alike): keeps a row solvable when the
// aligned Gaussians span too few directions, and moves a well-determined one by ~0.1 %.
constexpr double kAdaptRidge = 1e-3;

// Where the model's streams sit in a feature row, as the senone scorer gathers them.
struct AdaptLayout {
    std::vector<int> streamOffsets;  // In the gathered vector.
    std::vector<int> gather;         // Feature dimension of each gathered value.
};

AdaptLayout adaptLayout(const schema::AcousticModel& model) {
    AdaptLayout layout;
    const auto& fe = model.frontEnd;
    int offset = 0;
    for (int s = 0; s < model.gaussians.streams(); ++s) {
        layout.streamOffsets.push_back(offset);
        const int length = model.gaussians.streamLengths[static_cast<std::size_t>(s)];
        for (int i = 0; i < length; ++i)
            layout.gather.push_back(
                fe.subvectors.empty()
                    ? offset + i
                    : fe.subvectors[static_cast<std::size_t>(s)][static_cast<std::size_t>(i)]);
        offset += length;
    }
    return layout;
}

void adaptCheck(const schema::AcousticModel& model, const std::vector<AdaptationFrames>& data) {
    for (std::size_t u = 0; u < data.size(); ++u) {
        const AdaptationFrames& d = data[u];
        const std::string where = fmt::format("adaptation utterance {}", u);
        if (d.features == nullptr)
            throw Error(ErrorKind::kInvalidArgument, where, "has no features");
        if (d.features->dims != model.gaussians.totalLength())
            throw Error(ErrorKind::kInvalidArgument, where,
                        fmt::format("features of {} dimensions, the model's have {}",
                                    d.features->dims, model.gaussians.totalLength()));
        if (static_cast<int>(d.senones.size()) != d.features->frames)
            throw Error(
                ErrorKind::kInvalidArgument, where,
                fmt::format("{} senones for {} frames", d.senones.size(), d.features->frames));
        for (const int s : d.senones)
            if (s < 0 || s >= model.senones)
                throw Error(
                    ErrorKind::kInvalidArgument, where,
                    fmt::format("senone {} is not in the model's 0-{}", s, model.senones - 1));
    }
}

// Calls visit(codebook, stream, density, posterior, x) for each Gaussian a frame's senone
// shares it with, x the stream's values; returns the data's total log-likelihood.
template <typename Visit>
double adaptVisitFrames(const schema::AcousticModel& model,
                        const std::vector<AdaptationFrames>& data,
                        const float* means,
                        Visit&& visit) {
    const auto& g = model.gaussians;
    const AdaptLayout layout = adaptLayout(model);
    const int streams = g.streams();
    const std::size_t nd = static_cast<std::size_t>(g.densities);
    const std::size_t width = layout.gather.size();
    std::vector<float> x(width);
    std::vector<double> logValue(nd);
    double total = 0.0;
    for (const AdaptationFrames& d : data) {
        for (int t = 0; t < d.features->frames; ++t) {
            const auto row = d.features->row(t);
            for (std::size_t i = 0; i < width; ++i)
                x[i] = row[static_cast<std::size_t>(layout.gather[i])];
            const std::size_t senone =
                static_cast<std::size_t>(d.senones[static_cast<std::size_t>(t)]);
            const int cb = model.senoneCodebook[senone];
            std::size_t valueOffset = static_cast<std::size_t>(cb) * nd * width;
            for (int s = 0; s < streams; ++s) {
                const int length = g.streamLengths[static_cast<std::size_t>(s)];
                const float* xs = x.data() + layout.streamOffsets[static_cast<std::size_t>(s)];
                const std::size_t cs =
                    static_cast<std::size_t>(cb) * static_cast<std::size_t>(streams) +
                    static_cast<std::size_t>(s);
                const float* weights =
                    model.logMixtureWeights.data() +
                    (senone * static_cast<std::size_t>(streams) + static_cast<std::size_t>(s)) * nd;
                double best = -std::numeric_limits<double>::infinity();
                for (std::size_t k = 0; k < nd; ++k) {
                    const float* mean = means + valueOffset + k * static_cast<std::size_t>(length);
                    const float* prec = g.halfPrecisions.data() + valueOffset +
                                        k * static_cast<std::size_t>(length);
                    double v = g.logNormalisers[cs * nd + k] + weights[k];
                    for (int i = 0; i < length; ++i) {
                        const double diff = xs[i] - mean[i];
                        v -= diff * diff * prec[i];
                    }
                    logValue[k] = v;
                    best = std::max(best, v);
                }
                valueOffset += nd * static_cast<std::size_t>(length);
                if (!std::isfinite(best)) continue;
                double sum = 0.0;
                for (std::size_t k = 0; k < nd; ++k) sum += std::exp(logValue[k] - best);
                const double logSum = best + std::log(sum);
                total += logSum;
                for (std::size_t k = 0; k < nd; ++k) {
                    const double p = std::exp(logValue[k] - logSum);
                    if (p >= kAdaptMinPosterior) visit(cb, s, static_cast<int>(k), p, xs);
                }
            }
        }
    }
    return total;
}

// Solves (a + R) w = b + R e, R = kAdaptRidge × diag(a), for symmetric positive semi-definite
// a (n × n) by Cholesky; a direction without data (a zero diagonal) keeps e's value. False when
// a is not positive definite even so.
bool adaptSolve(std::vector<double> a,
                std::vector<double> b,
                const std::vector<double>& e,
                std::vector<double>& w) {
    const std::size_t n = b.size();
    for (std::size_t i = 0; i < n; ++i) {
        const double ridge = a[i * n + i] > 0.0 ? kAdaptRidge * a[i * n + i] : 1.0;
        a[i * n + i] += ridge;
        b[i] += ridge * e[i];
    }
    for (std::size_t j = 0; j < n; ++j) {
        double d = a[j * n + j];
        for (std::size_t k = 0; k < j; ++k) d -= a[j * n + k] * a[j * n + k];
        if (!(d > 0.0)) return false;
        d = std::sqrt(d);
        a[j * n + j] = d;
        for (std::size_t i = j + 1; i < n; ++i) {
            double v = a[i * n + j];
            for (std::size_t k = 0; k < j; ++k) v -= a[i * n + k] * a[j * n + k];
            a[i * n + j] = v / d;
        }
    }
    w.assign(n, 0.0);
    for (std::size_t i = 0; i < n; ++i) {
        double v = b[i];
        for (std::size_t k = 0; k < i; ++k) v -= a[i * n + k] * w[k];
        w[i] = v / a[i * n + i];
    }
    for (std::size_t i = n; i-- > 0;) {
        double v = w[i];
        for (std::size_t k = i + 1; k < n; ++k) v -= a[k * n + i] * w[k];
        w[i] = v / a[i * n + i];
    }
    return true;
}

// Per codebook, whether only fillers' CI senones use it (silence and noise: the background).
std::vector<bool> adaptFillerCodebooks(const schema::AcousticModel& model) {
    std::vector<int> filler(static_cast<std::size_t>(model.gaussians.codebooks), 0);
    std::vector<int> speech = filler;
    for (int p = 0; p < model.ciPhoneCount(); ++p) {
        const auto& seq = model.senoneSequences[static_cast<std::size_t>(
            model.modelPhones[static_cast<std::size_t>(p)].senoneSequence)];
        const bool isFiller = model.filler[static_cast<std::size_t>(p)];
        for (const int s : seq)
            ++(isFiller ? filler : speech)[static_cast<std::size_t>(
                model.senoneCodebook[static_cast<std::size_t>(s)])];
    }
    std::vector<bool> out(filler.size());
    for (std::size_t c = 0; c < out.size(); ++c) out[c] = filler[c] > 0 && speech[c] == 0;
    return out;
}

// Each Gaussian's occupancy Σγ and first-order sum Σγx over the aligned frames; the means'
// layout (model.gaussians.means) indexes both.
class AdaptStats {
public:
    explicit AdaptStats(const schema::GaussianCodebooks& g)
        : m_g(g),
          m_nd(static_cast<std::size_t>(g.densities)),
          m_width(static_cast<std::size_t>(g.totalLength())),
          m_occ(
              static_cast<std::size_t>(g.codebooks) * static_cast<std::size_t>(g.streams()) * m_nd,
              0.0),
          m_first(static_cast<std::size_t>(g.codebooks) * m_nd * m_width, 0.0) {
        std::size_t start = 0;
        for (const int length : g.streamLengths) {
            m_streamStart.push_back(start);
            start += static_cast<std::size_t>(length);
        }
    }

    int length(int s) const { return m_g.streamLengths[static_cast<std::size_t>(s)]; }
    // Where Gaussian (codebook, stream, density)'s mean starts in the means layout.
    std::size_t meanAt(int cb, int s, std::size_t d) const {
        return static_cast<std::size_t>(cb) * m_nd * m_width +
               m_nd * m_streamStart[static_cast<std::size_t>(s)] +
               d * static_cast<std::size_t>(length(s));
    }
    double& occ(int cb, int s, std::size_t d) {
        return m_occ[(static_cast<std::size_t>(cb) * static_cast<std::size_t>(m_g.streams()) +
                      static_cast<std::size_t>(s)) *
                         m_nd +
                     d];
    }
    double* first(std::size_t meanOffset) { return m_first.data() + meanOffset; }
    void add(int cb, int s, std::size_t d, double p, const float* x) {
        occ(cb, s, d) += p;
        double* f = first(meanAt(cb, s, d));
        for (int i = 0; i < length(s); ++i) f[i] += p * x[i];
    }

private:
    const schema::GaussianCodebooks& m_g;
    std::size_t m_nd, m_width;
    std::vector<std::size_t> m_streamStart;
    std::vector<double> m_occ, m_first;
};

// Stream s's MLLR transform W = [b A] over the codebooks `inClass` accepts, from the model's
// own means, applied to those codebooks' means in `out`. Row i: w_i = G_i⁻¹ k_i with
// G_i = Σ_m occ_m / σ²_mi ξ_m ξ_mᵀ, k_i = Σ_m (Σ_t γ_m(t) o_i(t)) / σ²_mi ξ_m, ξ_m = [1 μ_m]
// (diagonal covariances make the rows independent). A row that cannot be solved leaves the
// stream's means as they are.
template <typename InClass>
void adaptMllrStream(const schema::GaussianCodebooks& g,
                     AdaptStats& stats,
                     int s,
                     InClass&& inClass,
                     std::vector<float>& out) {
    const std::vector<float>& base = g.means;
    const int length = stats.length(s);
    const std::size_t n = static_cast<std::size_t>(length) + 1;
    const std::size_t nd = static_cast<std::size_t>(g.densities);
    std::vector<std::vector<double>> rows(static_cast<std::size_t>(length));
    for (int i = 0; i < length; ++i) {
        const std::size_t row = static_cast<std::size_t>(i);
        std::vector<double> gm(n * n, 0.0), k(n, 0.0), xi(n, 1.0);
        for (int cb = 0; cb < g.codebooks; ++cb) {
            if (!inClass(cb)) continue;
            for (std::size_t d = 0; d < nd; ++d) {
                const double o = stats.occ(cb, s, d);
                if (o <= 0.0) continue;
                const std::size_t at = stats.meanAt(cb, s, d);
                const double p = 2.0 * g.halfPrecisions[at + row];
                std::copy(base.begin() + static_cast<std::ptrdiff_t>(at),
                          base.begin() + static_cast<std::ptrdiff_t>(at) + length, xi.begin() + 1);
                const double fo = stats.first(at)[row] * p;
                for (std::size_t r = 0; r < n; ++r) {
                    k[r] += fo * xi[r];
                    const double w = o * p * xi[r];
                    for (std::size_t c = 0; c <= r; ++c) gm[r * n + c] += w * xi[c];
                }
            }
        }
        for (std::size_t r = 0; r < n; ++r)
            for (std::size_t c = r + 1; c < n; ++c) gm[r * n + c] = gm[c * n + r];
        std::vector<double> identity(n, 0.0);
        identity[row + 1] = 1.0;
        if (!adaptSolve(std::move(gm), std::move(k), identity, rows[row])) return;
    }
    for (int cb = 0; cb < g.codebooks; ++cb) {
        if (!inClass(cb)) continue;
        for (std::size_t d = 0; d < nd; ++d) {
            const std::size_t at = stats.meanAt(cb, s, d);
            for (std::size_t i = 0; i < static_cast<std::size_t>(length); ++i) {
                double v = rows[i][0];
                for (std::size_t j = 0; j < static_cast<std::size_t>(length); ++j)
                    v += rows[i][j + 1] * base[at + j];
                out[at + i] = static_cast<float>(v);
            }
        }
    }
}

}  // namespace

SpeakerAdaptation adaptSpeaker(const schema::AcousticModel& model,
                               const std::vector<AdaptationFrames>& data,
                               const AdaptationSettings& settings,
                               const SpeakerAdaptation* current) {
    adaptCheck(model, data);
    if (settings.mapRelevance < 0)
        throw Error(ErrorKind::kInvalidArgument,
                    fmt::format("MAP relevance {}", settings.mapRelevance), "must be >= 0 frames");
    const auto& g = model.gaussians;
    const float* posteriorMeans =
        current != nullptr && !current->means.empty() ? current->means.data() : g.means.data();
    AdaptStats stats(g);
    adaptVisitFrames(model, data, posteriorMeans,
                     [&](int cb, int s, int k, double p, const float* xs) {
                         stats.add(cb, s, static_cast<std::size_t>(k), p, xs);
                     });
    const std::vector<bool> fillerCodebook = adaptFillerCodebooks(model);
    int frames = 0, fillerFrames = 0;
    for (const AdaptationFrames& d : data) {
        frames += d.features->frames;
        for (const int s : d.senones)
            fillerFrames += fillerCodebook[static_cast<std::size_t>(
                model.senoneCodebook[static_cast<std::size_t>(s)])];
    }
    SpeakerAdaptation out;
    out.frames = frames;
    if (frames == 0) return out;
    out.means = g.means;

    if (settings.mllr) {
        // Regression classes: 0 speech, 1 background. A class short of frames joins the other.
        const int minimum = std::max(1, settings.minTransformFrames);
        const bool split =
            settings.separateSilence && frames - fillerFrames >= minimum && fillerFrames >= minimum;
        for (int cls = 0; frames >= minimum && cls < (split ? 2 : 1); ++cls) {
            const auto inClass = [&](int cb) {
                return !split || fillerCodebook[static_cast<std::size_t>(cb)] == (cls == 1);
            };
            for (int s = 0; s < g.streams(); ++s) adaptMllrStream(g, stats, s, inClass, out.means);
        }
    }

    if (settings.mapRelevance > 0) {
        const double tau = settings.mapRelevance;
        for (int cb = 0; cb < g.codebooks; ++cb)
            for (int s = 0; s < g.streams(); ++s)
                for (std::size_t d = 0; d < static_cast<std::size_t>(g.densities); ++d) {
                    const double o = stats.occ(cb, s, d);
                    if (o <= 0.0) continue;
                    const std::size_t at = stats.meanAt(cb, s, d);
                    const double* f = stats.first(at);
                    for (std::size_t i = 0; i < static_cast<std::size_t>(stats.length(s)); ++i)
                        out.means[at + i] =
                            static_cast<float>((tau * out.means[at + i] + f[i]) / (tau + o));
                }
    }
    return out;
}

double alignedLogLikelihood(const schema::AcousticModel& model,
                            const std::vector<AdaptationFrames>& data,
                            const SpeakerAdaptation* adaptation) {
    adaptCheck(model, data);
    const float* means = adaptation != nullptr && !adaptation->means.empty()
                             ? adaptation->means.data()
                             : model.gaussians.means.data();
    int frames = 0;
    for (const AdaptationFrames& d : data) frames += d.features->frames;
    if (frames == 0) return 0.0;
    const double total =
        adaptVisitFrames(model, data, means, [](int, int, int, double, const float*) {});
    return total / frames;
}

}  // namespace prosodb::dsp
