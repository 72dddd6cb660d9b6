// tests/fitting/rig_take_synth.h: a lab-frame take rendered through a rig with known parameters,
// head motion, noise and dropouts.
#pragma once

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "fitting/face_rig.h"
#include "schema/mocap.h"

namespace prosodb::testing {

struct RigTakeOptions {
    long frames = 600;
    long restFrames = 60;  // Leading frames at rest with the head still: the neutral stretch.
    double rateHz = 120.0;
    double noiseMm = 0.2;         // Gaussian, per axis, on every marker in the lab.
    double maxRotationDeg = 8.0;  // Peak head rotation after the rest stretch.
    double maxTranslationMm = 15.0;
    double gapsPerMarker = 1.0;  // Mean number of 5-50-frame dropouts per non-jig marker.
    unsigned seed = 1;
};

struct RigTake {
    schema::MocapTake take;                     // Lab coordinates; the rig's marker names.
    std::vector<fitting::RigParameters> truth;  // Per frame.
};

// Parameters follow lower + span × 0.5 (1 − cos) ramps into sinusoids of 0.5-3 Hz after the
// rest stretch, within 15-85% of each range; the head rotates and translates smoothly (the
// identity during the rest stretch). Markers whose names start with "jig" never drop out.
inline RigTake makeRigTake(const fitting::FaceRig& rig, const RigTakeOptions& o = {}) {
    std::mt19937 random(o.seed);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::normal_distribution<double> gauss(0.0, 1.0);
    std::array<double, fitting::kRigParameters> frequency{}, phase{};
    for (std::size_t j = 0; j < frequency.size(); ++j) {
        frequency[j] = 0.5 + 2.5 * unit(random);
        phase[j] = 6.283185307179586 * unit(random);
    }
    const std::size_t m = rig.markerCount();
    const auto frames = static_cast<std::size_t>(o.frames);
    RigTake out;
    out.take.name = "synthetic";
    out.take.frameRate = o.rateHz;
    out.take.frames = o.frames;
    out.take.markerNames = rig.markerNames();
    out.take.positions.resize(frames * m * 3);
    out.take.valid.assign(frames * m, 1);
    Eigen::VectorXd p;
    const double pi = 3.141592653589793;
    for (std::size_t f = 0; f < frames; ++f) {
        const double t = static_cast<double>(static_cast<long>(f) - o.restFrames) / o.rateHz;
        const double ramp = t <= 0 ? 0.0 : (t >= 0.5 ? 1.0 : 0.5 * (1 - std::cos(2 * pi * t)));
        fitting::RigParameters k = rig.rest();
        for (int j = 0; j < fitting::kRigParameters; ++j) {
            const auto u = static_cast<std::size_t>(j);
            const double lo = rig.lowerBound(j), span = rig.upperBound(j) - lo;
            const double target =
                lo + span * (0.5 + 0.35 * std::sin(2 * pi * frequency[u] * t + phase[u]));
            k[u] = k[u] + ramp * (target - k[u]);
        }
        out.truth.push_back(k);
        rig.evaluate(k, p);
        const Eigen::AngleAxisd rx(ramp * o.maxRotationDeg * pi / 180 * std::sin(2 * pi * 0.23 * t),
                                   Eigen::Vector3d::UnitX());
        const Eigen::AngleAxisd ry(
            ramp * o.maxRotationDeg * pi / 180 * std::sin(2 * pi * 0.17 * t + 1),
            Eigen::Vector3d::UnitY());
        const Eigen::AngleAxisd rz(
            ramp * o.maxRotationDeg * pi / 180 * std::sin(2 * pi * 0.31 * t + 2),
            Eigen::Vector3d::UnitZ());
        const Eigen::Matrix3d rotation = (rx * ry * rz).toRotationMatrix();
        const Eigen::Vector3d shift =
            ramp * o.maxTranslationMm *
            Eigen::Vector3d(std::sin(2 * pi * 0.13 * t), std::sin(2 * pi * 0.19 * t + 0.5),
                            std::sin(2 * pi * 0.11 * t + 1.5));
        for (std::size_t i = 0; i < m; ++i) {
            const Eigen::Vector3d lab =
                rotation * p.segment<3>(static_cast<Eigen::Index>(3 * i)) + shift;
            for (std::size_t a = 0; a < 3; ++a)
                out.take.positions[(f * m + i) * 3 + a] = static_cast<float>(
                    lab[static_cast<Eigen::Index>(a)] + o.noiseMm * gauss(random));
        }
    }
    std::poisson_distribution<int> gapCount(o.gapsPerMarker);
    std::uniform_int_distribution<long> gapLength(5, 50),
        gapStart(o.restFrames, std::max(o.restFrames, o.frames - 1));
    for (std::size_t i = 0; i < m; ++i) {
        if (rig.markerNames()[i].rfind("jig", 0) == 0) continue;
        for (int g = gapCount(random); g > 0; --g) {
            const long start = gapStart(random), length = gapLength(random);
            for (long f = start; f < std::min(o.frames, start + length); ++f) {
                const std::size_t s = static_cast<std::size_t>(f) * m + i;
                out.take.valid[s] = 0;
                std::fill_n(out.take.positions.begin() + static_cast<std::ptrdiff_t>(3 * s), 3,
                            0.0f);
            }
        }
    }
    return out;
}

}  // namespace prosodb::testing
