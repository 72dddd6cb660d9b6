// importers/rig_file.cpp: rig JSON reading and writing with nlohmann-json.
#include "importers/rig_file.h"

#include <fstream>
#include <sstream>

#include "importers/internal/json_path.h"
#include "schema/error.h"

namespace prosodb::importers {

namespace {

using internal::JsonPathReader;
using nlohmann::json;

schema::Vec3 rigVec(const JsonPathReader& r, const json& v, const std::string& path) {
    if (!v.is_array() || v.size() != 3) r.fail(path, "expected an array of 3 numbers (mm)");
    return {r.number(v[0], path + "[0]"), r.number(v[1], path + "[1]"),
            r.number(v[2], path + "[2]")};
}

// object[key], or `fallback` when the member is absent.
schema::Vec3 rigVec(const JsonPathReader& r,
                    const json& object,
                    const std::string& path,
                    const char* key,
                    const schema::Vec3& fallback) {
    if (!object.contains(key)) return fallback;
    return rigVec(r, object.at(key), path + "." + key);
}

// object["parameter"], a parameter name, as its index.
int parameterMember(const JsonPathReader& r, const json& object, const std::string& path) {
    const std::string at = path + ".parameter";
    return r.rigParameter(r.text(r.member(object, path, "parameter"), at), at);
}

json rigVecJson(const schema::Vec3& v) {
    return json::array({v.x, v.y, v.z});
}

}  // namespace

schema::RigDefinition parseRig(const std::string& text, const std::string& where) {
    const JsonPathReader r(where);
    json doc = r.parse(text);
    if (!doc.is_object()) r.fail("", "a rig is a JSON object");
    if (doc.contains("format") && doc["format"] != "prosodb-rig")
        r.fail("format", "expected \"prosodb-rig\"");
    if (doc.contains("units") && doc["units"] != "mm") r.fail("units", "only \"mm\" is supported");
    schema::RigDefinition rig;
    rig.name = r.text(r.member(doc, "", "name"), "name");
    if (doc.contains("description")) rig.description = r.text(doc["description"], "description");
    if (doc.contains("head_frame")) {
        const json& frame = doc["head_frame"];
        if (frame.contains("landmarks")) {
            const json& lm = frame["landmarks"];
            if (!lm.is_object())
                r.fail("head_frame.landmarks", "expected an object of role: marker");
            for (auto it = lm.begin(); it != lm.end(); ++it)
                rig.landmarks.emplace_back(it.key(),
                                           r.text(it.value(), "head_frame.landmarks." + it.key()));
        }
    }
    const json& jaw = r.member(doc, "", "jaw");
    rig.jaw.pivot = rigVec(r, r.member(jaw, "jaw", "pivot"), "jaw.pivot");
    rig.jaw.axis = rigVec(r, jaw, "jaw", "axis", rig.jaw.axis);
    rig.jaw.maxOpenDeg = r.number(jaw, "jaw", "max_open_deg", rig.jaw.maxOpenDeg);
    rig.jaw.inPerUnit = rigVec(r, jaw, "jaw", "in_per_unit_mm", rig.jaw.inPerUnit);
    rig.jaw.sidePerUnit = rigVec(r, jaw, "jaw", "side_per_unit_mm", rig.jaw.sidePerUnit);
    rig.jaw.weightTopY = r.number(jaw, "jaw", "weight_top_y", rig.jaw.weightTopY);
    rig.jaw.weightBottomY = r.number(jaw, "jaw", "weight_bottom_y", rig.jaw.weightBottomY);

    const json& muscles = r.member(doc, "", "muscles");
    if (!muscles.is_array()) r.fail("muscles", "expected an array");
    for (std::size_t i = 0; i < muscles.size(); ++i) {
        const std::string p = "muscles[" + std::to_string(i) + "]";
        const json& m = muscles[i];
        schema::RigLinearMuscle muscle;
        muscle.parameter = parameterMember(r, m, p);
        muscle.name = m.contains("name")
                          ? r.text(m["name"], p + ".name")
                          : schema::rigParameterNames()[static_cast<std::size_t>(muscle.parameter)];
        muscle.attachment = rigVec(r, r.member(m, p, "attachment"), p + ".attachment");
        muscle.insertion = rigVec(r, r.member(m, p, "insertion"), p + ".insertion");
        muscle.radiusMm = r.number(r.member(m, p, "radius_mm"), p + ".radius_mm");
        muscle.strengthMm = r.number(r.member(m, p, "strength_mm"), p + ".strength_mm");
        if (m.contains("mirrored")) {
            if (!m["mirrored"].is_boolean()) r.fail(p + ".mirrored", "expected true or false");
            muscle.mirrored = m["mirrored"].get<bool>();
        }
        rig.muscles.push_back(muscle);
    }
    const json& s = r.member(doc, "", "sphincter");
    rig.sphincter.parameter = parameterMember(r, s, "sphincter");
    rig.sphincter.centre = rigVec(r, r.member(s, "sphincter", "centre"), "sphincter.centre");
    rig.sphincter.radii = rigVec(r, r.member(s, "sphincter", "radii_mm"), "sphincter.radii_mm");
    rig.sphincter.gainX = r.number(s, "sphincter", "gain_x", rig.sphincter.gainX);
    rig.sphincter.gainY = r.number(s, "sphincter", "gain_y", rig.sphincter.gainY);
    rig.sphincter.protrusionMm =
        r.number(s, "sphincter", "protrusion_mm", rig.sphincter.protrusionMm);

    const json& rolls = r.member(doc, "", "lip_rolls");
    if (!rolls.is_array()) r.fail("lip_rolls", "expected an array");
    for (std::size_t i = 0; i < rolls.size(); ++i) {
        const std::string p = "lip_rolls[" + std::to_string(i) + "]";
        const json& l = rolls[i];
        schema::RigLipRoll roll;
        roll.parameter = parameterMember(r, l, p);
        roll.name = l.contains("name")
                        ? r.text(l["name"], p + ".name")
                        : schema::rigParameterNames()[static_cast<std::size_t>(roll.parameter)];
        roll.pivot = rigVec(r, r.member(l, p, "pivot"), p + ".pivot");
        roll.axis = rigVec(r, l, p, "axis", roll.axis);
        roll.maxAngleDeg = r.number(r.member(l, p, "max_angle_deg"), p + ".max_angle_deg");
        roll.zoneCentre = rigVec(r, r.member(l, p, "zone_centre"), p + ".zone_centre");
        roll.zoneRadii = rigVec(r, r.member(l, p, "zone_radii_mm"), p + ".zone_radii_mm");
        rig.rolls.push_back(roll);
    }
    const json& bounds = r.member(doc, "", "bounds");
    if (!bounds.is_object()) r.fail("bounds", "expected an object of parameter: [lower, upper]");
    for (int i = 0; i < schema::kRigParameters; ++i) {
        const std::string& name = schema::rigParameterNames()[static_cast<std::size_t>(i)];
        const json& b = r.member(bounds, "bounds", name.c_str());
        if (!b.is_array() || b.size() != 2) r.fail("bounds." + name, "expected [lower, upper]");
        rig.lower[static_cast<std::size_t>(i)] = r.number(b[0], "bounds." + name + "[0]");
        rig.upper[static_cast<std::size_t>(i)] = r.number(b[1], "bounds." + name + "[1]");
    }
    for (auto it = bounds.begin(); it != bounds.end(); ++it)
        if (!schema::findRigParameter(it.key())) r.fail("bounds." + it.key(), "unknown parameter");

    const json& markers = r.member(doc, "", "markers");
    if (!markers.is_array()) r.fail("markers", "expected an array");
    for (std::size_t i = 0; i < markers.size(); ++i) {
        const std::string p = "markers[" + std::to_string(i) + "]";
        schema::VirtualMarker v;
        v.name = r.text(r.member(markers[i], p, "name"), p + ".name");
        v.rest = rigVec(r, r.member(markers[i], p, "rest"), p + ".rest");
        if (markers[i].contains("jaw_weight"))
            v.jawWeight = r.number(markers[i]["jaw_weight"], p + ".jaw_weight");
        rig.markers.push_back(std::move(v));
    }
    return rig;
}

std::string rigToJson(const schema::RigDefinition& rig) {
    const auto& names = schema::rigParameterNames();
    json doc;
    doc["format"] = "prosodb-rig";
    doc["version"] = 1;
    doc["name"] = rig.name;
    doc["description"] = rig.description;
    doc["units"] = "mm";
    json landmarks = json::object();
    for (const auto& [role, marker] : rig.landmarks) landmarks[role] = marker;
    doc["head_frame"] = {
        {"x", "speaker's left"}, {"y", "up"}, {"z", "forward"}, {"landmarks", landmarks}};
    doc["jaw"] = {{"pivot", rigVecJson(rig.jaw.pivot)},
                  {"axis", rigVecJson(rig.jaw.axis)},
                  {"max_open_deg", rig.jaw.maxOpenDeg},
                  {"in_per_unit_mm", rigVecJson(rig.jaw.inPerUnit)},
                  {"side_per_unit_mm", rigVecJson(rig.jaw.sidePerUnit)},
                  {"weight_top_y", rig.jaw.weightTopY},
                  {"weight_bottom_y", rig.jaw.weightBottomY}};
    json muscles = json::array();
    for (const auto& m : rig.muscles)
        muscles.push_back({{"name", m.name},
                           {"parameter", names[static_cast<std::size_t>(m.parameter)]},
                           {"attachment", rigVecJson(m.attachment)},
                           {"insertion", rigVecJson(m.insertion)},
                           {"radius_mm", m.radiusMm},
                           {"strength_mm", m.strengthMm},
                           {"mirrored", m.mirrored}});
    doc["muscles"] = muscles;
    const auto& s = rig.sphincter;
    doc["sphincter"] = {{"parameter", names[static_cast<std::size_t>(s.parameter)]},
                        {"centre", rigVecJson(s.centre)},
                        {"radii_mm", rigVecJson(s.radii)},
                        {"gain_x", s.gainX},
                        {"gain_y", s.gainY},
                        {"protrusion_mm", s.protrusionMm}};
    json rolls = json::array();
    for (const auto& l : rig.rolls)
        rolls.push_back({{"name", l.name},
                         {"parameter", names[static_cast<std::size_t>(l.parameter)]},
                         {"pivot", rigVecJson(l.pivot)},
                         {"axis", rigVecJson(l.axis)},
                         {"max_angle_deg", l.maxAngleDeg},
                         {"zone_centre", rigVecJson(l.zoneCentre)},
                         {"zone_radii_mm", rigVecJson(l.zoneRadii)}});
    doc["lip_rolls"] = rolls;
    json bounds = json::object();
    for (std::size_t i = 0; i < names.size(); ++i)
        bounds[names[i]] = json::array({rig.lower[i], rig.upper[i]});
    doc["bounds"] = bounds;
    json markers = json::array();
    for (const auto& v : rig.markers) {
        json m = {{"name", v.name}, {"rest", rigVecJson(v.rest)}};
        if (v.jawWeight) m["jaw_weight"] = *v.jawWeight;
        markers.push_back(m);
    }
    doc["markers"] = markers;
    return doc.dump(1);
}

schema::RigDefinition readRigFile(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw schema::Error(schema::ErrorKind::kIo, path.string(), "cannot read the rig file");
    std::ostringstream text;
    text << in.rdbuf();
    return parseRig(text.str(), path.string());
}

}  // namespace prosodb::importers
