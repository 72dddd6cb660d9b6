// app/pipeline/viseme_targets_file.cpp: viseme-target JSON reading with nlohmann-json.
#include "app/pipeline/viseme_targets_file.h"

#include <cstdlib>
#include <fstream>
#include <initializer_list>
#include <sstream>

#include <nlohmann/json.hpp>

#include "app/pipeline/rig_file.h"
#include "app/platform/data_dir.h"
#include "schema/error.h"

namespace prosodb::pipeline {

namespace {

using nlohmann::json;

class TargetsReader {
public:
    explicit TargetsReader(std::string where) : m_where(std::move(where)) {}

    [[noreturn]] void fail(const std::string& path, const std::string& what) const {
        throw schema::Error(schema::ErrorKind::kParse, m_where,
                            (path.empty() ? "" : path + ": ") + what);
    }
    void object(const json& v,
                const std::string& path,
                std::initializer_list<const char*> allowed) const {
        if (!v.is_object()) fail(path, "expected an object");
        for (auto it = v.begin(); it != v.end(); ++it) {
            bool known = false;
            for (const char* key : allowed) known = known || it.key() == key;
            if (!known) fail(path.empty() ? it.key() : path + "." + it.key(), "unknown member");
        }
    }
    double number(const json& v, const std::string& path) const {
        if (!v.is_number()) fail(path, "expected a number");
        return v.get<double>();
    }
    double number(const json& object,
                  const std::string& path,
                  const char* key,
                  double fallback) const {
        if (!object.contains(key)) return fallback;
        return number(object.at(key), path + "." + key);
    }
    int parameter(const std::string& name, const std::string& path) const {
        auto index = fitting::findRigParameter(name);
        if (!index)
            fail(path, "unknown parameter \"" + name + "\" (expected OPEN_JAW ... INCISIVE_INF)");
        return *index;
    }

private:
    std::string m_where;
};

struct Defaults {
    double alpha = 1.0;
    double alphaUnlisted = 0.5;
    double thetaBefore = 20.0;
    double thetaAfter = 25.0;
    double exponent = 1.0;
};

fitting::Viseme parseViseme(const TargetsReader& r,
                            const json& v,
                            const std::string& path,
                            const Defaults& d,
                            const fitting::RigParameters& rest) {
    r.object(v, path,
             {"targets", "alpha", "alpha_unlisted", "theta_before", "theta_after", "exponent",
              "dominance", "note"});
    fitting::Dominance listed, unlisted;
    listed.alpha = r.number(v, path, "alpha", d.alpha);
    unlisted.alpha = r.number(v, path, "alpha_unlisted", d.alphaUnlisted);
    listed.thetaBefore = unlisted.thetaBefore = r.number(v, path, "theta_before", d.thetaBefore);
    listed.thetaAfter = unlisted.thetaAfter = r.number(v, path, "theta_after", d.thetaAfter);
    listed.exponent = unlisted.exponent = r.number(v, path, "exponent", d.exponent);
    fitting::Viseme out;
    out.target = rest;
    out.dominance.fill(unlisted);
    if (v.contains("targets")) {
        const json& targets = v["targets"];
        if (!targets.is_object())
            r.fail(path + ".targets", "expected an object of parameter: value");
        for (auto it = targets.begin(); it != targets.end(); ++it) {
            const std::string p = path + ".targets." + it.key();
            const auto k = static_cast<std::size_t>(r.parameter(it.key(), p));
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
            const auto k = static_cast<std::size_t>(r.parameter(it.key(), p));
            r.object(it.value(), p, {"alpha", "theta_before", "theta_after", "exponent"});
            fitting::Dominance& dom = out.dominance[k];
            dom.alpha = r.number(it.value(), p, "alpha", dom.alpha);
            dom.thetaBefore = r.number(it.value(), p, "theta_before", dom.thetaBefore);
            dom.thetaAfter = r.number(it.value(), p, "theta_after", dom.thetaAfter);
            dom.exponent = r.number(it.value(), p, "exponent", dom.exponent);
        }
    }
    return out;
}

}  // namespace

fitting::VisemeTable parseVisemeTargets(const std::string& text, const std::string& where) {
    TargetsReader r(where);
    json doc;
    try {
        doc = json::parse(text);
    } catch (const json::exception& e) {
        r.fail("", std::string("not JSON: ") + e.what());
    }
    r.object(doc, "",
             {"format", "version", "description", "defaults", "rest", "silence_labels", "stress",
              "conditions", "phonemes"});
    if (doc.contains("format") && doc["format"] != "prosodb-viseme-targets")
        r.fail("format", "expected \"prosodb-viseme-targets\"");
    if (doc.contains("version") && doc["version"] != 1)
        r.fail("version", "only version 1 is supported");
    Defaults d;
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
    fitting::VisemeTable table;
    const fitting::RigParameters zero{};
    if (doc.contains("rest")) {
        // The rest viseme's listed and unlisted parameters share one dominance.
        Defaults restDefaults = d;
        restDefaults.alphaUnlisted = doc["rest"].is_object() && doc["rest"].contains("alpha")
                                         ? r.number(doc["rest"]["alpha"], "rest.alpha")
                                         : d.alpha;
        table.rest = parseViseme(r, doc["rest"], "rest", restDefaults, zero);
    } else {
        table.rest =
            parseViseme(r, json::object(), "rest",
                        Defaults{d.alpha, d.alpha, d.thetaBefore, d.thetaAfter, d.exponent}, zero);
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
        const fitting::PhoneSegment split = fitting::phoneSegment(it.key(), 0, 1);
        if (split.stress >= 0 || split.label != it.key())
            r.fail(
                "phonemes." + it.key(),
                "phoneme names carry no stress digit or spaces (stress is scaled by \"stress\")");
        table.phonemes[it.key()] =
            parseViseme(r, it.value(), "phonemes." + it.key(), d, table.rest.target);
    }
    try {
        fitting::validateVisemeTable(table);
    } catch (const schema::Error& e) {
        throw e.within(where);
    }
    return table;
}

std::filesystem::path defaultVisemeTargetsPath() {
    return platform::shippedRigDir() / "viseme_targets.json";
}

fitting::VisemeTable loadVisemeTargets(const std::string& nameOrPath) {
    const std::filesystem::path path =
        nameOrPath == "default" ? defaultVisemeTargetsPath() : std::filesystem::path(nameOrPath);
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw schema::Error(schema::ErrorKind::kIo, path.string(),
                            "cannot read the viseme-target file");
    std::ostringstream text;
    text << in.rdbuf();
    return parseVisemeTargets(text.str(), path.string());
}

}  // namespace prosodb::pipeline
