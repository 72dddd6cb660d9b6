// app/analysis/fitted_rig.cpp: stored rigs compiled, and takes mapped into a fit's rig frame.
#include "app/analysis/fitted_rig.h"

#include <algorithm>
#include <optional>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "db/rig_store.h"
#include "db/take_store.h"
#include "db/track_store.h"
#include "fitting/rig_calibration.h"
#include "importers/rig_file.h"
#include "schema/error.h"
#include "schema/fit.h"

namespace prosodb::analysis {

std::vector<std::size_t> movingMarkers(const fitting::FaceRig& rig) {
    constexpr double kMovesMm = 1e-3;
    const fitting::RigParameters rest = rig.rest();
    Eigen::VectorXd at, restPositions;
    rig.evaluate(rest, restPositions);
    std::vector<bool> moves(rig.markerCount(), false);
    for (int p = 0; p < fitting::kRigParameters; ++p) {
        for (double bound : {rig.lowerBound(p), rig.upperBound(p)}) {
            fitting::RigParameters k = rest;
            k[static_cast<std::size_t>(p)] = bound;
            rig.evaluate(k, at);
            for (std::size_t m = 0; m < rig.markerCount(); ++m) {
                if ((at.segment(static_cast<Eigen::Index>(3 * m), 3) -
                     restPositions.segment(static_cast<Eigen::Index>(3 * m), 3))
                        .norm() > kMovesMm)
                    moves[m] = true;
            }
        }
    }
    std::vector<std::size_t> out;
    for (std::size_t m = 0; m < moves.size(); ++m) {
        if (moves[m]) out.push_back(m);
    }
    return out;
}

fitting::RigDefinition validatedRig(fitting::RigDefinition rig, const std::string& where) {
    try {
        fitting::validateRig(rig);
    } catch (const schema::Error& e) {
        throw e.within(where);
    }
    return rig;
}

fitting::RigDefinition rigFromJson(const std::string& json, const std::string& where) {
    return validatedRig(importers::parseRig(json, where), where);
}

FittedRig loadFittedRig(db::Corpus& corpus, schema::RowId rigId) {
    const schema::Rig stored = corpus.rigs().get(rigId);
    fitting::FaceRig rig(rigFromJson(stored.json, "rig " + stored.name));
    std::vector<std::size_t> moving = movingMarkers(rig);
    return FittedRig{std::move(rig), std::move(moving)};
}

namespace {

// The head poses the fit stored (schema::kHeadPoseTrack of the take's bundle, made by this fit), or
// none: a fit without them, or whose track a later fit of the bundle replaced.
std::vector<fitting::HeadPose> storedHeadPoses(db::Corpus& corpus,
                                               const schema::MocapTake& take,
                                               schema::RowId fitId) {
    const std::optional<schema::Track> track =
        corpus.tracks().find(take.bundleId, schema::kHeadPoseTrack);
    if (!track || track->columns != 6 || track->frames() != take.frames) return {};
    const nlohmann::json settings = nlohmann::json::parse(track->settings, nullptr, false);
    if (settings.is_discarded() || !settings.is_object() ||
        settings.value("fit", schema::RowId{0}) != fitId)
        return {};
    std::vector<fitting::HeadPose> poses(static_cast<std::size_t>(take.frames));
    const double radians = 3.141592653589793 / 180.0;
    for (std::size_t f = 0; f < poses.size(); ++f) {
        const double* v = track->values.data() + 6 * f;
        poses[f].rotation = Eigen::Vector3d(v[0], v[1], v[2]) * radians;
        poses[f].translation = Eigen::Vector3d(v[3], v[4], v[5]);
        poses[f].fitted = poses[f].rotation.allFinite() && poses[f].translation.allFinite();
    }
    return poses;
}

// The measured markers moved by the inverse of the fit's head poses, when it fitted them.
fitting::RigObservations withoutHeadPoses(db::Corpus& corpus,
                                          const schema::MocapTake& take,
                                          const nlohmann::json& settings,
                                          schema::RowId fitId,
                                          fitting::RigObservations observations) {
    if (!fitCorrectedHeadPose(settings.dump())) return observations;
    const auto pivot = settings.find("head_pivot_mm");
    if (pivot == settings.end() || !pivot->is_array() || pivot->size() != 3 ||
        !std::all_of(pivot->begin(), pivot->end(),
                     [](const nlohmann::json& v) { return v.is_number(); }))
        throw schema::Error(schema::ErrorKind::kCorrupt, fmt::format("fit {}", fitId),
                            "its settings fit the head pose but lack a 3-number head_pivot_mm");
    const std::vector<fitting::HeadPose> poses = storedHeadPoses(corpus, take, fitId);
    if (poses.empty()) return observations;
    fitting::removeHeadPoses(observations, poses,
                             Eigen::Vector3d((*pivot)[0].get<double>(), (*pivot)[1].get<double>(),
                                             (*pivot)[2].get<double>()));
    return observations;
}

}  // namespace

fitting::RigObservations fitObservations(db::Corpus& corpus,
                                         const fitting::FaceRig& rig,
                                         schema::RowId takeId,
                                         const std::string& fitSettings,
                                         schema::RowId fitId) {
    const schema::MocapTake take = corpus.takes().get(takeId);
    const nlohmann::json settings = nlohmann::json::parse(fitSettings, nullptr, false);
    if (settings.is_discarded() || !settings.is_object())
        return fitting::observationsFromTake(rig, take);
    if (!settings.contains("calibration"))
        return withoutHeadPoses(corpus, take, settings, fitId,
                                fitting::observationsFromTake(rig, take));
    const std::string where = fmt::format("fit {}", fitId);
    const nlohmann::json& c = settings["calibration"];
    fitting::RigCalibration calibration;
    try {
        const auto rotation = c.at("rotation").get<std::vector<double>>();
        const auto translation = c.at("translation_mm").get<std::vector<double>>();
        if (rotation.size() != 9 || translation.size() != 3) throw std::runtime_error("sizes");
        for (int r = 0; r < 3; ++r)
            for (int col = 0; col < 3; ++col)
                calibration.rotation(r, col) = rotation[static_cast<std::size_t>(3 * r + col)];
        calibration.translation = Eigen::Vector3d(translation[0], translation[1], translation[2]);
        calibration.scale = c.value("scale", 1.0);
    } catch (const std::exception&) {
        throw schema::Error(schema::ErrorKind::kCorrupt, where,
                            "its settings' calibration lacks a 9-number rotation, a 3-number "
                            "translation_mm or a numeric scale");
    }
    return withoutHeadPoses(
        corpus, take, settings, fitId,
        fitting::observationsFromTake(rig, fitting::takeInRigFrame(take, calibration)));
}

bool fitCorrectedHeadPose(const std::string& fitSettings) {
    const nlohmann::json settings = nlohmann::json::parse(fitSettings, nullptr, false);
    if (settings.is_discarded() || !settings.is_object()) return false;
    const auto it = settings.find("head_pose");
    return it != settings.end() && it->is_boolean() && it->get<bool>();
}

}  // namespace prosodb::analysis
