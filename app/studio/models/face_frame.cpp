// app/studio/models/face_frame.cpp: a bundle's take and fit read once, and the face at a frame.
#include "app/studio/models/face_frame.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "app/analysis/fitted_rig.h"
#include "app/analysis/synthetic_mark.h"
#include "db/fit_store.h"
#include "db/take_store.h"
#include "fitting/rig_fit.h"
#include "schema/error.h"
#include "schema/fit.h"
#include "schema/mocap.h"

namespace prosodb::studio {

namespace {

bool headAligned(const db::TakeSummary& take) {
    return take.derivation.rfind("head-aligned", 0) == 0;
}

// The take drawn when no fit is there: the newest head-aligned one, else the newest.
const db::TakeSummary* preferredTake(const std::vector<db::TakeSummary>& takes) {
    const db::TakeSummary* best = nullptr;
    for (const db::TakeSummary& t : takes) {
        if (!best || (headAligned(t) && !headAligned(*best)) ||
            (headAligned(t) == headAligned(*best) && t.id > best->id))
            best = &t;
    }
    return best;
}

std::string describeTake(const db::TakeSummary& take) {
    return take.derivation.empty() ? take.name : fmt::format("{} ({})", take.name, take.derivation);
}

void grow(FaceBox& box, const FacePoint& p, bool& first) {
    for (std::size_t a = 0; a < 3; ++a) {
        box.low[a] = first ? p[a] : std::min(box.low[a], p[a]);
        box.high[a] = first ? p[a] : std::max(box.high[a], p[a]);
    }
    first = false;
}

}  // namespace

const std::vector<std::string>& mouthOutlineMarkers() {
    static const std::vector<std::string> names{"sk:LMTH", "sk:LOUL", "sk:LIUL", "sk:MUL",
                                                "sk:RIUL", "sk:ROUL", "sk:RMTH", "sk:ROLL",
                                                "sk:RILL", "sk:MLL",  "sk:LILL", "sk:LOLL"};
    return names;
}

FaceFrames::FaceFrames() : m_status("no bundle is open") {}

FaceFrames FaceFrames::load(db::Corpus& corpus, schema::RowId bundleId) {
    FaceFrames out;
    const std::vector<db::TakeSummary> takes = corpus.takes().list(bundleId);
    if (takes.empty()) {
        out.m_status =
            "this bundle has no motion capture take (prosodb import mocap, then prosodb align and "
            "fit)";
        return out;
    }
    std::optional<db::FitSummary> newest;
    const db::TakeSummary* fitTake = nullptr;
    for (const db::TakeSummary& take : takes) {
        for (const db::FitSummary& fit : corpus.fits().list(take.id)) {
            if (!newest || fit.id > newest->id) {
                newest = fit;
                fitTake = &take;
            }
        }
    }
    const db::TakeSummary& chosen = fitTake ? *fitTake : *preferredTake(takes);
    out.m_takeName = chosen.name;
    out.m_takeDescription = describeTake(chosen);
    out.m_frameRate = chosen.frameRate;
    out.m_startTime = chosen.audioOffset;
    out.m_syntheticNote = analysis::takeSyntheticNote(takes, chosen.id).value_or("");
    if (!newest) {
        const schema::MocapTake take = corpus.takes().get(chosen.id);
        out.m_names = take.markerNames;
        out.m_frames = take.frames;
        out.m_positions.assign(take.positions.begin(), take.positions.end());
        out.m_valid = take.valid;
        out.m_status = fmt::format("no fit of take {} (prosodb fit --take {})", take.name, take.id);
    } else {
        const schema::Fit fit = corpus.fits().get(newest->id);
        if (fit.parameters != fitting::kRigParameters || fit.stages < 1) {
            throw schema::Error(
                schema::ErrorKind::kCorrupt, fmt::format("fit {}", fit.id),
                fmt::format("has {} parameters and {} stages, not {} and at least 1",
                            fit.parameters, fit.stages, fitting::kRigParameters));
        }
        analysis::FittedRig fitted = analysis::loadFittedRig(corpus, fit.rigId);
        const fitting::RigObservations observations =
            analysis::fitObservations(corpus, fitted.rig, chosen.id, fit.settings, fit.id);
        out.m_names = fitted.rig.markerNames();
        out.m_frames = observations.frames;
        out.m_positions = observations.positions;
        out.m_valid = observations.valid;
        out.m_fitFrames = fit.frames;
        out.m_parameters = fit.values;
        out.m_solved.resize(static_cast<std::size_t>(fit.frames), 1);
        out.m_storedError.resize(static_cast<std::size_t>(fit.frames));
        for (std::size_t f = 0; f < out.m_solved.size(); ++f) {
            if (f < fit.outcomes.size())
                out.m_solved[f] =
                    fit.outcomes[f] != static_cast<std::uint8_t>(fitting::FitOutcome::kNoMarkers);
            out.m_storedError[f] = fit.errors[f * static_cast<std::size_t>(fit.stages) +
                                              static_cast<std::size_t>(fit.stages - 1)];
        }
        if (auto note = analysis::settingsSyntheticNote(fit.settings)) out.m_syntheticNote = *note;
        out.m_fitDescription =
            fmt::format("fit {} ({}), rig {}", fit.id, fit.method, fitted.rig.definition().name);
        out.m_rig = std::make_shared<const fitting::FaceRig>(std::move(fitted.rig));
        out.m_headPose = analysis::fitCorrectedHeadPose(fit.settings);
        out.m_status.clear();
    }
    for (const std::string& name : mouthOutlineMarkers()) {
        const auto it = std::find(out.m_names.begin(), out.m_names.end(), name);
        if (it != out.m_names.end())
            out.m_outline.push_back(static_cast<std::size_t>(it - out.m_names.begin()));
    }
    if (out.m_outline.size() < 3) out.m_outline.clear();
    out.computeBoxes();
    return out;
}

double FaceFrames::endTime() const {
    return m_startTime + static_cast<double>(std::max<std::int64_t>(m_frames - 1, 0)) / m_frameRate;
}

std::optional<std::int64_t> FaceFrames::frameAt(double seconds) const {
    if (m_frames <= 0 || !std::isfinite(seconds)) return std::nullopt;
    const double position = (seconds - m_startTime) * m_frameRate;
    if (position < -0.5 || position > static_cast<double>(m_frames - 1) + 0.5) return std::nullopt;
    return std::clamp<std::int64_t>(std::llround(position), 0, m_frames - 1);
}

FaceFrame FaceFrames::at(double seconds) const {
    const std::optional<std::int64_t> f = frameAt(seconds);
    return f ? frame(*f) : FaceFrame{};
}

FaceFrame FaceFrames::frame(std::int64_t f) const {
    FaceFrame out;
    if (f < 0 || f >= m_frames) return out;
    const std::size_t markers = m_names.size();
    const auto first = static_cast<std::size_t>(f) * markers;
    out.frame = f;
    out.time = m_startTime + static_cast<double>(f) / m_frameRate;
    out.measured.resize(markers);
    out.measuredValid.assign(m_valid.begin() + static_cast<std::ptrdiff_t>(first),
                             m_valid.begin() + static_cast<std::ptrdiff_t>(first + markers));
    for (std::size_t m = 0; m < markers; ++m) {
        for (std::size_t a = 0; a < 3; ++a) out.measured[m][a] = m_positions[(first + m) * 3 + a];
    }
    const auto fi = static_cast<std::size_t>(f);
    if (!m_rig || f >= m_fitFrames || !m_solved[fi]) return out;
    out.storedErrorMm = m_storedError[fi];
    fitting::RigParameters k{};
    std::copy_n(m_parameters.begin() + static_cast<std::ptrdiff_t>(fi * fitting::kRigParameters),
                fitting::kRigParameters, k.begin());
    Eigen::VectorXd positions;
    m_rig->evaluate(k, positions);
    out.fitted.resize(markers);
    out.parameters = k;
    double sum = 0.0;
    int seen = 0;
    for (std::size_t m = 0; m < markers; ++m) {
        for (std::size_t a = 0; a < 3; ++a)
            out.fitted[m][a] = positions[static_cast<Eigen::Index>(3 * m + a)];
        if (!out.measuredValid[m]) continue;
        const double d =
            std::hypot(out.fitted[m][0] - out.measured[m][0], out.fitted[m][1] - out.measured[m][1],
                       out.fitted[m][2] - out.measured[m][2]);
        sum += d * d;
        ++seen;
        if (seen == 1 || d > out.maxErrorMm) {
            out.maxErrorMm = d;
            out.maxErrorMarker = m;
        }
    }
    out.rmsErrorMm = seen > 0 ? std::sqrt(sum / seen) : std::numeric_limits<double>::quiet_NaN();
    return out;
}

void FaceFrames::computeBoxes() {
    const std::size_t markers = m_names.size();
    bool firstFace = true, firstMouth = true;
    std::vector<bool> inOutline(markers, false);
    for (std::size_t m : m_outline) inOutline[m] = true;
    for (std::size_t i = 0; i < m_valid.size(); ++i) {
        if (!m_valid[i]) continue;
        const FacePoint p{m_positions[3 * i], m_positions[3 * i + 1], m_positions[3 * i + 2]};
        grow(m_faceBox, p, firstFace);
        if (inOutline[i % markers]) grow(m_mouthBox, p, firstMouth);
    }
    if (m_rig) {
        Eigen::VectorXd rest;
        m_rig->evaluate(m_rig->rest(), rest);
        for (std::size_t m = 0; m < markers; ++m) {
            const FacePoint p{rest[static_cast<Eigen::Index>(3 * m)],
                              rest[static_cast<Eigen::Index>(3 * m + 1)],
                              rest[static_cast<Eigen::Index>(3 * m + 2)]};
            grow(m_faceBox, p, firstFace);
            if (inOutline[m]) grow(m_mouthBox, p, firstMouth);
        }
    }
    if (firstMouth) {
        m_mouthBox = m_faceBox;
        return;
    }
    constexpr double kMarginMm = 10.0;
    for (std::size_t a = 0; a < 3; ++a) {
        m_mouthBox.low[a] -= kMarginMm;
        m_mouthBox.high[a] += kMarginMm;
    }
}

}  // namespace prosodb::studio
