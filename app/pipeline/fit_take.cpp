// app/pipeline/fit_take.cpp: calibration, solving and storage of rig fits.
#include "app/pipeline/fit_take.h"

#include <algorithm>
#include <cmath>

#include <nlohmann/json.hpp>

#include "app/analysis/fitted_rig.h"
#include "app/analysis/synthetic_mark.h"
#include "app/pipeline/rig_lookup.h"
#include "db/fit_store.h"
#include "db/rig_store.h"
#include "db/take_store.h"
#include "db/track_store.h"
#include "db/transaction.h"
#include "fitting/grid_search.h"
#include "fitting/lm_solver.h"
#include "importers/file_hash.h"
#include "importers/rig_file.h"
#include "schema/error.h"

namespace prosodb::pipeline {

namespace {

constexpr double kDegreesPerRadian = 180.0 / 3.141592653589793;

std::string hashOf(const std::string& text) {
    return importers::sha256({reinterpret_cast<const std::uint8_t*>(text.data()), text.size()});
}

// The markers of the rigid object a derived take's noise came from (settings noise_object).
std::vector<std::string> noiseObject(const schema::MocapTake& take) {
    const nlohmann::json settings = nlohmann::json::parse(take.settings, nullptr, false);
    std::vector<std::string> out;
    if (settings.is_discarded() || !settings.is_object() || !settings.contains("noise_object"))
        return out;
    for (const auto& name : settings["noise_object"])
        if (name.is_string()) out.push_back(name.get<std::string>());
    return out;
}

// How far the fitted head poses moved the alignment's head frame: frames fitted, RMS rotation
// (degrees) and RMS translation (mm) of the corrections.
nlohmann::json headPoseSummary(const fitting::TakeFit& fit) {
    double turn = 0, shift = 0;
    std::int64_t n = 0;
    for (const fitting::HeadPose& p : fit.headPoses) {
        if (!p.fitted) continue;
        turn += p.rotation.squaredNorm();
        shift += p.translation.squaredNorm();
        ++n;
    }
    return {{"frames", n},
            {"rms_rotation_deg",
             n ? std::sqrt(turn / static_cast<double>(n)) * kDegreesPerRadian : 0.0},
            {"rms_translation_mm", n ? std::sqrt(shift / static_cast<double>(n)) : 0.0}};
}

// The take without the named markers.
schema::MocapTake withoutMarkers(const schema::MocapTake& take,
                                 const std::vector<std::string>& names) {
    std::vector<std::size_t> keep;
    for (std::size_t i = 0; i < take.markerCount(); ++i)
        if (std::find(names.begin(), names.end(), take.markerNames[i]) == names.end())
            keep.push_back(i);
    schema::MocapTake out = take;
    out.markerNames.clear();
    for (std::size_t i : keep) out.markerNames.push_back(take.markerNames[i]);
    const std::size_t n = take.markerCount(), frames = static_cast<std::size_t>(take.frames);
    out.positions.assign(frames * keep.size() * 3, 0.0f);
    out.valid.assign(frames * keep.size(), 0);
    for (std::size_t f = 0; f < frames; ++f)
        for (std::size_t j = 0; j < keep.size(); ++j) {
            out.valid[f * keep.size() + j] = take.valid[f * n + keep[j]];
            std::copy_n(
                take.positions.begin() + static_cast<std::ptrdiff_t>((f * n + keep[j]) * 3), 3,
                out.positions.begin() + static_cast<std::ptrdiff_t>((f * keep.size() + j) * 3));
        }
    return out;
}

}  // namespace

std::optional<double> takeNoise(const schema::MocapTake& take) {
    const nlohmann::json settings = nlohmann::json::parse(take.settings, nullptr, false);
    if (settings.is_discarded() || !settings.is_object() || !settings.contains("noise_mm"))
        return std::nullopt;
    const auto& noise = settings["noise_mm"];
    if (!noise.is_object() || !noise.contains("rms") || !noise["rms"].is_number())
        return std::nullopt;
    const double v = noise["rms"].get<double>();
    return std::isfinite(v) && v >= 0 ? std::optional<double>(v) : std::nullopt;
}

TakeFitResult fitMocapTake(const schema::MocapTake& take,
                           const fitting::RigDefinition& rig,
                           const FitOptions& options,
                           const fitting::FrameProgress& progress) {
    if (options.method != "lm" && options.method != "grid")
        throw schema::Error(schema::ErrorKind::kInvalidArgument, "fit",
                            "method \"" + options.method + "\" is not lm or grid");
    TakeFitResult out;
    nlohmann::json settings = {{"method", options.method}};
    const schema::MocapTake* observed = &take;
    schema::MocapTake registered;
    if (options.calibrate) {
        // A still object's markers placed as virtual ones would be fitted as part of the face.
        const std::vector<std::string> object = noiseObject(take);
        schema::MocapTake face;
        if (!object.empty()) face = withoutMarkers(take, object);
        const schema::MocapTake& source = object.empty() ? take : face;
        fitting::CalibrationOptions c;
        c.start = options.calibrateStart;
        c.end = options.calibrateEnd;
        c.landmarks = options.landmarks;
        c.scale = options.scale;
        out.calibration = fitting::calibrateRig(rig, source, c);
        out.rig = out.calibration->rig;
        out.rig.name = rig.name + "@" + take.name;
        registered = fitting::takeInRigFrame(source, *out.calibration);
        observed = &registered;
        const auto& cal = *out.calibration;
        nlohmann::json rotation = nlohmann::json::array();
        for (int r = 0; r < 3; ++r)
            for (int col = 0; col < 3; ++col) rotation.push_back(cal.rotation(r, col));
        settings["calibration"] = {
            {"start", options.calibrateStart},
            {"end", options.calibrateEnd},
            {"landmarks", options.landmarks},
            {"landmark_rms_mm", cal.landmarkRmsMm},
            {"landmark_count", cal.landmarkCount},
            {"scale", cal.scale},
            {"rotation", rotation},
            {"translation_mm", {cal.translation.x(), cal.translation.y(), cal.translation.z()}},
            {"unplaced", cal.unplaced}};
    } else {
        out.rig = rig;
    }
    const fitting::FaceRig faceRig(out.rig);
    const fitting::RigObservations observations = fitting::observationsFromTake(faceRig, *observed);
    for (const std::string& name : faceRig.markerNames())
        if (std::find(take.markerNames.begin(), take.markerNames.end(), name) !=
            take.markerNames.end())
            ++out.matchedMarkers;
    if (options.method == "lm") {
        fitting::LmOptions lm;
        lm.smooth = options.smooth;
        lm.huberMm = options.huberMm;
        lm.headPose = options.headPose;
        out.fit = fitting::LmSolver(faceRig, lm).fit(observations, progress);
        settings["smooth"] = options.smooth;
        settings["huber_mm"] = options.huberMm;
        settings["restarts"] = out.fit.restarts;
        settings["head_pose"] = options.headPose;
        if (options.headPose) {
            settings["head_pose_correction"] = headPoseSummary(out.fit);
            settings["head_pivot_mm"] = {out.fit.headPivot.x(), out.fit.headPivot.y(),
                                         out.fit.headPivot.z()};
        }
    } else {
        out.fit = fitting::fitGrid(faceRig, observations, fitting::thesisGridStages(), progress);
        settings["lattices"] = "thesis";
    }
    settings["stages"] = out.fit.stageNames;
    settings["iterations"] = out.fit.iterations;
    settings["matched_markers"] = out.matchedMarkers;
    out.noiseMm = options.noiseMm ? options.noiseMm : takeNoise(take);
    if (out.noiseMm) {
        const double floor = fitting::fitNoiseFloor(out.fit, observations, *out.noiseMm);
        if (std::isfinite(floor)) out.noiseFloorMm = floor;
        settings["noise_mm"] = *out.noiseMm;
    }
    out.settingsJson = settings.dump();
    return out;
}

StoredFit fitStoredTake(db::Corpus& corpus,
                        schema::RowId takeId,
                        const std::string& rigName,
                        const FitOptions& options,
                        const fitting::FrameProgress& progress) {
    const schema::MocapTake take = corpus.takes().get(takeId);
    fitting::RigDefinition rig;
    if (auto stored = corpus.rigs().find(rigName))
        rig = analysis::rigFromJson(stored->json, "rig " + rigName);
    else
        rig = loadRig(rigName);
    StoredFit out;
    try {
        out.result = fitMocapTake(take, rig, options, progress);
    } catch (const schema::Error& e) {
        throw e.within("take " + std::to_string(takeId));
    }
    const TakeFitResult& r = out.result;

    schema::Rig rigRow;
    rigRow.json = importers::rigToJson(r.rig);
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
    // A fit of a synthetic take (or of one aligned from it) is marked as the take is.
    const std::optional<std::string> synthetic = analysis::takeSyntheticNote(corpus, takeId);
    fit.settings = analysis::withSyntheticNote(r.settingsJson, synthetic);
    fit.frames = r.fit.frames;
    fit.parameters = fitting::kRigParameters;
    fit.stages = r.fit.stages;
    for (const fitting::RigParameters& k : r.fit.values)
        fit.values.insert(fit.values.end(), k.begin(), k.end());
    fit.errors = r.fit.errors;
    for (fitting::FitOutcome o : r.fit.outcomes)
        fit.outcomes.push_back(static_cast<std::uint8_t>(o));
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
            for (std::int64_t f = 0; f < r.fit.frames; ++f)
                t.values.push_back(r.fit.error(f, r.fit.stages - 1));
        }
        out.tracks.push_back(std::move(t));
    }
    if (!r.fit.headPoses.empty()) {
        schema::Track t;
        t.bundleId = take.bundleId;
        t.startTime = take.audioOffset;
        t.frameRate = take.frameRate;
        t.algorithm = "rig-fit-" + options.method;
        t.name = kHeadPoseTrack;
        t.columns = 6;
        t.unit = "deg,mm";
        for (const fitting::HeadPose& p : r.fit.headPoses) {
            for (int a = 0; a < 3; ++a) t.values.push_back(p.rotation[a] * kDegreesPerRadian);
            for (int a = 0; a < 3; ++a) t.values.push_back(p.translation[a]);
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
        t.settings = analysis::withSyntheticNote(
            nlohmann::json{{"take", takeId}, {"fit", fit.id}, {"rig", rigRow.name}}.dump(),
            synthetic);
        t.id = corpus.tracks().put(t);
    }
    transaction.commit();
    out.rig = rigRow;
    out.fit = fit;
    return out;
}

}  // namespace prosodb::pipeline
