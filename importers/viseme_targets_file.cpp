// importers/viseme_targets_file.cpp: viseme-target JSON reading with nlohmann-json.
#include "importers/viseme_targets_file.h"

#include <cctype>
#include <fstream>
#include <sstream>
#include <string_view>

#include "importers/internal/json_path.h"
#include "schema/error.h"

namespace prosodb::importers {

namespace {

using internal::JsonPathReader;
using nlohmann::json;

// False for a name with surrounding white space or a final stress digit (0-2 after a letter),
// the rule by which fitting::phoneSegment splits a label: such a key would never be looked up.
bool isBarePhoneme(std::string_view name) {
    if (!name.empty() && (std::isspace(static_cast<unsigned char>(name.front())) ||
                          std::isspace(static_cast<unsigned char>(name.back()))))
        return false;
    return !(name.size() >= 2 && name.back() >= '0' && name.back() <= '2' &&
             std::isalpha(static_cast<unsigned char>(name[name.size() - 2])));
}

// The document's "defaults", which each viseme's own members override.
struct TargetDefaults {
    double alpha = 1.0;
    double alphaUnlisted = 0.5;
    double thetaBefore = 20.0;
    double thetaAfter = 25.0;
    double exponent = 1.0;
};

schema::Viseme readViseme(const JsonPathReader& r,
                          const json& v,
                          const std::string& path,
                          const TargetDefaults& d,
                          const schema::RigParameters& rest) {
    r.object(v, path,
             {"targets", "alpha", "alpha_unlisted", "theta_before", "theta_after", "exponent",
              "dominance", "note"});
    schema::Dominance listed, unlisted;
    listed.alpha = r.number(v, path, "alpha", d.alpha);
    unlisted.alpha = r.number(v, path, "alpha_unlisted", d.alphaUnlisted);
    listed.thetaBefore = unlisted.thetaBefore = r.number(v, path, "theta_before", d.thetaBefore);
    listed.thetaAfter = unlisted.thetaAfter = r.number(v, path, "theta_after", d.thetaAfter);
    listed.exponent = unlisted.exponent = r.number(v, path, "exponent", d.exponent);
    schema::Viseme out;
    out.target = rest;
    out.dominance.fill(unlisted);
    if (v.contains("targets")) {
        const json& targets = v["targets"];
        if (!targets.is_object())
            r.fail(path + ".targets", "expected an object of parameter: value");
        for (auto it = targets.begin(); it != targets.end(); ++it) {
            const std::string p = path + ".targets." + it.key();
            const auto k = static_cast<std::size_t>(r.rigParameter(it.key(), p));
            out.target[k] = r.number(it.value(), p);
            out.dominance[k] = listed;
        }
    }
    if (v.contains("dominance")) {
        const json& overrides = v["dominance"];
        if (!overrides.is_object())
            r.fail(path + ".dominance",
                   "expected an object of parameter: {alpha, theta_before, ...}");
        for (auto it = overrides.begin(); it != overrides.end(); ++it) {
            const std::string p = path + ".dominance." + it.key();
            const auto k = static_cast<std::size_t>(r.rigParameter(it.key(), p));
            r.object(it.value(), p, {"alpha", "theta_before", "theta_after", "exponent"});
            schema::Dominance& dom = out.dominance[k];
            dom.alpha = r.number(it.value(), p, "alpha", dom.alpha);
            dom.thetaBefore = r.number(it.value(), p, "theta_before", dom.thetaBefore);
            dom.thetaAfter = r.number(it.value(), p, "theta_after", dom.thetaAfter);
            dom.exponent = r.number(it.value(), p, "exponent", dom.exponent);
        }
    }
    return out;
}

}  // namespace

schema::VisemeTable parseVisemeTargets(const std::string& text, const std::string& where) {
    const JsonPathReader r(where);
    json doc = r.parse(text);
    r.object(doc, "",
             {"format", "version", "description", "defaults", "rest", "silence_labels", "stress",
              "conditions", "phonemes"});
    if (doc.contains("format") && doc["format"] != "prosodb-viseme-targets")
        r.fail("format", "expected \"prosodb-viseme-targets\"");
    if (doc.contains("version") && doc["version"] != 1)
        r.fail("version", "only version 1 is supported");
    TargetDefaults d;
    if (doc.contains("defaults")) {
        const json& v = doc["defaults"];
        r.object(v, "defaults",
                 {"alpha", "alpha_unlisted", "theta_before", "theta_after", "exponent"});
        d.alpha = r.number(v, "defaults", "alpha", d.alpha);
        d.alphaUnlisted = r.number(v, "defaults", "alpha_unlisted", d.alphaUnlisted);
        d.thetaBefore = r.number(v, "defaults", "theta_before", d.thetaBefore);
        d.thetaAfter = r.number(v, "defaults", "theta_after", d.thetaAfter);
        d.exponent = r.number(v, "defaults", "exponent", d.exponent);
    }
    schema::VisemeTable table;
    const schema::RigParameters zero{};
    if (doc.contains("rest")) {
        // The rest viseme's listed and unlisted parameters share one dominance.
        TargetDefaults restDefaults = d;
        restDefaults.alphaUnlisted = doc["rest"].is_object() && doc["rest"].contains("alpha")
                                         ? r.number(doc["rest"]["alpha"], "rest.alpha")
                                         : d.alpha;
        table.rest = readViseme(r, doc["rest"], "rest", restDefaults, zero);
    } else {
        table.rest = readViseme(
            r, json::object(), "rest",
            TargetDefaults{d.alpha, d.alpha, d.thetaBefore, d.thetaAfter, d.exponent}, zero);
    }
    if (doc.contains("silence_labels")) {
        const json& labels = doc["silence_labels"];
        if (!labels.is_array()) r.fail("silence_labels", "expected an array of strings");
        for (std::size_t i = 0; i < labels.size(); ++i) {
            if (!labels[i].is_string())
                r.fail("silence_labels[" + std::to_string(i) + "]", "expected a string");
            table.silenceLabels.push_back(labels[i].get<std::string>());
        }
    } else {
        table.silenceLabels = {"", "sil", "pau", "sp"};
    }
    if (doc.contains("stress")) {
        const json& s = doc["stress"];
        r.object(s, "stress", {"0", "1", "2", "unmarked"});
        for (std::size_t i = 0; i < 3; ++i)
            table.stressScale[i] =
                r.number(s, "stress", std::to_string(i).c_str(), table.stressScale[i]);
        table.unmarkedStress = r.number(s, "stress", "unmarked", table.unmarkedStress);
    }
    table.conditionScale = {{"normal", 1.0}};
    if (doc.contains("conditions")) {
        const json& c = doc["conditions"];
        if (!c.is_object()) r.fail("conditions", "expected an object of condition: scale");
        for (auto it = c.begin(); it != c.end(); ++it)
            table.conditionScale[it.key()] = r.number(it.value(), "conditions." + it.key());
    }
    if (!doc.contains("phonemes")) r.fail("", "missing member \"phonemes\"");
    const json& phonemes = doc["phonemes"];
    if (!phonemes.is_object()) r.fail("phonemes", "expected an object of phoneme: viseme");
    for (auto it = phonemes.begin(); it != phonemes.end(); ++it) {
        if (!isBarePhoneme(it.key()))
            r.fail(
                "phonemes." + it.key(),
                "phoneme names carry no stress digit or spaces (stress is scaled by \"stress\")");
        table.phonemes[it.key()] =
            readViseme(r, it.value(), "phonemes." + it.key(), d, table.rest.target);
    }
    return table;
}

schema::VisemeTable readVisemeTargetsFile(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw schema::Error(schema::ErrorKind::kIo, path.string(),
                            "cannot read the viseme-target file");
    std::ostringstream text;
    text << in.rdbuf();
    return parseVisemeTargets(text.str(), path.string());
}

}  // namespace prosodb::importers
