// app/analysis/parameter_impact.cpp: one-at-a-time ablation of each parameter about its mean,
// through the fit's rig.
#include "app/analysis/parameter_impact.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <numeric>

#include <fmt/format.h>

#include "app/analysis/fitted_rig.h"
#include "app/analysis/track_extraction.h"
#include "app/analysis/track_source.h"
#include "app/analysis/viseme_library.h"
#include "db/corpus.h"
#include "schema/error.h"

namespace prosodb::analysis {

namespace {

constexpr std::size_t kImpactParameters = fitting::kRigParameters;

struct Frame {
    const FittedRig* rig = nullptr;
    fitting::RigParameters k{};
    std::size_t label = 0;
};

// Impact of each parameter over the frames with `label` (all frames when label is npos).
std::array<double, kImpactParameters> impactOver(const std::vector<Frame>& frames,
                                                 std::size_t label) {
    std::array<double, kImpactParameters> mean{};
    std::size_t n = 0;
    for (const Frame& f : frames) {
        if (label != std::string::npos && f.label != label) continue;
        for (std::size_t p = 0; p < kImpactParameters; ++p) mean[p] += f.k[p];
        ++n;
    }
    std::array<double, kImpactParameters> sumSq{};
    if (n == 0) return sumSq;
    for (double& m : mean) m /= static_cast<double>(n);
    Eigen::VectorXd full, held;
    for (const Frame& f : frames) {
        if (label != std::string::npos && f.label != label) continue;
        const auto& moving = f.rig->moving;
        if (moving.empty()) continue;
        f.rig->rig.evaluate(f.k, full);
        for (std::size_t p = 0; p < kImpactParameters; ++p) {
            if (f.k[p] == mean[p]) continue;
            fitting::RigParameters k = f.k;
            k[p] = mean[p];
            f.rig->rig.evaluate(k, held);
            double d = 0.0;
            for (std::size_t m : moving)
                d += (full.segment<3>(static_cast<Eigen::Index>(3 * m)) -
                      held.segment<3>(static_cast<Eigen::Index>(3 * m)))
                         .squaredNorm();
            sumSq[p] += d / static_cast<double>(moving.size());
        }
    }
    for (double& v : sumSq) v = std::sqrt(v / static_cast<double>(n));
    return sumSq;
}

// Ranks by decreasing impact, 1-based; equal impacts (within 1e-12 mm) share their average rank.
std::array<double, kImpactParameters> ranksOf(const std::array<double, kImpactParameters>& impact) {
    std::array<std::size_t, kImpactParameters> order{};
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return impact[a] > impact[b]; });
    std::array<double, kImpactParameters> rank{};
    for (std::size_t i = 0; i < kImpactParameters;) {
        std::size_t j = i;
        while (j + 1 < kImpactParameters &&
               std::fabs(impact[order[j + 1]] - impact[order[i]]) <= 1e-12)
            ++j;
        const double shared = (static_cast<double>(i) + static_cast<double>(j)) / 2.0 + 1.0;
        for (std::size_t t = i; t <= j; ++t) rank[order[t]] = shared;
        i = j + 1;
    }
    return rank;
}

}  // namespace

