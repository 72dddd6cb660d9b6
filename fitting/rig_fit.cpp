// fitting/rig_fit.cpp: marker matching and error measures for rig fits.
#include "fitting/rig_fit.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>

#include <Eigen/Geometry>

#include "schema/error.h"

namespace prosodb::fitting {

RigObservations observationsFromTake(const FaceRig& rig, const schema::MocapTake& take) {
    std::unordered_map<std::string, std::size_t> takeIndex;
    for (std::size_t i = 0; i < take.markerNames.size(); ++i)
        takeIndex.emplace(take.markerNames[i], i);
    const std::size_t m = rig.markerCount();
    std::vector<std::size_t> source(m, take.markerCount());
    std::size_t matched = 0;
    for (std::size_t i = 0; i < m; ++i) {
        auto it = takeIndex.find(rig.markerNames()[i]);
        if (it == takeIndex.end()) continue;
        source[i] = it->second;
        ++matched;
    }
    if (matched < 3) {
        std::string some;
        for (std::size_t i = 0; i < m && i < 4; ++i) some += (i ? ", " : "") + rig.markerNames()[i];
        throw schema::Error(schema::ErrorKind::kInvalidArgument, "take " + take.name,
                            std::to_string(matched) + " of the rig's markers (" + some +
                                ", ...) are in the take; at least 3 are needed (calibrate the rig "
                                "to this marker set)");
    }
    RigObservations obs;
    obs.frames = take.frames;
    obs.markers = m;
    const auto frames = static_cast<std::size_t>(take.frames);
    obs.positions.assign(frames * m * 3, 0.0);
    obs.valid.assign(frames * m, 0);
    const std::size_t n = take.markerCount();
    for (std::size_t f = 0; f < frames; ++f) {
        for (std::size_t i = 0; i < m; ++i) {
            if (source[i] == n || !take.valid[f * n + source[i]]) continue;
            const float* p = take.positions.data() + (f * n + source[i]) * 3;
            if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2])) continue;
            for (int a = 0; a < 3; ++a)
                obs.positions[(f * m + i) * 3 + static_cast<std::size_t>(a)] = p[a];
            obs.valid[f * m + i] = 1;
        }
    }
    return obs;
}

double frameRmsError(const Eigen::VectorXd& model,
                     const double* measured,
                     const std::uint8_t* valid,
                     std::size_t markers) {
    double sum = 0;
    std::size_t n = 0;
    for (std::size_t i = 0; i < markers; ++i) {
        if (!valid[i]) continue;
        for (std::size_t a = 0; a < 3; ++a) {
            const double e = measured[3 * i + a] - model[static_cast<Eigen::Index>(3 * i + a)];
            sum += e * e;
        }
        ++n;
    }
    return n ? std::sqrt(sum / static_cast<double>(n)) : std::numeric_limits<double>::quiet_NaN();
}

double expectedResidualRms(double sigmaMm, std::size_t markers, int parameters) {
    const double rows = 3.0 * static_cast<double>(markers);
    if (rows <= parameters) return 0.0;
    return sigmaMm * std::sqrt(3.0) * std::sqrt((rows - parameters) / rows);
}

void removeHeadPoses(RigObservations& observations,
                     const std::vector<HeadPose>& poses,
                     const Eigen::Vector3d& pivot) {
    if (poses.size() != static_cast<std::size_t>(observations.frames))
        throw schema::Error(schema::ErrorKind::kInvalidArgument, "head poses",
                            std::to_string(poses.size()) + " poses for " +
                                std::to_string(observations.frames) + " frames");
    for (std::size_t f = 0; f < poses.size(); ++f) {
        const HeadPose& pose = poses[f];
        if (!pose.fitted) continue;
        const double angle = pose.rotation.norm();
        Eigen::Matrix3d inverse = Eigen::Matrix3d::Identity();
        if (angle > 0)
            inverse =
                Eigen::AngleAxisd(angle, pose.rotation / angle).toRotationMatrix().transpose();
        for (std::size_t i = 0; i < observations.markers; ++i) {
            if (!observations.valid[f * observations.markers + i]) continue;
            Eigen::Map<Eigen::Vector3d> y(observations.positions.data() +
                                          (f * observations.markers + i) * 3);
            y = inverse * (y - pivot - pose.translation) + pivot;
        }
    }
}

double fitNoiseFloor(const TakeFit& fit, const RigObservations& observations, double sigmaMm) {
    double sum = 0;
    std::int64_t frames = 0;
    for (std::int64_t f = 0; f < fit.frames && f < observations.frames; ++f) {
        if (fit.outcomes[static_cast<std::size_t>(f)] == FitOutcome::kNoMarkers) continue;
        const std::uint8_t* valid = observations.validity(f);
        const auto markers = static_cast<std::size_t>(std::count_if(
            valid, valid + observations.markers, [](std::uint8_t v) { return v != 0; }));
        const bool posed =
            !fit.headPoses.empty() && fit.headPoses[static_cast<std::size_t>(f)].fitted;
        sum += expectedResidualRms(sigmaMm, markers, kRigParameters + (posed ? 6 : 0));
        ++frames;
    }
    return frames ? sum / static_cast<double>(frames) : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace prosodb::fitting
