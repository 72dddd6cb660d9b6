// importers/internal/json_path.h: reading nlohmann-json values with the JSON path of each, so that
// the rig and viseme-target readers' errors say where ("muscles[2].radius_mm"). Private to
// importers.
#pragma once

#include <initializer_list>
#include <string>
#include <utility>

#include <nlohmann/json.hpp>

#include "schema/error.h"
#include "schema/rig.h"

namespace prosodb::importers::internal {

// Every failure is kParse with `where` = the document's name and the message "<path>: <what>"
// (just "<what>" at the top level, path ""). Paths join members with '.' and indices with [i].
class JsonPathReader {
public:
    using json = nlohmann::json;

    explicit JsonPathReader(std::string where) : m_where(std::move(where)) {}

    [[noreturn]] void fail(const std::string& path, const std::string& what) const {
        throw schema::Error(schema::ErrorKind::kParse, m_where,
                            (path.empty() ? "" : path + ": ") + what);
    }

    // The document; "not JSON: <parser's message>" when it is not.
    json parse(const std::string& text) const {
        try {
            return json::parse(text);
        } catch (const json::exception& e) {
            fail("", std::string("not JSON: ") + e.what());
        }
    }

    // object[key], which must exist; `object` must be an object.
    const json& member(const json& object, const std::string& path, const char* key) const {
        if (!object.is_object()) fail(path, "expected an object");
        auto it = object.find(key);
        if (it == object.end()) fail(path, std::string("missing member \"") + key + "\"");
        return *it;
    }

    // Refuses a value that is not an object, or has a member not in `allowed`.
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

    // object[key] as a number, or `fallback` when there is no such member.
    double number(const json& object,
                  const std::string& path,
                  const char* key,
                  double fallback) const {
        if (!object.contains(key)) return fallback;
        return number(object.at(key), path + "." + key);
    }

    std::string text(const json& v, const std::string& path) const {
        if (!v.is_string()) fail(path, "expected a string");
        return v.get<std::string>();
    }

    // The index (0-18) of a rig parameter name.
    int rigParameter(const std::string& name, const std::string& path) const {
        auto index = schema::findRigParameter(name);
        if (!index)
            fail(path, "unknown parameter \"" + name + "\" (expected OPEN_JAW ... INCISIVE_INF)");
        return *index;
    }

private:
    std::string m_where;
};

}  // namespace prosodb::importers::internal
