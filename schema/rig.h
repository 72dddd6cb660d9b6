// schema/rig.h: a face rig as plain values (jaw, muscles, bounds, virtual markers) and the 19
// parameter names; the model that moves it is fitting::FaceRig.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace prosodb::schema {

// The thesis's parameters k0...k18, in its order.
inline constexpr int kRigParameters = 19;
using RigParameters = std::array<double, kRigParameters>;

// "OPEN_JAW", "JAW_IN", ... "INCISIVE_INF", indexed k0...k18.
const std::array<std::string, kRigParameters>& rigParameterNames();

// The index of a parameter name (exact, upper case), or nullopt.
std::optional<int> findRigParameter(std::string_view name);

// A point or direction in the head frame (mm; x to the speaker's left, y up, z forward). Plain
// values so that the rig needs no linear algebra library; fitting maps it onto Eigen.
struct Vec3 {
    double x = 0.0;
    double y = 0.0;
    double z = 0.0;

    bool operator==(const Vec3&) const = default;
};

// The jaw, in the head frame. A point p moves by its jaw weight w: rotated by
// w × OPEN_JAW × maxOpenDeg about the hinge axis through `pivot`, then translated by
// w × (JAW_IN × inPerUnit + JAW_SIDE × sidePerUnit).
struct RigJaw {
    Vec3 pivot{0, 20, -85};
    Vec3 axis{1, 0, 0};  // Normalised by the model; positive rotation opens.
    double maxOpenDeg = 40.0;
    Vec3 inPerUnit{0, 0, -10};  // mm per unit of JAW_IN.
    Vec3 sidePerUnit{8, 0, 0};  // mm per unit of JAW_SIDE.
    // Markers without their own jaw weight get a smoothstep of height: 0 at or above
    // weightTopY, 1 at or below weightBottomY (mm, weightTopY > weightBottomY).
    double weightTopY = 3.0;
    double weightBottomY = -12.0;

    bool operator==(const RigJaw&) const = default;
};

// A linear muscle: contraction k pulls skin near the insertion towards the bony attachment
// by k × strengthMm × (1 − r²)², r = distance to the insertion / radiusMm (0 beyond).
// `mirrored` adds the same muscle reflected in x (x → −x) under the same parameter.
struct RigLinearMuscle {
    std::string name;
    int parameter = 0;  // 0-18.
    Vec3 attachment;
    Vec3 insertion;
    double radiusMm = 20.0;
    double strengthMm = 8.0;
    bool mirrored = false;

    bool operator==(const RigLinearMuscle&) const = default;
};

// The orbicularis oris as a sphincter: inside the ellipsoid (centre, radii) with falloff
// f = (1 − r²)², ORB_ORIS k moves the jaw-displaced point q by
// k × f × (−gainX (q − c).x, −gainY (q − c).y, protrusionMm): the opening narrows and the
// lips push forward, more when the jaw is open.
struct RigSphincter {
    int parameter = 3;
    Vec3 centre;
    Vec3 radii{32, 18, 22};
    double gainX = 0.3;
    double gainY = 0.45;
    double protrusionMm = 7.0;

    bool operator==(const RigSphincter&) const = default;
};

// A lip roll (the incisive muscles): points in the zone ellipsoid (falloff as above) rotate
// about `axis` through `pivot` by falloff × k × maxAngleDeg.
struct RigLipRoll {
    std::string name;
    int parameter = 17;
    Vec3 pivot;
    Vec3 axis{1, 0, 0};
    double maxAngleDeg = 25.0;
    Vec3 zoneCentre;
    Vec3 zoneRadii{28, 8, 12};

    bool operator==(const RigLipRoll&) const = default;
};

// A point the model moves, at its rest position in the head frame (mm).
struct VirtualMarker {
    std::string name;
    Vec3 rest;
    std::optional<double> jawWeight;  // In [0, 1]; nullopt: from the jaw's height rule.

    bool operator==(const VirtualMarker&) const = default;
};

// A whole rig. The jaw and muscles act on space, so the virtual markers can be replaced by
// any marker set (calibration does that). The rules a usable rig obeys are the model's:
// fitting::validateRig.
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

    bool operator==(const RigDefinition&) const = default;
};

}  // namespace prosodb::schema
