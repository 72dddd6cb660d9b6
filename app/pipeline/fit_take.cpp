// app/pipeline/fit_take.cpp: calibration, solving and storage of rig fits.
#include "app/pipeline/fit_take.h"

#include <cmath>

#include <nlohmann/json.hpp>

#include "app/pipeline/rig_file.h"
#include "db/fit_store.h"
#include "db/rig_store.h"
#include "db/take_store.h"
#include "db/track_store.h"
#include "db/transaction.h"
#include "fitting/grid_search.h"
#include "fitting/lm_solver.h"
#include "importers/file_hash.h"
#include "schema/error.h"

namespace prosodb::pipeline {

namespace {

std::string hashOf(const std::string& text) {
    return importers::sha256({reinterpret_cast<const std::uint8_t*>(text.data()), text.size()});
}

}  // namespace

std::optional<double> takeNoise(const schema::MocapTake& take) {
    const nlohmann::json settings = nlohmann::json::parse(take.settings, nullptr, false);
    if (settings.is_discarded() || !settings.is_object() || !settings.contains("noise_mm")) return std::nullopt;
    const auto& noise = settings["noise_mm"];
    if (!noise.is_object() || !noise.contains("rms") || !noise["rms"].is_number()) return std::nullopt;
    const double v = noise["rms"].get<double>();
    return std::isfinite(v) && v >= 0 ? std::optional<double>(v) : std::nullopt;
}

TakeFitResult fitMocapTake(const schema::MocapTake& take, const fitting::RigDefinition& rig, const FitOptions& options) {
    if (options.method != "lm" && options.method != "grid")
        throw schema::Error(schema::ErrorKind::kInvalidArgument, "fit", "method \"" + options.method + "\" is not lm or grid");
    TakeFitResult out;
    nlohmann::json settings = {{"method", options.method}};
    const schema::MocapTake* observed = &take;
    schema::MocapTake registered;
    if (options.calibrate) {
        fitting::CalibrationOptions c;
        c.start = options.calibrateStart;
        c.end = options.calibrateEnd;
        c.landmarks = options.landmarks;
        c.scale = options.scale;
        out.calibration = fitting::calibrateRig(rig, take, c);
        out.rig = out.calibration->rig;
        out.rig.name = rig.name + "@" + take.name;
        registered = fitting::takeInRigFrame(take, *out.calibration);
        observed = &registered;
        const auto& cal = *out.calibration;
        nlohmann::json rotation = nlohmann::json::array();
        for (int r = 0; r < 3; ++r)
            for (int col = 0; col < 3; ++col) rotation.push_back(cal.rotation(r, col));
        settings["calibration"] = {{"start", options.calibrateStart}, {"end", options.calibrateEnd},
                                   {"landmarks", options.landmarks}, {"landmark_rms_mm", cal.landmarkRmsMm},
                                   {"landmark_count", cal.landmarkCount}, {"scale", cal.scale},
                                   {"rotation", rotation},
                                   {"translation_mm", {cal.translation.x(), cal.translation.y(), cal.translation.z()}},
                                   {"unplaced", cal.unplaced}};
    } else {
        out.rig = rig;
    }
    const fitting::FaceRig faceRig(out.rig);
    const fitting::RigObservations observations = fitting::observationsFromTake(faceRig, *observed);
    for (const std::string& name : faceRig.markerNames())
        if (std::find(take.markerNames.begin(), take.markerNames.end(), name) != take.markerNames.end()) ++out.matchedMarkers;
    if (options.method == "lm") {
        fitting::LmOptions lm;
        lm.smooth = options.smooth;
        lm.huberMm = options.huberMm;
        out.fit = fitting::LmSolver(faceRig, lm).fit(observations);
        settings["smooth"] = options.smooth;
        settings["huber_mm"] = options.huberMm;
        settings["restarts"] = out.fit.restarts;
    } else {
        out.fit = fitting::fitGrid(faceRig, observations);
        settings["lattices"] = "thesis";
    }
    settings["stages"] = out.fit.stageNames;
    settings["iterations"] = out.fit.iterations;
    settings["matched_markers"] = out.matchedMarkers;
    out.noiseMm = options.noiseMm ? options.noiseMm : takeNoise(take);
    if (out.noiseMm) {
        out.noiseFloorMm = fitting::expectedResidualRms(*out.noiseMm, out.matchedMarkers);
        settings["noise_mm"] = *out.noiseMm;
    }
    out.settingsJson = settings.dump();
    return out;
}

StoredFit fitStoredTake(db::Corpus& corpus, schema::RowId takeId, const std::string& rigName, const FitOptions& options) {
    const schema::MocapTake take = corpus.takes().get(takeId);
    fitting::RigDefinition rig;
    if (auto stored = corpus.rigs().find(rigName)) rig = parseRig(stored->json, "rig " + rigName);
    else rig = loadRig(rigName);
    StoredFit out;
    try {
        out.result = fitMocapTake(take, rig, options);
    } catch (const schema::Error& e) {
        throw e.within("take " + std::to_string(takeId));
    }
    const TakeFitResult& r = out.result;

    schema::Rig rigRow;
    rigRow.json = rigToJson(r.rig);
    rigRow.sha256 = hashOf(rigRow.json);
    rigRow.name = r.rig.name;
    std::optional<schema::Rig> existing = corpus.rigs().find(rigRow.name);
    if (existing && existing->sha256 != rigRow.sha256) {
        rigRow.name += "#" + rigRow.sha256.substr(0, 8);
        existing = corpus.rigs().find(rigRow.name);
    }

    schema::Fit fit;
    fit.takeId = takeId;
    fit.method = options.method;
    fit.settings = r.settingsJson;
    fit.frames = r.fit.frames;
    fit.parameters = fitting::kRigParameters;
    fit.stages = r.fit.stages;
    for (const fitting::RigParameters& k : r.fit.values) fit.values.insert(fit.values.end(), k.begin(), k.end());
    fit.errors = r.fit.errors;
    for (fitting::FitOutcome o : r.fit.outcomes) fit.outcomes.push_back(static_cast<std::uint8_t>(o));
    fit.noiseFloor = r.noiseFloorMm;

    const auto& names = fitting::rigParameterNames();
    for (std::size_t j = 0; j <= names.size(); ++j) {
        schema::Track t;
        t.bundleId = take.bundleId;
        t.startTime = take.audioOffset;
        t.frameRate = take.frameRate;
        t.algorithm = "rig-fit-" + options.method;
        if (j < names.size()) {
            t.name = "param:" + names[j];
            for (const fitting::RigParameters& k : r.fit.values) t.values.push_back(k[j]);
        } else {
            t.name = "fit:error_mm";
            t.unit = "mm";
            for (std::int64_t f = 0; f < r.fit.frames; ++f) t.values.push_back(r.fit.error(f, r.fit.stages - 1));
        }
        out.tracks.push_back(std::move(t));
    }

    db::Transaction transaction = corpus.transaction();
    if (existing) {
        rigRow = *existing;
    } else {
        rigRow.id = corpus.rigs().add(rigRow);
    }
    fit.rigId = rigRow.id;
    fit.id = corpus.fits().add(fit);
    for (schema::Track& t : out.tracks) {
        t.settings = nlohmann::json{{"take", takeId}, {"fit", fit.id}, {"rig", rigRow.name}}.dump();
        t.id = corpus.tracks().put(t);
    }
    transaction.commit();
    out.rig = rigRow;
    out.fit = fit;
    return out;
}

}  // namespace prosodb::pipeline
