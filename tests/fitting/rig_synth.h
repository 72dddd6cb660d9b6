// tests/fitting/rig_synth.h: frames rendered through a rig from smooth known parameter
// trajectories, with noise and dropouts.
#pragma once

#include <cmath>
#include <random>
#include <vector>

#include <Eigen/LU>

#include "fitting/face_rig.h"
#include "fitting/rig_fit.h"

namespace prosodb::testing {

struct RigFrames {
    fitting::RigObservations observations;
    std::vector<fitting::RigParameters> truth;
};

// Each parameter follows lower + span × (0.5 + 0.35 sin(2π f t + φ)) at 120 frames/s
// (f 0.5-3 Hz), except those in `atRest`, which stay at their rest value. Gaussian noise of
// noiseMm per axis; each sample missing with probability dropout.
inline RigFrames renderRigFrames(const fitting::FaceRig& rig,
                                 long frames,
                                 double noiseMm,
                                 double dropout,
                                 unsigned seed,
                                 const std::vector<int>& atRest = {}) {
    std::mt19937 random(seed);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::normal_distribution<double> gauss(0.0, 1.0);
    std::array<double, fitting::kRigParameters> frequency{}, phase{};
    for (int j = 0; j < fitting::kRigParameters; ++j) {
        frequency[static_cast<std::size_t>(j)] = 0.5 + 2.5 * unit(random);
        phase[static_cast<std::size_t>(j)] = 6.283185307179586 * unit(random);
    }
    RigFrames out;
    const std::size_t m = rig.markerCount();
    out.observations.frames = frames;
    out.observations.markers = m;
    out.observations.positions.resize(static_cast<std::size_t>(frames) * m * 3);
    out.observations.valid.resize(static_cast<std::size_t>(frames) * m);
    Eigen::VectorXd p;
    for (long f = 0; f < frames; ++f) {
        fitting::RigParameters k = rig.rest();
        const double t = static_cast<double>(f) / 120.0;
        for (int j = 0; j < fitting::kRigParameters; ++j) {
            if (std::find(atRest.begin(), atRest.end(), j) != atRest.end()) continue;
            const auto u = static_cast<std::size_t>(j);
            k[u] = rig.lowerBound(j) +
                   (rig.upperBound(j) - rig.lowerBound(j)) *
                       (0.5 + 0.35 * std::sin(6.283185307179586 * frequency[u] * t + phase[u]));
        }
        out.truth.push_back(k);
        rig.evaluate(k, p);
        for (std::size_t i = 0; i < m; ++i) {
            const std::size_t s = static_cast<std::size_t>(f) * m + i;
            out.observations.valid[s] = unit(random) >= dropout ? 1 : 0;
            for (std::size_t a = 0; a < 3; ++a)
                out.observations.positions[3 * s + a] =
                    p[static_cast<Eigen::Index>(3 * i + a)] + noiseMm * gauss(random);
        }
    }
    return out;
}

// Per parameter, the RMS difference between fitted and true values over the frames.
inline std::array<double, fitting::kRigParameters> parameterRmsError(
    const fitting::TakeFit& fit, const std::vector<fitting::RigParameters>& truth) {
    std::array<double, fitting::kRigParameters> rms{};
    for (std::size_t f = 0; f < truth.size(); ++f)
        for (std::size_t j = 0; j < rms.size(); ++j)
            rms[j] += std::pow(fit.values[f][j] - truth[f][j], 2);
    for (double& r : rms) r = std::sqrt(r / static_cast<double>(truth.size()));
    return rms;
}

// Per parameter, the Cramér–Rao RMS precision of any unbiased fit at the true values:
// sqrt(mean over frames of σ² [(JᵀJ)⁻¹]_jj) over each frame's valid markers.
inline std::array<double, fitting::kRigParameters> cramerRaoRms(const fitting::FaceRig& rig,
                                                                const RigFrames& frames,
                                                                double noiseMm) {
    std::array<double, fitting::kRigParameters> out{};
    Eigen::VectorXd p;
    Eigen::MatrixXd j;
    for (std::size_t f = 0; f < frames.truth.size(); ++f) {
        rig.evaluate(frames.truth[f], p, j);
        const std::uint8_t* valid = frames.observations.validity(static_cast<std::int64_t>(f));
        Eigen::MatrixXd h = Eigen::MatrixXd::Zero(fitting::kRigParameters, fitting::kRigParameters);
        for (std::size_t i = 0; i < rig.markerCount(); ++i)
            if (valid[i])
                h += j.middleRows<3>(static_cast<Eigen::Index>(3 * i)).transpose() *
                     j.middleRows<3>(static_cast<Eigen::Index>(3 * i));
        const Eigen::MatrixXd c = h.inverse();
        for (std::size_t k = 0; k < out.size(); ++k)
            out[k] +=
                noiseMm * noiseMm * c(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(k));
    }
    for (double& v : out) v = std::sqrt(v / static_cast<double>(frames.truth.size()));
    return out;
}

}  // namespace prosodb::testing
