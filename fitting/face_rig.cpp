// fitting/face_rig.cpp: jaw rotation and translation, linear muscles, sphincter and lip rolls.
#include "fitting/face_rig.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <Eigen/Geometry>

#include "schema/error.h"

namespace prosodb::fitting {

namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;

double smoothstep(double x) {
    x = std::clamp(x, 0.0, 1.0);
    return x * x * (3.0 - 2.0 * x);
}

// Rodrigues: v rotated by angle about the unit axis.
Eigen::Vector3d rotate(const Eigen::Vector3d& axis, double angle, const Eigen::Vector3d& v) {
    const double c = std::cos(angle), s = std::sin(angle);
    return v * c + axis.cross(v) * s + axis * (axis.dot(v) * (1.0 - c));
}

}  // namespace

double zoneFalloff(const Eigen::Vector3d& p,
                   const Eigen::Vector3d& centre,
                   const Eigen::Vector3d& radii) {
    const double r2 = (p - centre).cwiseQuotient(radii).squaredNorm();
    if (r2 >= 1.0) return 0.0;
    const double u = 1.0 - r2;
    return u * u;
}

FaceRig::FaceRig(RigDefinition definition) : m_definition(std::move(definition)) {
    validateRig(m_definition);
    const RigDefinition& d = m_definition;
    const std::size_t n = d.markers.size();
    m_jawAxis = toEigen(d.jaw.axis).normalized();
    m_jawPivot = toEigen(d.jaw.pivot);
    for (const RigLipRoll& r : d.rolls) m_rollAxis.push_back(toEigen(r.axis).normalized());
    m_linear = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(3 * n), kRigParameters);
    m_rollFalloff.assign(d.rolls.size(), std::vector<double>(n, 0.0));
    for (std::size_t i = 0; i < n; ++i) {
        const VirtualMarker& v = d.markers[i];
        m_names.push_back(v.name);
        m_rest.push_back(toEigen(v.rest));
        m_jawWeight.push_back(v.jawWeight ? *v.jawWeight
                                          : smoothstep((d.jaw.weightTopY - v.rest.y) /
                                                       (d.jaw.weightTopY - d.jaw.weightBottomY)));
        m_sphincterFalloff.push_back(
            zoneFalloff(m_rest[i], toEigen(d.sphincter.centre), toEigen(d.sphincter.radii)));
        for (std::size_t r = 0; r < d.rolls.size(); ++r)
            m_rollFalloff[r][i] = zoneFalloff(m_rest[i], toEigen(d.rolls[r].zoneCentre),
                                              toEigen(d.rolls[r].zoneRadii));
        const auto row = static_cast<Eigen::Index>(3 * i);
        for (const RigLinearMuscle& m : d.muscles) {
            for (int side = 0; side < (m.mirrored ? 2 : 1); ++side) {
                Eigen::Vector3d insertion = toEigen(m.insertion),
                                attachment = toEigen(m.attachment);
                if (side == 1) {
                    insertion.x() = -insertion.x();
                    attachment.x() = -attachment.x();
                }
                const double f =
                    zoneFalloff(m_rest[i], insertion, Eigen::Vector3d::Constant(m.radiusMm));
                if (f == 0.0) continue;
                m_linear.block<3, 1>(row, m.parameter) +=
                    f * m.strengthMm * (attachment - insertion).normalized();
            }
        }
        bool rolled = false;
        for (const std::vector<double>& falloff : m_rollFalloff)
            rolled = rolled || falloff[i] > 0.0;
        m_headRigid.push_back(m_jawWeight[i] <= 0.0 && m_sphincterFalloff[i] <= 0.0 && !rolled &&
                              m_linear.middleRows<3>(row).isZero(0.0));
    }
}

std::size_t FaceRig::findMarker(const std::string& name) const {
    return static_cast<std::size_t>(std::find(m_names.begin(), m_names.end(), name) -
                                    m_names.begin());
}

RigParameters FaceRig::clamp(const RigParameters& k) const {
    RigParameters out;
    for (std::size_t i = 0; i < out.size(); ++i)
        out[i] = std::clamp(k[i], m_definition.lower[i], m_definition.upper[i]);
    return out;
}

