// fitting/rigid_tracker.cpp: reference pose by aligned median, per-frame Umeyama fits with outlier
// rejection.
#include "fitting/rigid_tracker.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <fmt/format.h>

#include "schema/error.h"

namespace prosodb::fitting {

namespace {

using schema::Error;
using schema::ErrorKind;

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

struct FrameFit {
    bool ok = false;
    Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
    Eigen::Vector3d translation = Eigen::Vector3d::Zero();
    std::vector<std::uint8_t> use;
    double rms = kNan;
};

class Tracker {
public:
    Tracker(const schema::MocapTake& take, const std::vector<std::size_t>& markers)
        : m_take(take),
          m_markers(markers),
          m_pose(3, static_cast<Eigen::Index>(markers.size())),
          m_known(markers.size(), 0) {}

    bool visible(std::int64_t f, std::size_t j) const {
        return m_take.valid[static_cast<std::size_t>(f) * m_take.markerCount() + m_markers[j]] != 0;
    }
    Eigen::Vector3d lab(std::int64_t f, std::size_t marker) const {
        const float* p =
            &m_take.positions[(static_cast<std::size_t>(f) * m_take.markerCount() + marker) * 3];
        return {p[0], p[1], p[2]};
    }

    // Fits frame f to the pose; drops the worst marker while it is beyond `threshold` and more
    // than 3 remain.
    FrameFit fit(std::int64_t f, double threshold, std::int64_t* rejected) const {
        FrameFit out;
        out.use.assign(m_markers.size(), 0);
        for (std::size_t j = 0; j < m_markers.size(); ++j) out.use[j] = m_known[j] && visible(f, j);
        while (true) {
            std::vector<std::size_t> ids;
            for (std::size_t j = 0; j < m_markers.size(); ++j)
                if (out.use[j]) ids.push_back(j);
            if (ids.size() < 3)
                return FrameFit{
                    false, {}, {}, std::vector<std::uint8_t>(m_markers.size(), 0), kNan};
            Eigen::Matrix3Xd src(3, static_cast<Eigen::Index>(ids.size())),
                dst(3, static_cast<Eigen::Index>(ids.size()));
            for (std::size_t k = 0; k < ids.size(); ++k) {
                src.col(static_cast<Eigen::Index>(k)) = lab(f, m_markers[ids[k]]);
                dst.col(static_cast<Eigen::Index>(k)) =
                    m_pose.col(static_cast<Eigen::Index>(ids[k]));
            }
            // Nearly collinear markers leave the rotation about their line undetermined.
            const Eigen::Matrix3Xd centred = dst.colwise() - dst.rowwise().mean();
            const Eigen::Vector3d sv = Eigen::JacobiSVD<Eigen::Matrix3Xd>(centred).singularValues();
            if (!(sv(0) > 0) || sv(1) < 1e-3 * sv(0)) {
                return FrameFit{
                    false, {}, {}, std::vector<std::uint8_t>(m_markers.size(), 0), kNan};
            }
            const Eigen::Matrix4d t = Eigen::umeyama(src, dst, false);
            out.rotation = t.topLeftCorner<3, 3>();
            out.translation = t.topRightCorner<3, 1>();
            double worst = -1, sum = 0;
            std::size_t worstK = 0;
            for (std::size_t k = 0; k < ids.size(); ++k) {
                const double d = (out.rotation * src.col(static_cast<Eigen::Index>(k)) +
                                  out.translation - dst.col(static_cast<Eigen::Index>(k)))
                                     .norm();
                sum += d * d;
                if (d > worst) {
                    worst = d;
                    worstK = k;
                }
            }
            if (ids.size() > 3 && worst > threshold) {
                out.use[ids[worstK]] = 0;
                if (rejected) ++*rejected;
                continue;
            }
            out.ok = true;
            out.rms = std::sqrt(sum / static_cast<double>(ids.size()));
            return out;
        }
    }

