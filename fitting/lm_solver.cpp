// fitting/lm_solver.cpp: projected Levenberg–Marquardt with an active set, Huber reweighting and a temporal prior.
#include "fitting/lm_solver.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Cholesky>

#include "schema/error.h"

namespace prosodb::fitting {

namespace {

using Vector19 = Eigen::Matrix<double, kRigParameters, 1>;
using Matrix19 = Eigen::Matrix<double, kRigParameters, kRigParameters>;

// The per-marker weight of the Huber loss at distance d (IRLS), and its cost.
double huberWeight(double d, double delta) { return (delta <= 0 || d <= delta) ? 1.0 : delta / d; }
double huberCost(double d2, double delta) {
    if (delta <= 0) return d2;
    const double d = std::sqrt(d2);
    return d <= delta ? d2 : 2.0 * delta * d - delta * delta;
}

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

}  // namespace

LmSolver::LmSolver(const FaceRig& rig, const LmOptions& options) : m_rig(rig), m_options(options) {
    if (options.maxIterations < 1 || !(options.tolerance > 0) || !(options.smooth >= 0) || !(options.huberMm >= 0) ||
        !(options.restartFactor >= 0))
        throw schema::Error(schema::ErrorKind::kInvalidArgument, "lm",
                            "options need max iterations >= 1, tolerance > 0 and non-negative smooth, huber and "
                            "restart factor");
}

double LmSolver::cost(const double* measured, const std::uint8_t* valid, const RigParameters& k,
                      const RigParameters* previous, Eigen::VectorXd& positions) const {
    m_rig.evaluate(k, positions);
    double c = 0;
    for (std::size_t i = 0; i < m_rig.markerCount(); ++i) {
        if (!valid[i]) continue;
        const auto row = static_cast<Eigen::Index>(3 * i);
        const double d2 = (Eigen::Map<const Eigen::Vector3d>(measured + 3 * i) - positions.segment<3>(row)).squaredNorm();
        c += huberCost(d2, m_options.huberMm);
    }
    if (previous && m_options.smooth > 0)
        for (std::size_t j = 0; j < k.size(); ++j) c += m_options.smooth * (k[j] - (*previous)[j]) * (k[j] - (*previous)[j]);
    return c;
}

LmFrameResult LmSolver::solveFrame(const double* measured, const std::uint8_t* valid, const RigParameters& start,
                                   const RigParameters* previous) const {
    LmFrameResult result;
    const std::size_t m = m_rig.markerCount();
    if (std::none_of(valid, valid + m, [](std::uint8_t v) { return v != 0; })) {
        result.k.fill(kNaN);
        result.startRmsMm = result.finalRmsMm = kNaN;
        result.outcome = FitOutcome::kNoMarkers;
        return result;
    }
    RigParameters k = m_rig.clamp(start);
    const bool smooth = previous && m_options.smooth > 0;
    double current = cost(measured, valid, k, previous, m_positions);
    result.startRmsMm = frameRmsError(m_positions, measured, valid, m);
    double lambda = 1e-3;
    result.outcome = FitOutcome::kMaxIterations;
    for (int it = 0; it < m_options.maxIterations; ++it) {
        m_rig.evaluate(k, m_positions, m_jacobian);
        Matrix19 h = Matrix19::Zero();
        Vector19 g = Vector19::Zero();
        for (std::size_t i = 0; i < m; ++i) {
            if (!valid[i]) continue;
            const auto row = static_cast<Eigen::Index>(3 * i);
            const Eigen::Vector3d e = Eigen::Map<const Eigen::Vector3d>(measured + 3 * i) - m_positions.segment<3>(row);
            const double w = huberWeight(e.norm(), m_options.huberMm);
            const auto block = m_jacobian.middleRows<3>(row);
            h.noalias() += w * block.transpose() * block;
            g.noalias() += w * block.transpose() * e;
        }
        if (smooth)
            for (int j = 0; j < kRigParameters; ++j) {
                h(j, j) += m_options.smooth;
                g[j] += m_options.smooth * ((*previous)[static_cast<std::size_t>(j)] - k[static_cast<std::size_t>(j)]);
            }
        // Parameters at a bound whose descent direction points out of the box are held.
        std::array<int, kRigParameters> freeIndex{};
        int free = 0;
        for (int j = 0; j < kRigParameters; ++j) {
            const auto u = static_cast<std::size_t>(j);
            const double span = 1e-12 + 1e-9 * (m_rig.upperBound(j) - m_rig.lowerBound(j));
            const bool atLower = k[u] <= m_rig.lowerBound(j) + span && g[j] <= 0;
            const bool atUpper = k[u] >= m_rig.upperBound(j) - span && g[j] >= 0;
            if (!atLower && !atUpper) freeIndex[static_cast<std::size_t>(free++)] = j;
        }
        if (free == 0) {
            result.outcome = FitOutcome::kConverged;
            break;
        }
        Eigen::MatrixXd hf(free, free);
        Eigen::VectorXd gf(free);
        double meanDiagonal = 0;
        for (int a = 0; a < free; ++a) {
            gf[a] = g[freeIndex[static_cast<std::size_t>(a)]];
            for (int b = 0; b < free; ++b)
                hf(a, b) = h(freeIndex[static_cast<std::size_t>(a)], freeIndex[static_cast<std::size_t>(b)]);
            meanDiagonal += hf(a, a);
        }
        meanDiagonal = std::max(meanDiagonal / free, 1e-12);
        bool accepted = false;
        double largestStep = 0;
        while (lambda < 1e12) {
            Eigen::MatrixXd a = hf;
            // A floor on the damping keeps unobservable parameters (no marker in their zone) still.
            for (int j = 0; j < free; ++j) a(j, j) += lambda * std::max(hf(j, j), 1e-6 * meanDiagonal) + 1e-12 * meanDiagonal;
            const Eigen::VectorXd delta = a.ldlt().solve(gf);
            RigParameters trial = k;
            largestStep = 0;
            for (int j = 0; j < free; ++j) {
                const auto u = static_cast<std::size_t>(freeIndex[static_cast<std::size_t>(j)]);
                trial[u] = std::clamp(k[u] + delta[j], m_rig.lowerBound(static_cast<int>(u)),
                                      m_rig.upperBound(static_cast<int>(u)));
                largestStep = std::max(largestStep, std::abs(trial[u] - k[u]));
            }
            const double trialCost = cost(measured, valid, trial, previous, m_trial);
            if (trialCost < current) {
                const double gain = current - trialCost;
                k = trial;
                current = trialCost;
                lambda = std::max(lambda / 3.0, 1e-9);
                accepted = true;
                if (gain <= 1e-14 * std::max(current, 1e-300)) largestStep = 0;
                break;
            }
            if (largestStep < m_options.tolerance) break;
            lambda *= 5.0;
        }
        result.iterations = it + 1;
        if (!accepted) {
            result.outcome = largestStep < m_options.tolerance ? FitOutcome::kConverged : FitOutcome::kStalled;
            break;
        }
        if (largestStep < m_options.tolerance) {
            result.outcome = FitOutcome::kConverged;
            break;
        }
    }
    m_rig.evaluate(k, m_positions);
    result.k = k;
    result.finalRmsMm = frameRmsError(m_positions, measured, valid, m);
    return result;
}

TakeFit LmSolver::fit(const RigObservations& observations) const {
    if (observations.markers != m_rig.markerCount())
        throw schema::Error(schema::ErrorKind::kInvalidArgument, "lm", "observations do not match the rig's markers");
    TakeFit out;
    out.frames = observations.frames;
    out.stages = 2;
    out.stageNames = {"rest", "lm"};
    const auto frames = static_cast<std::size_t>(observations.frames);
    out.values.resize(frames);
    out.errors.resize(frames * 2);
    out.outcomes.resize(frames);
    const RigParameters rest = m_rig.rest();
    Eigen::VectorXd restPositions;
    m_rig.evaluate(rest, restPositions);
    bool havePrevious = false;
    RigParameters previous = rest;
    double previousError = 0;
    for (std::size_t f = 0; f < frames; ++f) {
        const auto fi = static_cast<std::int64_t>(f);
        const RigParameters& start = (m_options.warmStart && havePrevious) ? previous : rest;
        LmFrameResult r = solveFrame(observations.frame(fi), observations.validity(fi), start,
                                     havePrevious ? &previous : nullptr);
        if (havePrevious && m_options.restartFactor > 0 && r.outcome != FitOutcome::kNoMarkers &&
            r.finalRmsMm > std::max(1.0, m_options.restartFactor * previousError)) {
            LmFrameResult cold = solveFrame(observations.frame(fi), observations.validity(fi), rest, nullptr);
            ++out.restarts;
            out.iterations += cold.iterations;
            if (cold.finalRmsMm < r.finalRmsMm) {
                r = cold;
            }
        }
        out.values[f] = r.k;
        out.errors[2 * f] = frameRmsError(restPositions, observations.frame(fi), observations.validity(fi), m_rig.markerCount());
        out.errors[2 * f + 1] = r.finalRmsMm;
        out.outcomes[f] = r.outcome;
        out.iterations += r.iterations;
        if (r.outcome != FitOutcome::kNoMarkers) {
            previous = r.k;
            previousError = r.finalRmsMm;
            havePrevious = true;
        }
    }
    return out;
}

}  // namespace prosodb::fitting
