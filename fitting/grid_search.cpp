// fitting/grid_search.cpp: the prioritised coordinate-block grid search.
#include "fitting/grid_search.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "schema/error.h"

namespace prosodb::fitting {

namespace {

std::vector<double> lattice(double first, double step, int count) {
    std::vector<double> v;
    for (int i = 0; i < count; ++i) v.push_back(first + step * i);
    return v;
}

double sumOfDistances(const Eigen::VectorXd& model,
                      const double* measured,
                      const std::uint8_t* valid,
                      std::size_t m) {
    double sum = 0;
    for (std::size_t i = 0; i < m; ++i) {
        if (!valid[i]) continue;
        const auto row = static_cast<Eigen::Index>(3 * i);
        sum += (Eigen::Map<const Eigen::Vector3d>(measured + 3 * i) - model.segment<3>(row)).norm();
    }
    return sum;
}

}  // namespace

const std::vector<GridStage>& thesisGridStages() {
    static const std::vector<GridStage> stages = [] {
        const std::vector<double> fifths = lattice(0.0, 0.2, 5);
        return std::vector<GridStage>{
            {{0, 1}, {lattice(0.0, 0.1, 10), {-0.2, 0.0, 0.2}}},
            {{3, 12, 14}, {fifths, lattice(0.0, 0.1, 10), fifths}},
            {{4, 5, 6}, {fifths, fifths, fifths}},
            {{7, 15, 16}, {fifths, fifths, fifths}},
            {{11, 17, 18}, {fifths, fifths, fifths}},
            {{8, 9, 10}, {fifths, fifths, fifths}},
        };
    }();
    return stages;
}

TakeFit fitGrid(const FaceRig& rig,
                const RigObservations& observations,
                const std::vector<GridStage>& stages,
                const FrameProgress& progress) {
    if (observations.markers != rig.markerCount())
        throw schema::Error(schema::ErrorKind::kInvalidArgument, "grid",
                            "observations do not match the rig's markers");
    for (const GridStage& s : stages)
        if (s.parameters.empty() || s.parameters.size() != s.values.size() ||
            std::any_of(s.values.begin(), s.values.end(),
                        [](const auto& v) { return v.empty(); }) ||
            std::any_of(s.parameters.begin(), s.parameters.end(),
                        [](int p) { return p < 0 || p >= kRigParameters; }))
            throw schema::Error(schema::ErrorKind::kInvalidArgument, "grid",
                                "a stage needs parameters 0-18 each with a lattice");
    TakeFit out;
    out.frames = observations.frames;
    out.stages = static_cast<int>(stages.size()) + 1;
    out.stageNames.push_back("initial");
    for (const GridStage& s : stages) {
        std::string name;
        for (int p : s.parameters) name += (name.empty() ? "k" : ",k") + std::to_string(p);
        out.stageNames.push_back(name);
    }
    const auto frames = static_cast<std::size_t>(observations.frames);
    const auto stride = static_cast<std::size_t>(out.stages);
    out.values.resize(frames);
    out.errors.assign(frames * stride, std::numeric_limits<double>::quiet_NaN());
    out.outcomes.assign(frames, FitOutcome::kGridDone);
    const std::size_t m = rig.markerCount();
    Eigen::VectorXd model;
    for (std::size_t f = 0; f < frames; ++f) {
        if (progress) progress(static_cast<std::int64_t>(f), observations.frames);
        const double* measured = observations.frame(static_cast<std::int64_t>(f));
        const std::uint8_t* valid = observations.validity(static_cast<std::int64_t>(f));
        if (std::none_of(valid, valid + m, [](std::uint8_t v) { return v != 0; })) {
            out.values[f].fill(std::numeric_limits<double>::quiet_NaN());
            out.outcomes[f] = FitOutcome::kNoMarkers;
            continue;
        }
        RigParameters best = rig.rest();
        rig.evaluate(best, model);
        double bestSum = sumOfDistances(model, measured, valid, m);
        out.errors[f * stride] = frameRmsError(model, measured, valid, m);
        ++out.iterations;
        for (std::size_t s = 0; s < stages.size(); ++s) {
            const GridStage& stage = stages[s];
            const RigParameters base = best;
            std::vector<std::size_t> at(stage.parameters.size(), 0);
            for (;;) {
                RigParameters k = base;
                for (std::size_t j = 0; j < at.size(); ++j)
                    k[static_cast<std::size_t>(stage.parameters[j])] = stage.values[j][at[j]];
                k = rig.clamp(k);
                rig.evaluate(k, model);
                ++out.iterations;
                const double sum = sumOfDistances(model, measured, valid, m);
                if (sum < bestSum) {
                    bestSum = sum;
                    best = k;
                }
                std::size_t j = 0;
                while (j < at.size() && ++at[j] == stage.values[j].size()) at[j++] = 0;
                if (j == at.size()) break;
            }
            rig.evaluate(best, model);
            out.errors[f * stride + s + 1] = frameRmsError(model, measured, valid, m);
        }
        out.values[f] = best;
    }
    return out;
}

}  // namespace prosodb::fitting
