// importers/emur_bundle_list.h: emuR's bundle lists (bundleLists/<annotator>_bundleList.json in an
// emuDB), the EMU-webApp's list of bundles an annotator works through.
#pragma once

#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace prosodb::importers {

// One row of a bundle list, as emuR's write_bundleList writes it.
struct EmurBundleListEntry {
    std::string session;
    std::string name;  // The bundle.
    std::string comment;
    bool finishedEditing = false;
};

// Parses a bundle list: a JSON array of objects with session and name (strings) and optionally
// comment (a string) and finishedEditing (a boolean), as emuR writes them; other members (the
// EMU-webApp's timeAnchors) are ignored. kParse naming `where` and the entry ("[3].name:
// expected a string") for anything else, and for a bundle listed twice.
std::vector<EmurBundleListEntry> parseEmurBundleList(std::string_view text,
                                                     const std::string& where);
// Reads and parses a file; kIo when it cannot be read.
std::vector<EmurBundleListEntry> readEmurBundleList(const std::filesystem::path& file);

// The JSON emuR's write_bundleList writes (jsonlite, pretty): an array of
// {"session", "name", "comment", "finishedEditing"}.
std::string emurBundleListJson(std::span<const EmurBundleListEntry> entries);

// The annotator a bundle list's file name gives: "anna_bundleList.json" -> "anna"; empty when
// the name does not end in "_bundleList.json".
std::string bundleListAnnotator(const std::filesystem::path& file);

// The file name of an annotator's bundle list: "anna" -> "anna_bundleList.json".
std::string bundleListFileName(const std::string& annotator);

}  // namespace prosodb::importers
