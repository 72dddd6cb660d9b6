// tests/support/include_rules.cpp: classifies each file and each include by layer, then applies the
// rules in order.
#include "tests/support/include_rules.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <string_view>

namespace prosodb::testing {
namespace {

namespace fs = std::filesystem;

// The layers, by the folder that holds them; longest prefixes first so that app/x wins over app.
constexpr std::array<std::pair<std::string_view, std::string_view>, 11> kLayerFolders{{
    {"app/platform/", "platform"},
    {"app/analysis/", "analysis"},
    {"app/pipeline/", "pipeline"},
    {"app/charts/", "charts"},
    {"app/cli/", "cli"},
    {"app/studio/", "studio"},
    {"schema/", "schema"},
    {"dsp/", "dsp"},
    {"fitting/", "fitting"},
    {"db/", "db"},
    {"importers/", "importers"},
}};

// What each layer may include (besides itself), from DESIGN.md §2's table.
const std::map<std::string, std::set<std::string>, std::less<>>& allowedLayers() {
    static const std::map<std::string, std::set<std::string>, std::less<>> allowed{
        {"schema", {}},
        {"dsp", {"schema"}},
        {"fitting", {"schema"}},
        {"db", {"schema"}},
        {"importers", {"schema"}},
        {"platform", {"schema"}},
        {"analysis", {"schema", "dsp", "fitting", "db", "importers", "platform"}},
        {"pipeline", {"schema", "dsp", "fitting", "db", "importers", "platform", "analysis"}},
        {"charts", {"schema", "dsp", "fitting", "db", "importers", "platform", "analysis"}},
        {"cli",
         {"schema", "dsp", "fitting", "db", "importers", "platform", "analysis", "pipeline",
          "charts"}},
        {"studio",
         {"schema", "dsp", "fitting", "db", "importers", "platform", "analysis", "pipeline",
          "charts"}},
    };
    return allowed;
}

std::string layerOf(std::string_view path) {
    for (const auto& [folder, layer] : kLayerFolders) {
        if (path.starts_with(folder)) return std::string(layer);
    }
    return {};
}

// The folder a layer's files live in ("db/", "app/analysis/").
std::string folderOf(std::string_view layer) {
    for (const auto& [folder, name] : kLayerFolders) {
        if (name == layer) return std::string(folder);
    }
    return {};
}

bool isInternal(std::string_view path, std::string_view layer) {
    return path.starts_with(folderOf(layer) + "internal/");
}

bool isHeader(std::string_view path) {
    return path.ends_with(".h");
}

// Whether `file` (a test, fuzzer or benchmark) may see the internals of `layer`.
bool testSeesInternals(std::string_view file, std::string_view layer) {
    if (file.starts_with("tests/fuzz/") || file.starts_with("tests/bench/")) return true;
    const std::string folder = folderOf(layer);
    return file.starts_with("tests/" + folder) ||
           file.starts_with("tests/" + std::string(layer) + "/");
}

// The rule a project include breaks, or empty.
std::string projectRule(const std::string& file, const std::string& include) {
    const std::string fileLayer = layerOf(file);
    const std::string includedLayer = layerOf(include);
    const bool isTest = file.starts_with("tests/");
    if (includedLayer.empty()) {
        if (include.starts_with("tests/")) {
            return isTest ? std::string() : "only tests include tests/ headers";
        }
        return "includes are root-relative (schema/, dsp/, fitting/, db/, importers/, app/..., "
               "tests/)";
    }
    if (isInternal(include, includedLayer)) {
        const bool sameLayer = fileLayer == includedLayer;
        if (!sameLayer && !(isTest && testSeesInternals(file, includedLayer))) {
            return folderOf(includedLayer) + "internal/ is private to " + includedLayer +
                   " and its tests";
        }
    }
    if (isTest || fileLayer == includedLayer) return {};
    const auto& allowed = allowedLayers().at(fileLayer);
    if (allowed.count(includedLayer) == 0) return fileLayer + " may not depend on " + includedLayer;
    return {};
}

// The rule a system or third-party include breaks, or empty.
std::string systemRule(const std::string& file, const std::string& include) {
    const std::string layer = layerOf(file);
    const bool isTest = file.starts_with("tests/");
    const bool publicHeader = isHeader(file) && !layer.empty() && !isInternal(file, layer);
    struct Owned {
        std::string_view header;
        std::string_view owner;
    };
    static constexpr std::array<Owned, 3> kOwned{
        {{"sqlite3.h", "db"}, {"fftw3.h", "dsp"}, {"sndfile.h", "importers"}}};
    for (const Owned& owned : kOwned) {
        if (include != owned.header && !(owned.header == "sndfile.h" && include == "sndfile.hh"))
            continue;
        if (isTest) return {};
        if (layer != owned.owner)
            return std::string(include) + " belongs to " + std::string(owned.owner) + " alone";
        if (publicHeader)
            return std::string(include) + " stays out of " + layer +
                   "'s public headers (use internal/)";
        return {};
    }
    const bool qt =
        include.starts_with("Qt") || (include.size() > 1 && include[0] == 'Q' &&
                                      std::isupper(static_cast<unsigned char>(include[1])));
    if (qt) {
        const bool allowedHere =
            layer == "charts" || layer == "studio" || file.starts_with("tests/charts/") ||
            file.starts_with("tests/studio/") || file.starts_with("tests/bench/");
        return allowedHere ? std::string() : "Qt only in app/charts and app/studio";
    }
    if (include.starts_with("Eigen/") &&
        (layer == "schema" || layer == "dsp" || layer == "db" || layer == "importers")) {
        return "Eigen belongs to fitting and the app layers, not " + layer;
    }
    if (include.starts_with("nlohmann/") && publicHeader &&
        (layer == "schema" || layer == "dsp" || layer == "fitting" || layer == "db" ||
         layer == "importers")) {
        return "nlohmann-json stays out of " + layer + "'s public headers";
    }
    return {};
}

std::string relativeName(const fs::path& file, const fs::path& root) {
    return file.lexically_relative(root).generic_string();
}

}  // namespace

std::vector<IncludeViolation> checkIncludeRules(const fs::path& root) {
    static const std::regex includeLine(R"(^\s*#\s*include\s*([<"])([^>"]+)[>"])");
    std::vector<fs::path> files;
    for (const char* top : {"schema", "dsp", "fitting", "db", "importers", "app", "tests"}) {
        std::error_code ec;
        if (!fs::is_directory(root / top, ec)) continue;
        for (auto it = fs::recursive_directory_iterator(root / top, ec);
             it != fs::recursive_directory_iterator(); it.increment(ec)) {
            if (ec) break;
            const fs::path& p = it->path();
            if (it->is_regular_file() && (p.extension() == ".h" || p.extension() == ".cpp"))
                files.push_back(p);
        }
    }
    std::sort(files.begin(), files.end());
    std::vector<IncludeViolation> violations;
    for (const fs::path& path : files) {
        const std::string file = relativeName(path, root);
        std::ifstream in(path);
        std::string text;
        int number = 0;
        while (std::getline(in, text)) {
            ++number;
            std::smatch m;
            if (!std::regex_search(text, m, includeLine)) continue;
            const std::string include = m[2];
            const std::string rule =
                m[1] == "\"" ? projectRule(file, include) : systemRule(file, include);
            if (!rule.empty()) violations.push_back({file, number, include, rule});
        }
    }
    return violations;
}

std::string describe(const IncludeViolation& v) {
    return v.file + ":" + std::to_string(v.line) + ": #include " + v.include + ": " + v.rule;
}

}  // namespace prosodb::testing