    // The pose from the frame that shows the most markers, then twice the per-axis median of
    // the stretch aligned to the current pose.
    void buildPose(std::int64_t a, std::int64_t b) {
        std::int64_t best = -1;
        std::size_t bestCount = 0;
        for (std::int64_t f = a; f < b && bestCount < m_markers.size(); ++f) {
            std::size_t n = 0;
            for (std::size_t j = 0; j < m_markers.size(); ++j) n += visible(f, j);
            if (n > bestCount) {
                bestCount = n;
                best = f;
            }
        }
        if (bestCount < 3) {
            throw Error(ErrorKind::kInvalidArgument, fmt::format("frames {}-{}", a, b - 1),
                        "no frame of the neutral stretch shows 3 of the reference markers");
        }
        for (std::size_t j = 0; j < m_markers.size(); ++j) {
            m_known[j] = visible(best, j);
            if (m_known[j]) m_pose.col(static_cast<Eigen::Index>(j)) = lab(best, m_markers[j]);
        }
        for (int pass = 0; pass < 2; ++pass) {
            std::vector<std::vector<double>> axes(m_markers.size() * 3);
            for (std::int64_t f = a; f < b; ++f) {
                const FrameFit fit = this->fit(f, std::numeric_limits<double>::infinity(), nullptr);
                if (!fit.ok) continue;
                for (std::size_t j = 0; j < m_markers.size(); ++j) {
                    if (!visible(f, j)) continue;
                    const Eigen::Vector3d x = fit.rotation * lab(f, m_markers[j]) + fit.translation;
                    for (int k = 0; k < 3; ++k)
                        axes[j * 3 + static_cast<std::size_t>(k)].push_back(x(k));
                }
            }
            for (std::size_t j = 0; j < m_markers.size(); ++j) {
                if (axes[j * 3].empty()) continue;
                m_known[j] = 1;
                for (int k = 0; k < 3; ++k) {
                    std::vector<double>& v = axes[j * 3 + static_cast<std::size_t>(k)];
                    std::nth_element(
                        v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
                    m_pose(k, static_cast<Eigen::Index>(j)) = v[v.size() / 2];
                }
            }
        }
    }

    const Eigen::Matrix3Xd& pose() const { return m_pose; }
    bool known(std::size_t j) const { return m_known[j] != 0; }

private:
    const schema::MocapTake& m_take;
    const std::vector<std::size_t>& m_markers;
    Eigen::Matrix3Xd m_pose;
    std::vector<std::uint8_t> m_known;
};

}  // namespace

std::int64_t RigidTrack::solvedFrames() const {
    return std::count(solved.begin(), solved.end(), std::uint8_t{1});
}

std::vector<std::size_t> markerIndices(const schema::MocapTake& take,
                                       const std::vector<std::string>& names) {
    if (names.size() < 3)
        throw Error(ErrorKind::kInvalidArgument, "markers",
                    fmt::format("{} markers given; a rigid body needs at least 3", names.size()));
    std::vector<std::size_t> out;
    std::string missing;
    for (const std::string& name : names) {
        const auto it = std::find(take.markerNames.begin(), take.markerNames.end(), name);
        if (it == take.markerNames.end())
            missing += (missing.empty() ? "" : ", ") + name;
        else
            out.push_back(static_cast<std::size_t>(it - take.markerNames.begin()));
    }
    if (!missing.empty())
        throw Error(ErrorKind::kNotFound, fmt::format("take {}", take.name),
                    fmt::format("has no marker {}", missing));
    return out;
}

RigidTrack trackRigid(const schema::MocapTake& take,
                      const std::vector<std::size_t>& markers,
                      const RigidTrackOptions& options) {
    if (markers.size() < 3)
        throw Error(ErrorKind::kInvalidArgument, "rigid track", "fewer than 3 markers");
    std::int64_t a = std::clamp<std::int64_t>(options.neutralStart, 0, take.frames);
    std::int64_t b = options.neutralEnd < 0
                         ? take.frames
                         : std::clamp<std::int64_t>(options.neutralEnd, 0, take.frames);
    if (b <= a) {
        a = 0;
        b = take.frames;
    }
    Tracker tracker(take, markers);
    tracker.buildPose(a, b);

    // The take-wide scale of marker residuals, from fits without rejection.
    std::vector<double> distances;
    for (std::int64_t f = 0; f < take.frames; ++f) {
        const FrameFit fit = tracker.fit(f, std::numeric_limits<double>::infinity(), nullptr);
        if (!fit.ok) continue;
        for (std::size_t j = 0; j < markers.size(); ++j) {
            if (!fit.use[j]) continue;
            const Eigen::Vector3d x = fit.rotation * tracker.lab(f, markers[j]) + fit.translation;
            distances.push_back((x - tracker.pose().col(static_cast<Eigen::Index>(j))).norm());
        }
    }
    RigidTrack track;
    track.markers = markers;
    if (!distances.empty()) {
        std::nth_element(distances.begin(),
                         distances.begin() + static_cast<std::ptrdiff_t>(distances.size() / 2),
                         distances.end());
        track.medianMarkerResidualMm = distances[distances.size() / 2];
    }
    const double threshold =
        std::max(options.outlierFloorMm, options.outlierFactor * track.medianMarkerResidualMm);
    const auto frames = static_cast<std::size_t>(take.frames);
    const std::size_t n = markers.size();
    track.referencePose.resize(n * 3, kNan);
    for (std::size_t j = 0; j < n; ++j) {
        if (!tracker.known(j)) continue;
        for (int k = 0; k < 3; ++k)
            track.referencePose[j * 3 + static_cast<std::size_t>(k)] =
                tracker.pose()(k, static_cast<Eigen::Index>(j));
    }
    track.solved.assign(frames, 0);
    track.transforms.assign(frames * 12, kNan);
    track.residuals.assign(frames, std::numeric_limits<float>::quiet_NaN());
    track.markerErrors.assign(frames * n * 3, std::numeric_limits<float>::quiet_NaN());
    track.used.assign(frames * n, 0);
    for (std::int64_t f = 0; f < take.frames; ++f) {
        const FrameFit fit = tracker.fit(f, threshold, &track.rejected);
        if (!fit.ok) continue;
        const auto fi = static_cast<std::size_t>(f);
        track.solved[fi] = 1;
        track.residuals[fi] = static_cast<float>(fit.rms);
        double* t = &track.transforms[fi * 12];
        for (int r = 0; r < 3; ++r) {
            for (int c = 0; c < 3; ++c) t[r * 3 + c] = fit.rotation(r, c);
            t[9 + r] = fit.translation(r);
        }
        for (std::size_t j = 0; j < n; ++j) {
            if (!fit.use[j]) continue;
            track.used[fi * n + j] = 1;
            const Eigen::Vector3d e = fit.rotation * tracker.lab(f, markers[j]) + fit.translation -
                                      tracker.pose().col(static_cast<Eigen::Index>(j));
            for (int k = 0; k < 3; ++k)
                track.markerErrors[(fi * n + j) * 3 + static_cast<std::size_t>(k)] =
                    static_cast<float>(e(k));
        }
    }
    return track;
}

}  // namespace prosodb::fitting
