// app/pipeline/fitted_rig.cpp: stored rigs compiled, and takes mapped into a fit's rig frame.
#include "app/pipeline/fitted_rig.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "app/pipeline/rig_file.h"
#include "db/rig_store.h"
#include "db/take_store.h"
#include "fitting/rig_calibration.h"
#include "schema/error.h"

namespace prosodb::pipeline {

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
                if ((at.segment(static_cast<Eigen::Index>(3 * m), 3) - restPositions.segment(static_cast<Eigen::Index>(3 * m), 3)).norm() >
                    kMovesMm)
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

FittedRig loadFittedRig(db::Corpus& corpus, schema::RowId rigId) {
    const schema::Rig stored = corpus.rigs().get(rigId);
    fitting::FaceRig rig(parseRig(stored.json, "rig " + stored.name));
    std::vector<std::size_t> moving = movingMarkers(rig);
    return FittedRig{std::move(rig), std::move(moving)};
}

fitting::RigObservations fitObservations(db::Corpus& corpus, const fitting::FaceRig& rig, schema::RowId takeId,
                                         const std::string& fitSettings, schema::RowId fitId) {
    const schema::MocapTake take = corpus.takes().get(takeId);
    const nlohmann::json settings = nlohmann::json::parse(fitSettings, nullptr, false);
    if (settings.is_discarded() || !settings.is_object() || !settings.contains("calibration"))
        return fitting::observationsFromTake(rig, take);
    const std::string where = fmt::format("fit {}", fitId);
    const nlohmann::json& c = settings["calibration"];
    fitting::RigCalibration calibration;
    try {
        const auto rotation = c.at("rotation").get<std::vector<double>>();
        const auto translation = c.at("translation_mm").get<std::vector<double>>();
        if (rotation.size() != 9 || translation.size() != 3) throw std::runtime_error("sizes");
        for (int r = 0; r < 3; ++r)
            for (int col = 0; col < 3; ++col) calibration.rotation(r, col) = rotation[static_cast<std::size_t>(3 * r + col)];
        calibration.translation = Eigen::Vector3d(translation[0], translation[1], translation[2]);
        calibration.scale = c.value("scale", 1.0);
    } catch (const std::exception&) {
        throw schema::Error(schema::ErrorKind::kCorrupt, where,
                            "its settings' calibration lacks a 9-number rotation, a 3-number translation_mm or a numeric scale");
    }
    return fitting::observationsFromTake(rig, fitting::takeInRigFrame(take, calibration));
}

bool fitCorrectedHeadPose(const std::string& fitSettings) {
    const nlohmann::json settings = nlohmann::json::parse(fitSettings, nullptr, false);
    if (settings.is_discarded() || !settings.is_object()) return false;
    const auto it = settings.find("head_pose");
    return it != settings.end() && it->is_boolean() && it->get<bool>();
}

}  // namespace prosodb::pipeline
