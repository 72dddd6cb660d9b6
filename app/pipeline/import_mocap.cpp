// app/pipeline/import_mocap.cpp: read, convert to mm, store.
#include "app/pipeline/import_mocap.h"

#include <cmath>
#include <system_error>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "app/analysis/synthetic_mark.h"
#include "app/pipeline/synth_mocap.h"
#include "db/session_store.h"
#include "db/take_store.h"
#include "db/transaction.h"
#include "importers/c3d_reader.h"
#include "importers/trc_file.h"
#include "schema/error.h"

namespace prosodb::pipeline {

namespace {

using schema::Error;
using schema::ErrorKind;

double millimetresPer(const std::string& units, const std::filesystem::path& file) {
    if (units == "mm" || units.empty()) return 1.0;
    if (units == "cm") return 10.0;
    if (units == "m") return 1000.0;
    if (units == "in") return 25.4;
    throw Error(ErrorKind::kUnsupported, file.string(),
                fmt::format("point units '{}' are not mm, cm, m or in", units));
}

}  // namespace

schema::MocapTake readMocapFile(const std::filesystem::path& file) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(file, ec))
        throw Error(ErrorKind::kIo, file.string(), "no such file");
    schema::MocapTake take;
    take.sourceFile = std::filesystem::absolute(file).string();
    take.name = file.stem().string();
    std::string units;
    if (importers::looksLikeC3d(file)) {
        importers::C3dData d = importers::readC3d(file);
        // prosodb synth-mocap's takes stay marked as synthetic in the corpus.
        if (auto note = syntheticNote(d))
            take.settings = nlohmann::json{{analysis::kSyntheticSetting, *note}}.dump();
        take.frameRate = d.frameRate;
        take.frames = d.frames;
        take.markerNames = std::move(d.labels);
        take.positions = std::move(d.positions);
        take.valid = std::move(d.valid);
        units = d.units;
    } else if (importers::looksLikeTrc(file)) {
        importers::TrcData d = importers::readTrc(file);
        take.frameRate = d.dataRate;
        take.frames = d.frames;
        take.markerNames = std::move(d.markers);
        take.positions = std::move(d.positions);
        take.valid = std::move(d.valid);
        units = d.units;
    } else {
        throw Error(ErrorKind::kParse, file.string(),
                    "neither a C3D file (no 0x50 key) nor a TRC file (no PathFileType)");
    }
    const double factor = millimetresPer(units, file);
    if (factor != 1.0) {
        for (float& v : take.positions) v = static_cast<float>(v * factor);
    }
    return take;
}

schema::Bundle findBundle(db::Corpus& corpus,
                          const std::string& session,
                          const std::string& bundle) {
    db::SessionStore& sessions = corpus.sessions();
    if (!session.empty()) {
        if (auto b = sessions.findBundle(session, bundle)) return *b;
        throw Error(ErrorKind::kNotFound, fmt::format("bundle {}/{}", session, bundle),
                    "no such bundle");
    }
    std::vector<schema::Bundle> found;
    for (const schema::Session& s : sessions.sessions()) {
        if (auto b = sessions.findBundle(s.name, bundle)) found.push_back(*b);
    }
    if (found.empty())
        throw Error(ErrorKind::kNotFound, fmt::format("bundle {}", bundle),
                    "no session has such a bundle");
    if (found.size() > 1) {
        throw Error(ErrorKind::kConflict, fmt::format("bundle {}", bundle),
                    fmt::format("{} sessions have a bundle of that name; say which with --session",
                                found.size()));
    }
    return found.front();
}

schema::MocapTake importMocap(db::Corpus& corpus,
                              const std::filesystem::path& file,
                              const MocapImportOptions& options) {
    if (options.bundle.empty())
        throw Error(ErrorKind::kInvalidArgument, "import mocap", "no bundle given");
    if (!std::isfinite(options.offset))
        throw Error(ErrorKind::kInvalidArgument, "import mocap",
                    "offset is not a finite number of seconds");
    schema::MocapTake take = readMocapFile(file);
    if (!options.name.empty()) take.name = options.name;
    take.audioOffset = options.offset;
    db::Transaction transaction = corpus.transaction();
    take.bundleId = findBundle(corpus, options.session, options.bundle).id;
    try {
        take.id = corpus.takes().add(take);
    } catch (const Error& e) {
        throw e.within(file.string());
    }
    transaction.commit();
    return take;
}

}  // namespace prosodb::pipeline
