// fitting/lm_solver.cpp: projected Levenberg–Marquardt with an active set, Huber reweighting, a
// temporal prior and an optional head pose.
#include "fitting/lm_solver.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <Eigen/SVD>

#include "schema/assert.h"
#include "schema/error.h"

namespace prosodb::fitting {

namespace {

// The 19 parameters, then the pose: rotation vector (rad), translation (mm).
constexpr int kUnknowns = kRigParameters + 6;
constexpr int kRotation = kRigParameters;
constexpr int kTranslation = kRigParameters + 3;
using VectorN = Eigen::Matrix<double, kUnknowns, 1>;
using MatrixN = Eigen::Matrix<double, kUnknowns, kUnknowns>;

// The per-marker weight of the Huber loss at distance d (IRLS), and its cost.
double huberWeight(double d, double delta) {
    return (delta <= 0 || d <= delta) ? 1.0 : delta / d;
}
double huberCost(double d2, double delta) {
    if (delta <= 0) return d2;
    const double d = std::sqrt(d2);
    return d <= delta ? d2 : 2.0 * delta * d - delta * delta;
}

Eigen::Matrix3d rotationOf(const Eigen::Vector3d& w) {
    const double angle = w.norm();
    return angle > 0 ? Eigen::AngleAxisd(angle, w / angle).toRotationMatrix()
                     : Eigen::Matrix3d::Identity();
}

Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
    Eigen::Matrix3d s;
    s << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
    return s;
}

}  // namespace

LmSolver::LmSolver(const FaceRig& rig, const LmOptions& options) : m_rig(rig), m_options(options) {
    if (options.maxIterations < 1 || !(options.tolerance > 0) || !(options.smooth >= 0) ||
        !(options.huberMm >= 0) || !(options.restartFactor >= 0))
        throw schema::Error(
            schema::ErrorKind::kInvalidArgument, "lm",
            "options need max iterations >= 1, tolerance > 0 and non-negative smooth, huber and "
            "restart factor");
    // Rotating about the markers' centroid keeps the pose's rotation and translation nearly
    // uncorrelated, so the damping treats them evenly.
    Eigen::VectorXd rest;
    m_rig.evaluate(m_rig.rest(), rest);
    for (std::size_t i = 0; i < m_rig.markerCount(); ++i)
        m_pivot += rest.segment<3>(static_cast<Eigen::Index>(3 * i));
    if (m_rig.markerCount() > 0) m_pivot /= static_cast<double>(m_rig.markerCount());
}

void LmSolver::place(const RigParameters& k,
                     const Eigen::Matrix3d& rotation,
                     const Eigen::Vector3d& translation,
                     Eigen::VectorXd& positions) const {
    m_rig.evaluate(k, positions);
    if (!m_options.headPose) return;
    for (std::size_t i = 0; i < m_rig.markerCount(); ++i) {
        auto p = positions.segment<3>(static_cast<Eigen::Index>(3 * i));
        p = rotation * (p - m_pivot) + m_pivot + translation;
    }
}

double LmSolver::cost(const double* measured,
                      const std::uint8_t* valid,
                      const RigParameters& k,
                      const Eigen::Matrix3d& rotation,
                      const Eigen::Vector3d& translation,
                      const RigParameters* previous,
                      Eigen::VectorXd& positions) const {
    place(k, rotation, translation, positions);
    double c = 0;
    for (std::size_t i = 0; i < m_rig.markerCount(); ++i) {
        if (!valid[i]) continue;
        const auto row = static_cast<Eigen::Index>(3 * i);
        const double d2 =
            (Eigen::Map<const Eigen::Vector3d>(measured + 3 * i) - positions.segment<3>(row))
                .squaredNorm();
        c += huberCost(d2, m_options.huberMm);
    }
    if (previous && m_options.smooth > 0)
        for (std::size_t j = 0; j < k.size(); ++j)
            c += m_options.smooth * (k[j] - (*previous)[j]) * (k[j] - (*previous)[j]);
    return c;
}

bool LmSolver::poseObservable(const std::uint8_t* valid) const {
    Eigen::Matrix3Xd rigid(3, 0);
    for (std::size_t i = 0; i < m_rig.markerCount(); ++i) {
        if (!valid[i] || !m_rig.isHeadRigid(i)) continue;
        rigid.conservativeResize(3, rigid.cols() + 1);
        rigid.col(rigid.cols() - 1) = toEigen(m_rig.definition().markers[i].rest);
    }
    if (rigid.cols() < 3) return false;
    const Eigen::Matrix3Xd centred = rigid.colwise() - rigid.rowwise().mean();
    const Eigen::Vector3d sv = Eigen::JacobiSVD<Eigen::Matrix3Xd>(centred).singularValues();
    return sv(0) > 0 && sv(1) >= 1e-3 * sv(0);
}