void FaceRig::evaluate(const RigParameters& k, Eigen::VectorXd& positions) const {
    evaluateImpl(k, positions, nullptr);
}

void FaceRig::evaluate(const RigParameters& k,
                       Eigen::VectorXd& positions,
                       Eigen::MatrixXd& jacobian) const {
    evaluateImpl(k, positions, &jacobian);
}

void FaceRig::evaluateImpl(const RigParameters& k,
                           Eigen::VectorXd& positions,
                           Eigen::MatrixXd* jacobian) const {
    const RigDefinition& d = m_definition;
    const std::size_t n = m_rest.size();
    const auto rows = static_cast<Eigen::Index>(3 * n);
    positions.resize(rows);
    Eigen::Map<const Eigen::Matrix<double, kRigParameters, 1>> kv(k.data());
    positions.noalias() = m_linear * kv;
    if (jacobian) *jacobian = m_linear;

    const double openRate = d.jaw.maxOpenDeg * kDegToRad;
    const RigSphincter& s = d.sphincter;
    const double ks = k[static_cast<std::size_t>(s.parameter)];
    for (std::size_t i = 0; i < n; ++i) {
        const auto row = static_cast<Eigen::Index>(3 * i);
        const Eigen::Vector3d& p0 = m_rest[i];
        const double w = m_jawWeight[i];
        Eigen::Vector3d pj = p0;
        Eigen::Vector3d dOpen = Eigen::Vector3d::Zero();
        if (w > 0.0) {
            const Eigen::Vector3d rotated = rotate(m_jawAxis, w * k[0] * openRate, p0 - m_jawPivot);
            pj = m_jawPivot + rotated +
                 w * (k[1] * toEigen(d.jaw.inPerUnit) + k[2] * toEigen(d.jaw.sidePerUnit));
            dOpen = w * openRate * m_jawAxis.cross(rotated);
        }
        Eigen::Vector3d p = pj;
        const double fs = m_sphincterFalloff[i];
        Eigen::Vector3d sphincterUnit = Eigen::Vector3d::Zero();
        if (fs > 0.0) {
            const Eigen::Vector3d q = pj - toEigen(s.centre);
            sphincterUnit =
                fs * Eigen::Vector3d(-s.gainX * q.x(), -s.gainY * q.y(), s.protrusionMm);
            p += ks * sphincterUnit;
        }
        for (std::size_t r = 0; r < d.rolls.size(); ++r) {
            const double fr = m_rollFalloff[r][i];
            if (fr == 0.0) continue;
            const RigLipRoll& roll = d.rolls[r];
            const double rate = fr * roll.maxAngleDeg * kDegToRad;
            const Eigen::Vector3d v = p0 - toEigen(roll.pivot);
            const Eigen::Vector3d rotated =
                rotate(m_rollAxis[r], rate * k[static_cast<std::size_t>(roll.parameter)], v);
            p += rotated - v;
            if (jacobian)
                jacobian->block<3, 1>(row, roll.parameter) += rate * m_rollAxis[r].cross(rotated);
        }
        positions.segment<3>(row) += p;
        if (!jacobian) continue;
        if (w > 0.0) {
            // The sphincter acts on the jaw-displaced point, so the jaw columns carry its share
            // too.
            const Eigen::Vector3d g(-s.gainX, -s.gainY, 0.0);
            const double c = ks * fs;
            const Eigen::Vector3d dIn = w * toEigen(d.jaw.inPerUnit),
                                  dSide = w * toEigen(d.jaw.sidePerUnit);
            jacobian->block<3, 1>(row, 0) += dOpen + c * g.cwiseProduct(dOpen);
            jacobian->block<3, 1>(row, 1) += dIn + c * g.cwiseProduct(dIn);
            jacobian->block<3, 1>(row, 2) += dSide + c * g.cwiseProduct(dSide);
        }
        if (fs > 0.0) jacobian->block<3, 1>(row, s.parameter) += sphincterUnit;
    }
}

}  // namespace prosodb::fitting
