// app/cli/inspectors.h: how `prosodb inspect` learns each file format, one file per format.
#pragma once

#include <filesystem>
#include <functional>
#include <string>

#include <nlohmann/json.hpp>

namespace prosodb::cli {

// A format file registers itself with a static InspectorRegistration:
//   const InspectorRegistration kC3d{"c3d", 20, looksLikeC3d, inspectC3d};
// `accepts` decides from the path (and, if it likes, the first bytes) whether the file is
// its format; `inspect` returns the summary as JSON with at least "file" and "kind", and
// throws schema::Error for a bad file. Inspectors are tried by ascending order; the audio
// inspector comes last (order 1000) since libsndfile is asked about anything.
struct InspectorRegistration {
    using Accepts = std::function<bool(const std::filesystem::path&)>;
    using Inspect = std::function<nlohmann::json(const std::filesystem::path&)>;
    InspectorRegistration(std::string kind, int order, Accepts accepts, Inspect inspect);
};

// The summary of a file by the first inspector that accepts it. kParse when none does.
nlohmann::json inspectFile(const std::filesystem::path& path);

}  // namespace prosodb::cli