ParameterImpact parameterImpact(const std::filesystem::path& corpusFile,
                                const std::string& eql,
                                const ParameterImpactOptions& options) {
    db::eql::QueryEngine engine(corpusFile);
    db::Corpus corpus = db::Corpus::open(corpusFile, db::OpenMode::kReadOnly);
    const db::eql::ResultList rows = engine.query(eql, options.query);
    TrackSource source(corpus);
    const auto& names = fitting::rigParameterNames();
    const std::string suffix = options.fit.empty() ? "" : "@" + options.fit;
    std::map<schema::RowId, std::unique_ptr<FittedRig>> rigs;
    std::map<schema::RowId, std::optional<BundleFit>> fitOf;
    std::map<std::string, std::size_t> labelIndex;
    for (const db::eql::ResultRow& row : rows) labelIndex.emplace(row.labels, 0);
    ParameterImpact out;
    out.query = eql;
    for (auto& [label, index] : labelIndex) {
        index = out.labels.size();
        out.labels.push_back(label);
    }
    std::vector<Frame> frames;
    for (const db::eql::ResultRow& row : rows) {
        const auto span = rowSpanSeconds(row);
        if (!span || row.type == "EVENT") continue;
        auto f = fitOf.find(row.bundleId);
        if (f == fitOf.end())
            f = fitOf.emplace(row.bundleId, bundleFit(corpus, row.bundleId, options.fit)).first;
        if (!f->second) {
            ++out.hitsWithoutFit;
            continue;
        }
        ++out.hits;
        auto& rig = rigs[f->second->fit.rigId];
        if (!rig) rig = std::make_unique<FittedRig>(loadFittedRig(corpus, f->second->fit.rigId));
        if (out.markers == 0) out.markers = rig->moving.size();
        std::vector<const SampledTrack*> tracks;
        for (std::size_t p = 0; p < kImpactParameters; ++p)
            tracks.push_back(&source.get(row.bundleId, "param:" + names[p] + suffix));
        const auto [first, last] = framesWithin(*tracks[0], span->first, span->second);
        for (std::int64_t k = first; k <= last; ++k) {
            Frame fr;
            fr.rig = rig.get();
            fr.label = labelIndex[row.labels];
            bool complete = true;
            for (std::size_t p = 0; p < kImpactParameters; ++p) {
                fr.k[p] = tracks[p]->at(k, 0);
                complete = complete && std::isfinite(fr.k[p]);
            }
            if (complete) frames.push_back(fr);
        }
    }
    out.frames = frames.size();
    if (frames.empty()) {
        throw schema::Error(schema::ErrorKind::kNotFound, fmt::format("query '{}'", eql),
                            out.hits + out.hitsWithoutFit == 0
                                ? "has no hits with times"
                                : "has no fitted frame within its hits (run prosodb fit first)");
    }
    const std::array<double, kImpactParameters> impact = impactOver(frames, std::string::npos);
    const std::array<double, kImpactParameters> rank = ranksOf(impact);
    std::vector<std::array<double, kImpactParameters>> labelRanks;
    for (std::size_t l = 0; l < out.labels.size(); ++l)
        labelRanks.push_back(ranksOf(impactOver(frames, l)));
    double total = 0.0;
    for (double v : impact) total += v * v;
    for (std::size_t p = 0; p < kImpactParameters; ++p) {
        ParameterImpactEntry e;
        e.parameter = static_cast<int>(p);
        e.name = names[p];
        e.impactMm = impact[p];
        e.sharePercent = total > 0 ? 100.0 * impact[p] * impact[p] / total : 0.0;
        e.rank = rank[p];
        std::vector<double> values;
        for (const Frame& f : frames) values.push_back(f.k[p]);
        e.values = fitting::summarise(values);
        e.min = *std::min_element(values.begin(), values.end());
        e.max = *std::max_element(values.begin(), values.end());
        double sum = 0.0;
        for (const auto& r : labelRanks) {
            e.labelRanks.push_back(r[p]);
            sum += r[p];
        }
        e.averageRank = labelRanks.empty() ? e.rank : sum / static_cast<double>(labelRanks.size());
        out.parameters.push_back(std::move(e));
    }
    std::stable_sort(out.parameters.begin(), out.parameters.end(),
                     [](const auto& a, const auto& b) { return a.rank < b.rank; });
    out.method = fmt::format(
        "one-at-a-time ablation about the mean: for every fitted frame within the hits, the RMS "
        "distance (mm) over the {} "
        "markers the rig moves between the rig rendered from the fitted parameters and rendered "
        "with parameter p held at its "
        "mean over the frames; a parameter's impact is the RMS of that over the {} frames, i.e. "
        "how far the face would have been "
        "from where it was had p not moved. Rank 1 is the most impact, ties share their average "
        "rank; the ranks within each "
        "label and their average correspond to the thesis's Figures 4.8 and 4.9",
        out.markers, out.frames);
    return out;
}

}  // namespace prosodb::analysis
