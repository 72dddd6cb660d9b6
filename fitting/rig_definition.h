// fitting/rig_definition.h: the value types of a face rig (jaw, muscles, bounds, virtual markers) and the 19 parameter names.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

namespace prosodb::fitting {

// The thesis's parameters k0...k18, in its order.
inline constexpr int kRigParameters = 19;
using RigParameters = std::array<double, kRigParameters>;

// "OPEN_JAW", "JAW_IN", ... "INCISIVE_INF", indexed k0...k18.
const std::array<std::string, kRigParameters>& rigParameterNames();

// The index of a parameter name (exact, upper case), or nullopt.
std::optional<int> findRigParameter(std::string_view name);

// The jaw, in the head frame (mm; x to the speaker's left, y up, z forward). A point p moves
// by its jaw weight w: rotated by w × OPEN_JAW × maxOpenDeg about the hinge axis through
// `pivot`, then translated by w × (JAW_IN × inPerUnit + JAW_SIDE × sidePerUnit).
struct RigJaw {
    Eigen::Vector3d pivot{0, 20, -85};
    Eigen::Vector3d axis{1, 0, 0};        // Normalised on validation; positive rotation opens.
    double maxOpenDeg = 40.0;
    Eigen::Vector3d inPerUnit{0, 0, -10}; // mm per unit of JAW_IN.
    Eigen::Vector3d sidePerUnit{8, 0, 0}; // mm per unit of JAW_SIDE.
    // Markers without their own jaw weight get a smoothstep of height: 0 at or above
    // weightTopY, 1 at or below weightBottomY (mm, weightTopY > weightBottomY).
    double weightTopY = 3.0;
    double weightBottomY = -12.0;
};

// A linear muscle: contraction k pulls skin near the insertion towards the bony attachment
// by k × strengthMm × (1 − r²)², r = distance to the insertion / radiusMm (0 beyond).
// `mirrored` adds the same muscle reflected in x (x → −x) under the same parameter.
struct RigLinearMuscle {
    std::string name;
    int parameter = 0;
    Eigen::Vector3d attachment = Eigen::Vector3d::Zero();
    Eigen::Vector3d insertion = Eigen::Vector3d::Zero();
    double radiusMm = 20.0;
    double strengthMm = 8.0;
    bool mirrored = false;
};

// The orbicularis oris as a sphincter: inside the ellipsoid (centre, radii) with falloff
// f = (1 − r²)², ORB_ORIS k moves the jaw-displaced point q by
// k × f × (−gainX (q − c).x, −gainY (q − c).y, protrusionMm): the opening narrows and the
// lips push forward, more when the jaw is open.
struct RigSphincter {
    int parameter = 3;
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    Eigen::Vector3d radii{32, 18, 22};
    double gainX = 0.3;
    double gainY = 0.45;
    double protrusionMm = 7.0;
};

// A lip roll (the incisive muscles): points in the zone ellipsoid (falloff as above) rotate
// about `axis` through `pivot` by falloff × k × maxAngleDeg.
struct RigLipRoll {
    std::string name;
    int parameter = 17;
    Eigen::Vector3d pivot = Eigen::Vector3d::Zero();
    Eigen::Vector3d axis{1, 0, 0};
    double maxAngleDeg = 25.0;
    Eigen::Vector3d zoneCentre = Eigen::Vector3d::Zero();
    Eigen::Vector3d zoneRadii{28, 8, 12};
};

// A point the model moves, at its rest position in the head frame (mm).
struct VirtualMarker {
    std::string name;
    Eigen::Vector3d rest = Eigen::Vector3d::Zero();
    std::optional<double> jawWeight;  // In [0, 1]; nullopt: from the jaw's height rule.
};

// A whole rig. The jaw and muscles act on space, so the virtual markers can be replaced by
// any marker set (calibration does that).
struct RigDefinition {
    std::string name = "default";
    std::string description;
    // Landmark roles ("nose_tip", "mouth_left", "mouth_right", "chin", ...) → virtual marker names.
    std::vector<std::pair<std::string, std::string>> landmarks;
    RigJaw jaw;
    std::vector<RigLinearMuscle> muscles;
    RigSphincter sphincter;
    std::vector<RigLipRoll> rolls;
    RigParameters lower{};
    RigParameters upper{};
    std::vector<VirtualMarker> markers;
};

// kInvalidArgument naming the offending part (`where` = "rig <name>") for: a parameter index
// outside 0-18, a non-positive radius, lower > upper, a non-finite number, a zero axis, a jaw
// weight outside [0, 1], duplicate marker names, weightTopY <= weightBottomY, or a parameter
// that no part of the rig drives.
void validateRig(const RigDefinition& rig);

}  // namespace prosodb::fitting