LmFrameResult LmSolver::solveFrame(const double* measured,
                                   const std::uint8_t* valid,
                                   const RigParameters& start,
                                   const RigParameters* previous,
                                   const HeadPose* startPose) const {
    PROSODB_ASSERT(measured != nullptr && valid != nullptr,
                   "a frame is markerCount() x 3 positions and as many flags");
    LmFrameResult result;
    const std::size_t m = m_rig.markerCount();
    if (std::none_of(valid, valid + m, [](std::uint8_t v) { return v != 0; })) {
        result.k.fill(std::numeric_limits<double>::quiet_NaN());
        result.startRmsMm = result.finalRmsMm = std::numeric_limits<double>::quiet_NaN();
        result.outcome = FitOutcome::kNoMarkers;
        return result;
    }
    const bool posed = m_options.headPose && poseObservable(valid);
    RigParameters k = m_rig.clamp(start);
    Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
    Eigen::Vector3d translation = Eigen::Vector3d::Zero();
    if (posed && startPose && startPose->fitted) {
        rotation = rotationOf(startPose->rotation);
        translation = startPose->translation;
    }
    const bool smooth = previous && m_options.smooth > 0;
    double current = cost(measured, valid, k, rotation, translation, previous, m_positions);
    result.startRmsMm = frameRmsError(m_positions, measured, valid, m);
    double lambda = 1e-3;
    result.outcome = FitOutcome::kMaxIterations;
    for (int it = 0; it < m_options.maxIterations; ++it) {
        m_rig.evaluate(k, m_positions, m_jacobian);
        // Residuals are taken in the rig's frame (rotated back by Rᵀ), where the pose's
        // Jacobian is [−[w]×, I] for w = v − pivot and the parameters' is the rig's own.
        MatrixN h = MatrixN::Zero();
        VectorN g = VectorN::Zero();
        for (std::size_t i = 0; i < m; ++i) {
            if (!valid[i]) continue;
            const auto row = static_cast<Eigen::Index>(3 * i);
            const auto block = m_jacobian.middleRows<3>(row);
            const Eigen::Vector3d measuredI = Eigen::Map<const Eigen::Vector3d>(measured + 3 * i);
            if (!posed) {
                const Eigen::Vector3d e = measuredI - m_positions.segment<3>(row);
                const double w = huberWeight(e.norm(), m_options.huberMm);
                h.topLeftCorner<kRigParameters, kRigParameters>().noalias() +=
                    w * block.transpose() * block;
                g.head<kRigParameters>().noalias() += w * block.transpose() * e;
                continue;
            }
            const Eigen::Vector3d arm = m_positions.segment<3>(row) - m_pivot;
            const Eigen::Vector3d e =
                rotation.transpose() * (measuredI - translation - m_pivot) - arm;
            const double w = huberWeight(e.norm(), m_options.huberMm);
            const Eigen::Matrix3d s = skew(arm);
            h.topLeftCorner<kRigParameters, kRigParameters>().noalias() +=
                w * block.transpose() * block;
            h.block<kRigParameters, 3>(0, kRotation).noalias() -= w * block.transpose() * s;
            h.block<kRigParameters, 3>(0, kTranslation).noalias() += w * block.transpose();
            h.block<3, 3>(kRotation, kRotation).noalias() += w * s.transpose() * s;
            h.block<3, 3>(kRotation, kTranslation) += w * s;
            h.block<3, 3>(kTranslation, kTranslation) += w * Eigen::Matrix3d::Identity();
            g.head<kRigParameters>().noalias() += w * block.transpose() * e;
            g.segment<3>(kRotation) += w * arm.cross(e);
            g.segment<3>(kTranslation) += w * e;
        }
        for (int a = kRigParameters; a < kUnknowns; ++a)
            for (int b = 0; b < a; ++b) h(a, b) = h(b, a);
        if (smooth)
            for (int j = 0; j < kRigParameters; ++j) {
                h(j, j) += m_options.smooth;
                g[j] += m_options.smooth *
                        ((*previous)[static_cast<std::size_t>(j)] - k[static_cast<std::size_t>(j)]);
            }
        // Parameters at a bound whose descent direction points out of the box are held; the
        // pose has no bounds.
        std::array<int, kUnknowns> freeIndex{};
        int free = 0;
        for (int j = 0; j < kRigParameters; ++j) {
            const auto u = static_cast<std::size_t>(j);
            const double span = 1e-12 + 1e-9 * (m_rig.upperBound(j) - m_rig.lowerBound(j));
            const bool atLower = k[u] <= m_rig.lowerBound(j) + span && g[j] <= 0;
            const bool atUpper = k[u] >= m_rig.upperBound(j) - span && g[j] >= 0;
            if (!atLower && !atUpper) freeIndex[static_cast<std::size_t>(free++)] = j;
        }
        if (posed)
            for (int j = kRigParameters; j < kUnknowns; ++j)
                freeIndex[static_cast<std::size_t>(free++)] = j;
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
                hf(a, b) = h(freeIndex[static_cast<std::size_t>(a)],
                             freeIndex[static_cast<std::size_t>(b)]);
            meanDiagonal += hf(a, a);
        }
        meanDiagonal = std::max(meanDiagonal / free, 1e-12);
        bool accepted = false;
        double largestStep = 0;
        while (lambda < 1e12) {
            Eigen::MatrixXd a = hf;
            // A floor on the damping keeps unobservable parameters (no marker in their zone) still.
            for (int j = 0; j < free; ++j)
                a(j, j) += lambda * std::max(hf(j, j), 1e-6 * meanDiagonal) + 1e-12 * meanDiagonal;
            const Eigen::VectorXd delta = a.ldlt().solve(gf);
            RigParameters trial = k;
            Eigen::Vector3d turn = Eigen::Vector3d::Zero(), shift = Eigen::Vector3d::Zero();
            largestStep = 0;
            for (int j = 0; j < free; ++j) {
                const int index = freeIndex[static_cast<std::size_t>(j)];
                if (index >= kTranslation) {
                    shift[index - kTranslation] = delta[j];
                } else if (index >= kRotation) {
                    turn[index - kRotation] = delta[j];
                } else {
                    const auto u = static_cast<std::size_t>(index);
                    trial[u] = std::clamp(k[u] + delta[j], m_rig.lowerBound(index),
                                          m_rig.upperBound(index));
                    largestStep = std::max(largestStep, std::abs(trial[u] - k[u]));
                    continue;
                }
                largestStep = std::max(largestStep, std::abs(delta[j]));
            }
            const Eigen::Matrix3d trialRotation =
                posed ? Eigen::Matrix3d(rotation * rotationOf(turn)) : rotation;
            const Eigen::Vector3d trialTranslation = translation + rotation * shift;
            const double trialCost =
                cost(measured, valid, trial, trialRotation, trialTranslation, previous, m_trial);
            if (trialCost < current) {
                const double gain = current - trialCost;
                k = trial;
                rotation = trialRotation;
                translation = trialTranslation;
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
            result.outcome =
                largestStep < m_options.tolerance ? FitOutcome::kConverged : FitOutcome::kStalled;
            break;
        }
        if (largestStep < m_options.tolerance) {
            result.outcome = FitOutcome::kConverged;
            break;
        }
    }
    place(k, rotation, translation, m_positions);
    result.k = k;
    result.finalRmsMm = frameRmsError(m_positions, measured, valid, m);
    if (posed) {
        const Eigen::AngleAxisd turn(rotation);
        result.pose.rotation = turn.angle() * turn.axis();
        result.pose.translation = translation;
        result.pose.fitted = true;
    }
    return result;
}

