// tests/fitting/test_rig.h: a small rig built in code (every part, all 19 parameters) for the
// fitting layer's tests.
#pragma once

#include <cmath>
#include <string>

#include "fitting/rig_definition.h"

namespace prosodb::testing {

// Markers on two rings around the mouth (radii 10 and 22 mm), on the chin and the cheeks;
// muscles after the default rig's layout, so that every parameter moves several markers.
inline fitting::RigDefinition makeTestRig() {
    using V = schema::Vec3;
    fitting::RigDefinition rig;
    rig.name = "test";
    auto lr = [&](const std::string& name, V attachment, V insertion, double radius,
                  double strength) {
        const int left = *fitting::findRigParameter("L_" + name),
                  right = *fitting::findRigParameter("R_" + name);
        rig.muscles.push_back({"L_" + name, left, attachment, insertion, radius, strength, false});
        rig.muscles.push_back({"R_" + name, right, V{-attachment.x, attachment.y, attachment.z},
                               V{-insertion.x, insertion.y, insertion.z}, radius, strength, false});
    };
    lr("RIS", {72, -2, -42}, {25, 0, -8}, 24, 9);
    lr("PLATYSMA", {58, -85, -30}, {25, -3, -8}, 26, 9);
    lr("ZYG", {56, 46, -28}, {25, 2, -8}, 24, 11);
    lr("LEV_SUP", {16, 36, -2}, {9, 7, 2}, 14, 7);
    lr("BUCCINATOR", {42, 2, -55}, {25, 0, -8}, 20, 8);
    rig.muscles.push_back({"DEP_INF", 12, {0, -40, 4}, {0, -8, 2}, 17, 7, false});
    rig.muscles.push_back({"DEP_ORIS", 13, {31, -42, -12}, {24, -2, -8}, 15, 8, true});
    rig.muscles.push_back({"MENTALIS", 14, {0, 10, 24}, {0, -24, 0}, 22, 6, false});
    rig.rolls.push_back({"INCISIVE_SUP", 17, {0, 13, -6}, {1, 0, 0}, 25, {0, 6, 1}, {26, 8, 12}});
    rig.rolls.push_back(
        {"INCISIVE_INF", 18, {0, -14, -6}, {1, 0, 0}, -25, {0, -6, 0}, {26, 8, 12}});
    for (int i = 0; i < fitting::kRigParameters; ++i) {
        rig.lower[static_cast<std::size_t>(i)] = 0;
        rig.upper[static_cast<std::size_t>(i)] = 1;
    }
    rig.lower[1] = -0.2;
    rig.upper[1] = 0.2;
    rig.lower[2] = -1;
    const double pi = std::acos(-1.0);
    for (int ring = 0; ring < 2; ++ring) {
        const double rx = ring == 0 ? 20.0 : 30.0, ry = ring == 0 ? 7.0 : 20.0;
        for (int j = 0; j < 12; ++j) {
            const double a = 2 * pi * j / 12;
            const double x = rx * std::cos(a), y = ry * std::sin(a);
            std::string name = "m";
            name += std::to_string(ring);
            name += '_';
            name += std::to_string(j);
            rig.markers.push_back({name, {x, y, -0.02 * x * x}, std::nullopt});
        }
    }
    rig.markers.push_back({"chin", {0, -38, -1}, std::nullopt});
    rig.markers.push_back({"nose", {0, 32, 22}, std::nullopt});
    rig.markers.push_back({"lcheek", {40, 0, -20}, std::nullopt});
    rig.markers.push_back({"rcheek", {-40, 0, -20}, std::nullopt});
    rig.markers.push_back({"ljaw", {30, -27, -18}, std::nullopt});
    rig.markers.push_back({"rjaw", {-30, -27, -18}, std::nullopt});
    rig.landmarks = {
        {"nose_tip", "nose"}, {"chin", "chin"}, {"mouth_left", "m0_0"}, {"mouth_right", "m0_6"}};
    return rig;
}

}  // namespace prosodb::testing
