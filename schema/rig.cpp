// schema/rig.cpp: the rig parameters' names.
#include "schema/rig.h"

namespace prosodb::schema {

const std::array<std::string, kRigParameters>& rigParameterNames() {
    static const std::array<std::string, kRigParameters> names{
        "OPEN_JAW",     "JAW_IN",       "JAW_SIDE",     "ORB_ORIS",    "L_RIS",
        "R_RIS",        "L_PLATYSMA",   "R_PLATYSMA",   "L_ZYG",       "R_ZYG",
        "L_LEV_SUP",    "R_LEV_SUP",    "DEP_INF",      "DEP_ORIS",    "MENTALIS",
        "L_BUCCINATOR", "R_BUCCINATOR", "INCISIVE_SUP", "INCISIVE_INF"};
    return names;
}

std::optional<int> findRigParameter(std::string_view name) {
    const auto& names = rigParameterNames();
    for (int i = 0; i < kRigParameters; ++i)
        if (names[static_cast<std::size_t>(i)] == name) return i;
    return std::nullopt;
}

}  // namespace prosodb::schema
