// dsp/hmm_aligner.cpp: the alignment graph (triphones, optional silences), Viterbi with a beam,
// the traceback and the boundary confidences.
#include "dsp/hmm_aligner.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "dsp/internal/senone_scorer.h"
#include "dsp/sphinx_features.h"

namespace prosodb::dsp {

using schema::Error;
using schema::ErrorKind;
using schema::WordPosition;

namespace {

constexpr double kAlignMinusInf = -std::numeric_limits<double>::infinity();

struct AlignNode {
    int ciPhone = 0;
    int word = -1;  // -1 for a silence.
    std::vector<int> senones;
    const schema::TransitionMatrix* tmat = nullptr;
    std::vector<int> preds;
    bool canStart = false;
    bool canEnd = false;
    bool optional = false;
    double entryPenalty = 0.0;
};

// One entry into a node: where the path through it began, and the entry before.
struct AlignRecord {
    int node;
    int startFrame;
    int prev;
};

// The fewest frames a left-to-right HMM can spend (entry into state 0, exit from any state).
int alignMinFrames(const schema::TransitionMatrix& t) {
    const int n = t.states;
    std::vector<int> dist(static_cast<std::size_t>(n), std::numeric_limits<int>::max());
    dist[0] = 1;
    int best = std::numeric_limits<int>::max();
    for (int i = 0; i < n; ++i) {
        if (dist[static_cast<std::size_t>(i)] == std::numeric_limits<int>::max()) continue;
        if (std::isfinite(t.at(i, n))) best = std::min(best, dist[static_cast<std::size_t>(i)]);
        for (int j = i + 1; j < n; ++j)
            if (std::isfinite(t.at(i, j)))
                dist[static_cast<std::size_t>(j)] = std::min(dist[static_cast<std::size_t>(j)],
                                                             dist[static_cast<std::size_t>(i)] + 1);
    }
    return best == std::numeric_limits<int>::max() ? 1 : best;
}

std::vector<AlignNode> alignGraph(const schema::AcousticModel& model,
                                  const std::vector<AlignmentWord>& words,
                                  const HmmAlignSettings& settings) {
    if (words.empty()) throw Error(ErrorKind::kInvalidArgument, "alignment", "no words to align");
    std::vector<std::vector<int>> ids(words.size());
    for (std::size_t w = 0; w < words.size(); ++w) {
        if (words[w].phones.empty())
            throw Error(ErrorKind::kInvalidArgument, fmt::format("word {}", w), "has no phones");
        for (const std::string& phone : words[w].phones) {
            const int id = model.phoneIndex(phone);
            if (id < 0)
                throw Error(ErrorKind::kInvalidArgument, fmt::format("word {}", w),
                            fmt::format("phone \"{}\" is not in the acoustic model", phone));
            ids[w].push_back(id);
        }
    }
    const int sil = model.silence;
    if (settings.optionalSilence && sil < 0)
        throw Error(ErrorKind::kInvalidArgument, "acoustic model", "has no SIL phone");
    const schema::TriphoneIndex index = schema::buildTriphoneIndex(model);
    auto makeNode = [&](int modelPhone, int ci, int word) {
        const schema::ModelPhone& p = model.modelPhones[static_cast<std::size_t>(modelPhone)];
        AlignNode node;
        node.ciPhone = ci;
        node.word = word;
        node.senones = model.senoneSequences[static_cast<std::size_t>(p.senoneSequence)];
        node.tmat = &model.transitions[static_cast<std::size_t>(p.transitionMatrix)];
        return node;
    };
    std::vector<AlignNode> nodes;
    std::vector<int> exits;  // Nodes whose exit feeds the next word's entry.
    if (settings.optionalSilence) {
        nodes.push_back(makeNode(sil, sil, -1));
        nodes.back().canStart = true;
        nodes.back().optional = true;
        exits.push_back(0);
    }
    const int edge = sil >= 0 ? sil : -1;
    for (std::size_t w = 0; w < words.size(); ++w) {
        const auto& phones = ids[w];
        for (std::size_t i = 0; i < phones.size(); ++i) {
            const bool first = i == 0, last = i + 1 == phones.size();
            const WordPosition pos = first && last ? WordPosition::kSingle
                                     : first       ? WordPosition::kBegin
                                     : last        ? WordPosition::kEnd
                                                   : WordPosition::kInternal;
            const int left = !first ? phones[i - 1] : w > 0 ? ids[w - 1].back() : edge;
            const int right = !last                  ? phones[i + 1]
                              : w + 1 < words.size() ? ids[w + 1].front()
                                                     : edge;
            const int mp = schema::findModelPhone(model, index, phones[i], left, right, pos);
            AlignNode node = makeNode(mp, phones[i], static_cast<int>(w));
            if (first) {
                node.preds = exits;
                node.canStart = w == 0;
            } else {
                node.preds = {static_cast<int>(nodes.size()) - 1};
            }
            nodes.push_back(std::move(node));
        }
        const int lastPhone = static_cast<int>(nodes.size()) - 1;
        exits = {lastPhone};
        if (settings.optionalSilence && w + 1 < words.size()) {
            AlignNode s = makeNode(sil, sil, -1);
            s.preds = {lastPhone};
            s.optional = true;
            s.entryPenalty = std::min(0.0, settings.silencePenalty);
            nodes.push_back(std::move(s));
            exits.push_back(static_cast<int>(nodes.size()) - 1);
        }
    }
    const int lastPhone = static_cast<int>(nodes.size()) - 1;
    nodes[static_cast<std::size_t>(lastPhone)].canEnd = true;
    if (settings.optionalSilence) {
        AlignNode s = makeNode(sil, sil, -1);
        s.preds = {lastPhone};
        s.optional = true;
        s.canEnd = true;
        nodes.push_back(std::move(s));
    }
    return nodes;
}

struct AlignPath {
    std::vector<std::pair<int, int>> entries;  // (node, start frame), in time order.
    double logLikelihood = kAlignMinusInf;
};

AlignPath alignViterbi(const std::vector<AlignNode>& nodes,
                       const FeatureMatrix& features,
                       SenoneScorer& scorer,
                       double beam) {
    const int n = static_cast<int>(nodes.size());
    const int states = nodes.front().tmat->states;
    const std::size_t cells = static_cast<std::size_t>(n) * static_cast<std::size_t>(states);
    std::vector<double> prev(cells, kAlignMinusInf), cur(cells, kAlignMinusInf);
    std::vector<int> prevHist(cells, -1), curHist(cells, -1);
    std::vector<double> prevExit(static_cast<std::size_t>(n), kAlignMinusInf), curExit = prevExit;
    std::vector<int> prevExitHist(static_cast<std::size_t>(n), -1), curExitHist = prevExitHist;
    std::vector<AlignRecord> records;
    int lo = 0, hi = 0;
    while (hi + 1 < n && !nodes[static_cast<std::size_t>(hi)].canStart) ++hi;
    while (hi + 1 < n && nodes[static_cast<std::size_t>(hi + 1)].canStart) ++hi;
    for (int t = 0; t < features.frames; ++t) {
        scorer.setFrame(features.row(t).data());
        const int end = std::min(n - 1, hi);
        std::fill(cur.begin() + static_cast<std::ptrdiff_t>(lo) * states,
                  cur.begin() + static_cast<std::ptrdiff_t>(end + 1) * states, kAlignMinusInf);
        double frameBest = kAlignMinusInf;
        for (int k = lo; k <= end; ++k) {
            const AlignNode& node = nodes[static_cast<std::size_t>(k)];
            double entry = kAlignMinusInf;
            int entryHist = -1;
            if (t == 0) {
                if (node.canStart) entry = 0.0;
            } else {
                for (int p : node.preds) {
                    const double v = prevExit[static_cast<std::size_t>(p)] + node.entryPenalty;
                    if (v > entry) {
                        entry = v;
                        entryHist = prevExitHist[static_cast<std::size_t>(p)];
                    }
                }
            }
            const std::size_t base = static_cast<std::size_t>(k) * static_cast<std::size_t>(states);
            double exitBest = kAlignMinusInf;
            int exitHist = -1;
            for (int j = 0; j < states; ++j) {
                double best = kAlignMinusInf;
                int hist = -1;
                if (t > 0) {
                    for (int i = std::max(0, j - 2); i <= j; ++i) {
                        const double v =
                            prev[base + static_cast<std::size_t>(i)] + node.tmat->at(i, j);
                        if (v > best) {
                            best = v;
                            hist = prevHist[base + static_cast<std::size_t>(i)];
                        }
                    }
                }
                if (j == 0 && entry > best) {
                    best = entry;
                    records.push_back({k, t, entryHist});
                    hist = static_cast<int>(records.size()) - 1;
                }
                if (best == kAlignMinusInf) continue;
                const double v = best + scorer.score(node.senones[static_cast<std::size_t>(j)]);
                cur[base + static_cast<std::size_t>(j)] = v;
                curHist[base + static_cast<std::size_t>(j)] = hist;
                frameBest = std::max(frameBest, v);
                const double out = v + node.tmat->at(j, states);
                if (out > exitBest) {
                    exitBest = out;
                    exitHist = hist;
                }
            }
            curExit[static_cast<std::size_t>(k)] = exitBest;
            curExitHist[static_cast<std::size_t>(k)] = exitHist;
        }
        // Prune, and find the nodes that can be active next frame (successors are <= 2 ahead).
        const double threshold = beam > 0.0 ? frameBest - beam : kAlignMinusInf;
        int newLo = -1, newHi = -1;
        for (int k = lo; k <= end; ++k) {
            bool any = false;
            const std::size_t base = static_cast<std::size_t>(k) * static_cast<std::size_t>(states);
            for (int j = 0; j < states; ++j) {
                double& v = cur[base + static_cast<std::size_t>(j)];
                if (v < threshold) v = kAlignMinusInf;
                any = any || v > kAlignMinusInf;
            }
            if (curExit[static_cast<std::size_t>(k)] < threshold)
                curExit[static_cast<std::size_t>(k)] = kAlignMinusInf;
            if (any) {
                if (newLo < 0) newLo = k;
                newHi = k;
            }
        }
        // Cells outside [lo, end] were not written this frame: clear what the swap brings back.
        for (int k = lo; k <= end; ++k) {
            std::swap(prevExit[static_cast<std::size_t>(k)], curExit[static_cast<std::size_t>(k)]);
            std::swap(prevExitHist[static_cast<std::size_t>(k)],
                      curExitHist[static_cast<std::size_t>(k)]);
        }
        std::swap(prev, cur);
        std::swap(prevHist, curHist);
        if (newLo < 0) return {};
        for (int k = newHi + 1; k <= std::min(n - 1, newHi + 2); ++k) {
            const std::size_t base = static_cast<std::size_t>(k) * static_cast<std::size_t>(states);
            std::fill(prev.begin() + static_cast<std::ptrdiff_t>(base),
                      prev.begin() + static_cast<std::ptrdiff_t>(base) + states, kAlignMinusInf);
            if (k > end) prevExit[static_cast<std::size_t>(k)] = kAlignMinusInf;
        }
        for (int k = lo; k < newLo; ++k) prevExit[static_cast<std::size_t>(k)] = kAlignMinusInf;
        lo = newLo;
        hi = std::min(n - 1, newHi + 2);
    }
    AlignPath path;
    int hist = -1;
    for (int k = lo; k <= std::min(n - 1, hi); ++k) {
        const AlignNode& node = nodes[static_cast<std::size_t>(k)];
        if (node.canEnd && prevExit[static_cast<std::size_t>(k)] > path.logLikelihood) {
            path.logLikelihood = prevExit[static_cast<std::size_t>(k)];
            hist = prevExitHist[static_cast<std::size_t>(k)];
        }
    }
    for (; hist >= 0; hist = records[static_cast<std::size_t>(hist)].prev)
        path.entries.emplace_back(records[static_cast<std::size_t>(hist)].node,
                                  records[static_cast<std::size_t>(hist)].startFrame);
    std::reverse(path.entries.begin(), path.entries.end());
    return path;
}

// The posterior that the boundary between `a` (ending) and `b` (starting at frame f) lies within
// the tolerance of f, from a's last and b's first state over the frames around f.
double alignConfidence(const AlignNode& a,
                       const AlignNode& b,
                       int aStart,
                       int f,
                       int bEnd,
                       const FeatureMatrix& features,
                       SenoneScorer& scorer,
                       const HmmAlignSettings& settings) {
    const int from = std::max(aStart + 1, f - settings.confidenceWindow);
    const int to = std::min(bEnd - 1, f + settings.confidenceWindow);
    if (from >= to) return 1.0;
    const int sa = a.senones.back(), sb = b.senones.front();
    std::vector<double> diff;  // a(t) - b(t) for t in [from, to).
    for (int t = from; t < to; ++t) {
        scorer.setFrame(features.row(t).data());
        diff.push_back(static_cast<double>(scorer.score(sa)) - scorer.score(sb));
    }
    // rel(g): the score of the boundary at g less that at f.
    std::vector<double> rel(static_cast<std::size_t>(to - from + 1), 0.0);
    for (int g = f + 1; g <= to; ++g)
        rel[static_cast<std::size_t>(g - from)] = rel[static_cast<std::size_t>(g - 1 - from)] +
                                                  diff[static_cast<std::size_t>(g - 1 - from)];
    for (int g = f - 1; g >= from; --g)
        rel[static_cast<std::size_t>(g - from)] =
            rel[static_cast<std::size_t>(g + 1 - from)] - diff[static_cast<std::size_t>(g - from)];
    double top = kAlignMinusInf;
    for (double& r : rel) {
        r *= settings.confidenceScale;
        top = std::max(top, r);
    }
    double total = 0.0, near = 0.0;
    for (int g = from; g <= to; ++g) {
        const double p = std::exp(rel[static_cast<std::size_t>(g - from)] - top);
        total += p;
        if (std::abs(g - f) <= settings.confidenceTolerance) near += p;
    }
    return std::clamp(near / total, 0.0, 1.0);
}

// The senone of each frame of one node's stay [start, stop) on its best state path: entered
// at state 0, left through an exit arc.
void alignStatePath(const AlignNode& node,
                    int start,
                    int stop,
                    const FeatureMatrix& features,
                    SenoneScorer& scorer,
                    std::vector<int>& frameSenones) {
    const int states = node.tmat->states;
    const int length = stop - start;
    std::vector<double> score(static_cast<std::size_t>(states), kAlignMinusInf), next = score;
    std::vector<int> back(static_cast<std::size_t>(length) * static_cast<std::size_t>(states), -1);
    for (int t = 0; t < length; ++t) {
        scorer.setFrame(features.row(start + t).data());
        for (int j = 0; j < states; ++j) {
            double best = t == 0 && j == 0 ? 0.0 : kAlignMinusInf;
            int from = t == 0 && j == 0 ? 0 : -1;
            if (t > 0) {
                for (int i = 0; i <= j; ++i) {
                    const double v = score[static_cast<std::size_t>(i)] + node.tmat->at(i, j);
                    if (v > best) {
                        best = v;
                        from = i;
                    }
                }
            }
            next[static_cast<std::size_t>(j)] =
                best == kAlignMinusInf
                    ? kAlignMinusInf
                    : best + scorer.score(node.senones[static_cast<std::size_t>(j)]);
            back[static_cast<std::size_t>(t) * static_cast<std::size_t>(states) +
                 static_cast<std::size_t>(j)] = from;
        }
        std::swap(score, next);
    }
    int state = 0;
    double best = kAlignMinusInf;
    for (int j = 0; j < states; ++j) {
        const double v = score[static_cast<std::size_t>(j)] + node.tmat->at(j, states);
        if (v > best) {
            best = v;
            state = j;
        }
    }
    for (int t = length - 1; t >= 0; --t) {
        frameSenones[static_cast<std::size_t>(start + t)] =
            node.senones[static_cast<std::size_t>(std::max(state, 0))];
        state = back[static_cast<std::size_t>(t) * static_cast<std::size_t>(states) +
                     static_cast<std::size_t>(std::max(state, 0))];
    }
}

HmmAlignment alignHmmOnce(const schema::AcousticModel& model,
                          const FeatureMatrix& features,
                          double endTime,
                          const std::vector<AlignmentWord>& words,
                          const HmmAlignSettings& settings,
                          const float* means) {
    const std::vector<AlignNode> nodes = alignGraph(model, words, settings);
    if (features.dims != model.gaussians.totalLength())
        throw Error(ErrorKind::kInvalidArgument, "alignment",
                    fmt::format("features of {} dimensions, the model's have {}", features.dims,
                                model.gaussians.totalLength()));
    int minFrames = 0;
    for (const AlignNode& node : nodes)
        if (!node.optional) minFrames += alignMinFrames(*node.tmat);
    if (features.frames < minFrames)
        throw Error(
            ErrorKind::kInvalidArgument, "alignment",
            fmt::format("{} frames ({:.3f} s) are fewer than the {} the phones need at least",
                        features.frames, features.frames * features.step, minFrames));
    SenoneScorer scorer(model, settings.topN, means);
    AlignPath path = alignViterbi(nodes, features, scorer, settings.beam);
    if (path.entries.empty() && settings.beam > 0.0)
        path = alignViterbi(nodes, features, scorer, 0.0);
    if (path.entries.empty())
        throw AlignmentDoesNotConverge(ErrorKind::kInvalidArgument, "alignment",
                                       "does not converge: no path reaches the end of the sound");
    HmmAlignment out;
    out.frames = features.frames;
    out.logLikelihood = path.logLikelihood;
    out.frameSenones.assign(static_cast<std::size_t>(features.frames), 0);
    const std::size_t count = path.entries.size();
    const double rate = model.frontEnd.sampleRateHz;
    const double window = std::round(model.frontEnd.windowSeconds * rate) / rate;
    auto boundaryTime = [&](int frame) {
        if (settings.frameStartBoundaries)
            return features.firstTime - 0.5 * window + frame * features.step;
        return features.firstTime + (frame - 0.5) * features.step;
    };
    for (std::size_t i = 0; i < count; ++i) {
        const auto [k, start] = path.entries[i];
        const int stop = i + 1 < count ? path.entries[i + 1].second : features.frames;
        const AlignNode& node = nodes[static_cast<std::size_t>(k)];
        alignStatePath(node, start, stop, features, scorer, out.frameSenones);
        AlignedSegment seg;
        seg.phone = model.phones[static_cast<std::size_t>(node.ciPhone)];
        seg.word = node.word;
        seg.start = i == 0 ? 0.0 : boundaryTime(start);
        seg.end = i + 1 < count ? boundaryTime(stop) : endTime;
        seg.startConfidence =
            i == 0 ? 1.0
                   : alignConfidence(nodes[static_cast<std::size_t>(path.entries[i - 1].first)],
                                     node, path.entries[i - 1].second, start, stop, features,
                                     scorer, settings);
        out.segments.push_back(std::move(seg));
    }
    return out;
}

}  // namespace

HmmAlignment alignHmmFeatures(const schema::AcousticModel& model,
                              const FeatureMatrix& features,
                              double endTime,
                              const std::vector<AlignmentWord>& words,
                              const HmmAlignSettings& settings,
                              const SpeakerAdaptation* speaker) {
    SpeakerAdaptation own;
    if (speaker == nullptr && settings.adaptationPasses > 0) {
        own = adaptHmmSpeaker(model, {{&features, endTime, words}}, settings);
        speaker = &own;
    }
    const float* means =
        speaker != nullptr && !speaker->means.empty() ? speaker->means.data() : nullptr;
    return alignHmmOnce(model, features, endTime, words, settings, means);
}

}  // namespace prosodb::dsp
