// fitting/face_rig.h: the forward model of a face rig, from the 19 parameters to virtual marker
// positions.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "fitting/rig_definition.h"

namespace prosodb::fitting {

// A rig compiled for its virtual markers: the parts that depend only on the rest positions
// (falloffs, jaw weights, the linear muscles' displacement per unit) are computed once, so
// that an evaluation costs a few rotations per marker. Positions are stacked x, y, z per
// marker (3 × markers, mm, head frame).
class FaceRig {
public:
    // Validates the definition (see validateRig; kInvalidArgument).
    explicit FaceRig(RigDefinition definition);

    const RigDefinition& definition() const { return m_definition; }
    std::size_t markerCount() const { return m_rest.size(); }
    const std::vector<std::string>& markerNames() const { return m_names; }
    // The marker's index, or markerCount() when the rig has no such marker.
    std::size_t findMarker(const std::string& name) const;
    double jawWeight(std::size_t marker) const { return m_jawWeight[marker]; }
    // True when no parameter moves the marker (outside the jaw, every muscle's zone, the
    // sphincter and the lip rolls): it is rigid with the head, like the jig or the forehead.
    bool isHeadRigid(std::size_t marker) const { return m_headRigid[marker] != 0; }

    double lowerBound(int parameter) const {
        return m_definition.lower[static_cast<std::size_t>(parameter)];
    }
    double upperBound(int parameter) const {
        return m_definition.upper[static_cast<std::size_t>(parameter)];
    }
    // Each parameter clamped into its bounds.
    RigParameters clamp(const RigParameters& k) const;
    // All parameters at 0 clamped into the bounds: the rest pose.
    RigParameters rest() const { return clamp(RigParameters{}); }

    // Virtual marker positions for parameters k (values outside the bounds are evaluated as
    // given: the model is defined everywhere). `positions` is resized to 3 × markers.
    void evaluate(const RigParameters& k, Eigen::VectorXd& positions) const;
    // The same with the analytic Jacobian d positions / d k, resized to (3 × markers) × 19.
    void evaluate(const RigParameters& k,
                  Eigen::VectorXd& positions,
                  Eigen::MatrixXd& jacobian) const;

private:
    void evaluateImpl(const RigParameters& k,
                      Eigen::VectorXd& positions,
                      Eigen::MatrixXd* jacobian) const;

    RigDefinition m_definition;
    std::vector<std::string> m_names;
    std::vector<Eigen::Vector3d> m_rest;
    std::vector<double> m_jawWeight;
    std::vector<std::uint8_t> m_headRigid;
    std::vector<double> m_sphincterFalloff;
    std::vector<std::vector<double>> m_rollFalloff;  // Per roll, per marker.
    Eigen::MatrixXd m_linear;  // (3 × markers) × 19: the muscles' displacement per unit.
    Eigen::Vector3d m_jawAxis, m_jawPivot;
    std::vector<Eigen::Vector3d> m_rollAxis;
};

// (1 − r²)² for r < 1, else 0, with r² = Σ ((p − centre) / radii)²: the smooth zone of influence.
double zoneFalloff(const Eigen::Vector3d& p,
                   const Eigen::Vector3d& centre,
                   const Eigen::Vector3d& radii);

}  // namespace prosodb::fitting
