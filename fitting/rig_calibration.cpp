// fitting/rig_calibration.cpp: neutral medians, landmark registration and marker placement.
#include "fitting/rig_calibration.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include <Eigen/Geometry>
#include <Eigen/SVD>

#include "schema/error.h"

namespace prosodb::fitting {

namespace {

std::optional<Eigen::Vector3d> neutralMedian(const schema::MocapTake& take,
                                             std::size_t marker,
                                             std::int64_t start,
                                             std::int64_t end) {
    std::array<std::vector<double>, 3> axes;
    const std::size_t n = take.markerCount();
    for (std::int64_t f = start; f < end; ++f) {
        const auto fi = static_cast<std::size_t>(f);
        if (!take.valid[fi * n + marker]) continue;
        const float* p = take.positions.data() + (fi * n + marker) * 3;
        if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2])) continue;
        for (std::size_t a = 0; a < 3; ++a) axes[a].push_back(p[a]);
    }
    if (axes[0].empty()) return std::nullopt;
    Eigen::Vector3d out;
    for (std::size_t a = 0; a < 3; ++a) {
        auto& v = axes[a];
        const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
        std::nth_element(v.begin(), mid, v.end());
        double median = *mid;
        if (v.size() % 2 == 0) median = 0.5 * (median + *std::max_element(v.begin(), mid));
        out[static_cast<Eigen::Index>(a)] = median;
    }
    return out;
}

}  // namespace

