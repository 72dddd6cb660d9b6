// fitting/rig_definition.cpp: rig validation.
#include "fitting/rig_definition.h"

#include <cmath>
#include <set>

#include <fmt/format.h>

#include "schema/error.h"

namespace prosodb::fitting {

namespace {

[[noreturn]] void invalid(const RigDefinition& rig, const std::string& what) {
    throw schema::Error(schema::ErrorKind::kInvalidArgument, "rig " + rig.name, what);
}

bool finite(const schema::Vec3& v) {
    return toEigen(v).allFinite();
}

void checkParameter(const RigDefinition& rig, int parameter, const std::string& part) {
    if (parameter < 0 || parameter >= kRigParameters)
        invalid(rig, fmt::format("{}: parameter index {} is outside 0-18", part, parameter));
}

void checkRadii(const RigDefinition& rig, const schema::Vec3& radii, const std::string& part) {
    if (!finite(radii) || toEigen(radii).minCoeff() <= 0)
        invalid(rig, part + ": radii must be positive mm");
}

}  // namespace

void validateRig(const RigDefinition& rig) {
    std::array<bool, kRigParameters> driven{};
    const RigJaw& jaw = rig.jaw;
    if (!finite(jaw.pivot) || !finite(jaw.axis) || toEigen(jaw.axis).norm() < 1e-9)
        invalid(rig, "jaw: the hinge axis is zero or not finite");
    if (!std::isfinite(jaw.maxOpenDeg) || !finite(jaw.inPerUnit) || !finite(jaw.sidePerUnit))
        invalid(rig, "jaw: a value is not finite");
    if (!(jaw.weightTopY > jaw.weightBottomY))
        invalid(rig, "jaw: weight_top_y must be above weight_bottom_y");
    if (jaw.maxOpenDeg != 0) driven[0] = true;
    if (toEigen(jaw.inPerUnit).norm() > 0) driven[1] = true;
    if (toEigen(jaw.sidePerUnit).norm() > 0) driven[2] = true;
    for (const RigLinearMuscle& m : rig.muscles) {
        const std::string part = "muscle " + m.name;
        checkParameter(rig, m.parameter, part);
        if (!finite(m.attachment) || !finite(m.insertion) || !std::isfinite(m.strengthMm))
            invalid(rig, part + ": a value is not finite");
        if (!(m.radiusMm > 0)) invalid(rig, part + ": radius_mm must be positive");
        if ((toEigen(m.attachment) - toEigen(m.insertion)).norm() < 1e-6)
            invalid(rig, part + ": attachment and insertion coincide");
        if (m.strengthMm != 0) driven[static_cast<std::size_t>(m.parameter)] = true;
    }
    const RigSphincter& s = rig.sphincter;
    checkParameter(rig, s.parameter, "sphincter");
    checkRadii(rig, s.radii, "sphincter");
    if (!finite(s.centre) || !std::isfinite(s.gainX) || !std::isfinite(s.gainY) ||
        !std::isfinite(s.protrusionMm))
        invalid(rig, "sphincter: a value is not finite");
    if (s.gainX != 0 || s.gainY != 0 || s.protrusionMm != 0)
        driven[static_cast<std::size_t>(s.parameter)] = true;
    for (const RigLipRoll& r : rig.rolls) {
        const std::string part = "lip roll " + r.name;
        checkParameter(rig, r.parameter, part);
        checkRadii(rig, r.zoneRadii, part);
        if (!finite(r.pivot) || !finite(r.zoneCentre) || !std::isfinite(r.maxAngleDeg) ||
            !finite(r.axis) || toEigen(r.axis).norm() < 1e-9)
            invalid(rig, part + ": the axis is zero or a value is not finite");
        if (r.maxAngleDeg != 0) driven[static_cast<std::size_t>(r.parameter)] = true;
    }
    for (int i = 0; i < kRigParameters; ++i) {
        const auto u = static_cast<std::size_t>(i);
        if (!std::isfinite(rig.lower[u]) || !std::isfinite(rig.upper[u]) ||
            rig.lower[u] > rig.upper[u])
            invalid(rig, fmt::format("bounds of {}: [{}, {}] is not an interval",
                                     rigParameterNames()[u], rig.lower[u], rig.upper[u]));
        if (!driven[u])
            invalid(rig, fmt::format("no part of the rig drives {}", rigParameterNames()[u]));
    }
    std::set<std::string> names;
    for (const VirtualMarker& v : rig.markers) {
        if (v.name.empty()) invalid(rig, "a virtual marker has no name");
        if (!names.insert(v.name).second)
            invalid(rig, "virtual marker " + v.name + " appears twice");
        if (!finite(v.rest))
            invalid(rig, "virtual marker " + v.name + ": rest position is not finite");
        if (v.jawWeight && !(*v.jawWeight >= 0 && *v.jawWeight <= 1))
            invalid(rig, "virtual marker " + v.name + ": jaw_weight must be in [0, 1]");
    }
    for (const auto& [role, marker] : rig.landmarks)
        if (!names.count(marker))
            invalid(rig, "landmark " + role + " names an unknown virtual marker " + marker);
}

}  // namespace prosodb::fitting