TakeFit LmSolver::fit(const RigObservations& observations, const FrameProgress& progress) const {
    if (observations.markers != m_rig.markerCount())
        throw schema::Error(schema::ErrorKind::kInvalidArgument, "lm",
                            "observations do not match the rig's markers");
    PROSODB_ASSERT(
        observations.frames >= 0 &&
            observations.positions.size() ==
                static_cast<std::size_t>(observations.frames) * observations.markers * 3 &&
            observations.valid.size() ==
                static_cast<std::size_t>(observations.frames) * observations.markers,
        "RigObservations holds frames x markers x 3 positions and frames x markers flags");
    TakeFit out;
    out.frames = observations.frames;
    out.stages = 2;
    out.stageNames = {"rest", "lm"};
    const auto frames = static_cast<std::size_t>(observations.frames);
    out.values.resize(frames);
    out.errors.resize(frames * 2);
    out.outcomes.resize(frames);
    if (m_options.headPose) out.headPoses.resize(frames);
    out.headPivot = m_pivot;
    const RigParameters rest = m_rig.rest();
    Eigen::VectorXd restPositions;
    m_rig.evaluate(rest, restPositions);
    bool havePrevious = false;
    RigParameters previous = rest;
    HeadPose previousPose;
    double previousError = 0;
    for (std::size_t f = 0; f < frames; ++f) {
        const auto fi = static_cast<std::int64_t>(f);
        if (progress) progress(fi, observations.frames);
        const bool warm = m_options.warmStart && havePrevious;
        LmFrameResult r =
            solveFrame(observations.frame(fi), observations.validity(fi), warm ? previous : rest,
                       havePrevious ? &previous : nullptr, warm ? &previousPose : nullptr);
        if (havePrevious && m_options.restartFactor > 0 && r.outcome != FitOutcome::kNoMarkers &&
            r.finalRmsMm > std::max(1.0, m_options.restartFactor * previousError)) {
            LmFrameResult cold =
                solveFrame(observations.frame(fi), observations.validity(fi), rest, nullptr);
            ++out.restarts;
            out.iterations += cold.iterations;
            if (cold.finalRmsMm < r.finalRmsMm) {
                r = cold;
            }
        }
        out.values[f] = r.k;
        out.errors[2 * f] = frameRmsError(restPositions, observations.frame(fi),
                                          observations.validity(fi), m_rig.markerCount());
        out.errors[2 * f + 1] = r.finalRmsMm;
        out.outcomes[f] = r.outcome;
        if (m_options.headPose) out.headPoses[f] = r.pose;
        out.iterations += r.iterations;
        if (r.outcome != FitOutcome::kNoMarkers) {
            previous = r.k;
            previousPose = r.pose;
            previousError = r.finalRmsMm;
            havePrevious = true;
        }
    }
    return out;
}

}  // namespace prosodb::fitting