RigCalibration calibrateRig(const RigDefinition& rig,
                            const schema::MocapTake& take,
                            const CalibrationOptions& options) {
    const std::string where = "calibrate take " + take.name;
    const std::int64_t end = options.end < 0 ? take.frames : std::min(options.end, take.frames);
    if (options.start < 0 || options.start >= end)
        throw schema::Error(schema::ErrorKind::kInvalidArgument, where,
                            "the neutral stretch [" + std::to_string(options.start) + ", " +
                                std::to_string(end) + ") holds no frame of the take's " +
                                std::to_string(take.frames));
    auto rigMarker = [&](const std::string& name) -> const VirtualMarker* {
        for (const VirtualMarker& v : rig.markers)
            if (v.name == name) return &v;
        return nullptr;
    };
    auto takeMarker = [&](const std::string& name) -> std::optional<std::size_t> {
        auto it = std::find(take.markerNames.begin(), take.markerNames.end(), name);
        if (it == take.markerNames.end()) return std::nullopt;
        return static_cast<std::size_t>(it - take.markerNames.begin());
    };
    std::vector<std::pair<std::string, std::string>> pairs = options.landmarks;
    if (pairs.empty())
        for (const std::string& name : take.markerNames)
            if (rigMarker(name)) pairs.emplace_back(name, name);
    std::vector<Eigen::Vector3d> from, to;
    for (const auto& pair : pairs) {
        // Named, not structured bindings: clang 14 (the fuzz build) cannot capture those.
        const std::string& rigSide = pair.first;
        const std::string& captureName = pair.second;
        std::string virtualName = rigSide;
        if (!rigMarker(rigSide)) {
            auto role = std::find_if(rig.landmarks.begin(), rig.landmarks.end(),
                                     [&](const auto& l) { return l.first == rigSide; });
            if (role == rig.landmarks.end())
                throw schema::Error(
                    schema::ErrorKind::kNotFound, where,
                    "\"" + rigSide + "\" is neither a landmark role nor a virtual marker of rig " +
                        rig.name);
            virtualName = role->second;
        }
        const VirtualMarker* v = rigMarker(virtualName);
        if (!v)
            throw schema::Error(schema::ErrorKind::kNotFound, where,
                                "rig " + rig.name + " has no marker " + virtualName);
        const auto index = takeMarker(captureName);
        if (!index)
            throw schema::Error(schema::ErrorKind::kNotFound, where,
                                "the take has no marker " + captureName);
        const auto median = neutralMedian(take, *index, options.start, end);
        if (!median) continue;
        from.push_back(*median);
        to.push_back(toEigen(v->rest));
    }
    if (from.size() < 3)
        throw schema::Error(schema::ErrorKind::kInvalidArgument, where,
                            std::to_string(from.size()) +
                                " landmarks are seen in the neutral stretch; 3 are needed");
    Eigen::Matrix3Xd src(3, static_cast<Eigen::Index>(from.size())),
        dst(3, static_cast<Eigen::Index>(from.size()));
    for (std::size_t i = 0; i < from.size(); ++i) {
        src.col(static_cast<Eigen::Index>(i)) = from[i];
        dst.col(static_cast<Eigen::Index>(i)) = to[i];
    }
    const Eigen::Matrix3Xd centred = src.colwise() - src.rowwise().mean();
    const Eigen::JacobiSVD<Eigen::Matrix3Xd> svd(centred);
    if (svd.singularValues()[1] < 1e-3 * svd.singularValues()[0])
        throw schema::Error(schema::ErrorKind::kInvalidArgument, where,
                            "the landmarks are collinear");
    const Eigen::Matrix4d transform = Eigen::umeyama(src, dst, options.scale);
    RigCalibration out;
    out.scale = options.scale ? transform.block<3, 1>(0, 0).norm() : 1.0;
    out.rotation = transform.block<3, 3>(0, 0) / out.scale;
    out.translation = transform.block<3, 1>(0, 3);
    out.landmarkCount = from.size();
    double sum = 0;
    for (std::size_t i = 0; i < from.size(); ++i)
        sum += (out.scale * out.rotation * from[i] + out.translation - to[i]).squaredNorm();
    out.landmarkRmsMm = std::sqrt(sum / static_cast<double>(from.size()));

    out.rig = rig;
    out.rig.markers.clear();
    for (std::size_t i = 0; i < take.markerCount(); ++i) {
        const auto median = neutralMedian(take, i, options.start, end);
        if (!median) {
            out.unplaced.push_back(take.markerNames[i]);
            continue;
        }
        VirtualMarker v;
        v.name = take.markerNames[i];
        v.rest = toVec3(out.scale * out.rotation * *median + out.translation);
        // A marker the rig has by name keeps its jaw weight (or its height rule): the nearest
        // weighted marker can lie across the lips (sk:LOUL is 9 mm from sk:LOLL).
        const auto same = std::find_if(rig.markers.begin(), rig.markers.end(),
                                       [&](const VirtualMarker& r) { return r.name == v.name; });
        double nearest = options.jawWeightRadiusMm;
        if (same != rig.markers.end())
            v.jawWeight = same->jawWeight;
        else
            for (const VirtualMarker& r : rig.markers) {
                const double d = (toEigen(r.rest) - toEigen(v.rest)).norm();
                if (r.jawWeight && d <= nearest) {
                    nearest = d;
                    v.jawWeight = r.jawWeight;
                }
            }
        out.rig.markers.push_back(std::move(v));
    }
    // Landmarks keep pointing at rig markers only when the take has markers of those names.
    std::erase_if(out.rig.landmarks, [&](const auto& l) {
        return std::none_of(out.rig.markers.begin(), out.rig.markers.end(),
                            [&](const VirtualMarker& v) { return v.name == l.second; });
    });
    validateRig(out.rig);
    return out;
}

schema::MocapTake takeInRigFrame(const schema::MocapTake& take, const RigCalibration& calibration) {
    schema::MocapTake out = take;
    const Eigen::Matrix3d a = calibration.scale * calibration.rotation;
    const std::size_t samples = static_cast<std::size_t>(take.frames) * take.markerCount();
    for (std::size_t s = 0; s < samples; ++s) {
        if (!take.valid[s]) continue;
        float* p = out.positions.data() + 3 * s;
        const Eigen::Vector3d q = a * Eigen::Vector3d(p[0], p[1], p[2]) + calibration.translation;
        for (Eigen::Index i = 0; i < 3; ++i) p[i] = static_cast<float>(q[i]);
    }
    return out;
}

}  // namespace prosodb::fitting
