// importers/emur_bundle_list.cpp: bundle lists through nlohmann-json.
#include "importers/emur_bundle_list.h"

#include <set>
#include <utility>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "importers/emudb.h"
#include "importers/internal/json_path.h"
#include "schema/error.h"

namespace prosodb::importers {

namespace {
constexpr std::string_view kBundleListSuffix = "_bundleList.json";
}  // namespace

std::vector<EmurBundleListEntry> parseEmurBundleList(std::string_view text,
                                                     const std::string& where) {
    const internal::JsonPathReader reader(where);
    const nlohmann::json doc = reader.parse(std::string(text));
    if (!doc.is_array()) reader.fail("", "expected an array of bundles");
    std::vector<EmurBundleListEntry> out;
    std::set<std::pair<std::string, std::string>> seen;
    for (std::size_t i = 0; i < doc.size(); ++i) {
        const std::string path = fmt::format("[{}]", i);
        const nlohmann::json& e = doc[i];
        EmurBundleListEntry entry;
        entry.session = reader.text(reader.member(e, path, "session"), path + ".session");
        entry.name = reader.text(reader.member(e, path, "name"), path + ".name");
        if (entry.session.empty() || entry.name.empty())
            reader.fail(path, "the session and the bundle name must not be empty");
        if (e.contains("comment") && !e["comment"].is_null())
            entry.comment = reader.text(e["comment"], path + ".comment");
        if (e.contains("finishedEditing") && !e["finishedEditing"].is_null()) {
            if (!e["finishedEditing"].is_boolean())
                reader.fail(path + ".finishedEditing", "expected true or false");
            entry.finishedEditing = e["finishedEditing"].get<bool>();
        }
        if (!seen.emplace(entry.session, entry.name).second)
            reader.fail(path,
                        fmt::format("bundle {}/{} is listed twice", entry.session, entry.name));
        out.push_back(std::move(entry));
    }
    return out;
}

std::vector<EmurBundleListEntry> readEmurBundleList(const std::filesystem::path& file) {
    return parseEmurBundleList(readTextFile(file), file.string());
}

std::string emurBundleListJson(std::span<const EmurBundleListEntry> entries) {
    // In emuR's column order, which nlohmann::json's sorted objects would lose.
    nlohmann::ordered_json doc = nlohmann::ordered_json::array();
    for (const EmurBundleListEntry& e : entries) {
        nlohmann::ordered_json row;
        row["session"] = e.session;
        row["name"] = e.name;
        row["comment"] = e.comment;
        row["finishedEditing"] = e.finishedEditing;
        doc.push_back(std::move(row));
    }
    return doc.dump(2) + "\n";
}

std::string bundleListAnnotator(const std::filesystem::path& file) {
    const std::string name = file.filename().string();
    if (name.size() <= kBundleListSuffix.size() ||
        name.compare(name.size() - kBundleListSuffix.size(), kBundleListSuffix.size(),
                     kBundleListSuffix) != 0)
        return "";
    return name.substr(0, name.size() - kBundleListSuffix.size());
}

std::string bundleListFileName(const std::string& annotator) {
    return annotator + std::string(kBundleListSuffix);
}

}  // namespace prosodb::importers
