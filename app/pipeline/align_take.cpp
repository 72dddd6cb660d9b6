// app/pipeline/align_take.cpp: rigid tracking, noise, gaps, filter, store.
#include "app/pipeline/align_take.h"

#include <algorithm>
#include <cmath>

#include <nlohmann/json.hpp>

#include "app/analysis/synthetic_mark.h"
#include "db/take_store.h"
#include "db/transaction.h"
#include "fitting/gap_filling.h"
#include "fitting/head_alignment.h"
#include "fitting/lowpass_filter.h"
#include "fitting/rigid_tracker.h"
#include "schema/error.h"

namespace prosodb::pipeline {

AlignResult alignTake(db::Corpus& corpus, schema::RowId takeId, const AlignOptions& options) {
    const schema::MocapTake source = corpus.takes().get(takeId);
    const std::vector<std::string>& reference =
        options.reference.empty() ? fitting::defaultHeadReference() : options.reference;
    fitting::RigidTrackOptions trackOptions;
    trackOptions.neutralStart = options.neutralStart;
    trackOptions.neutralEnd = options.neutralEnd;
    trackOptions.outlierFactor = options.outlierFactor;
    const auto where = [&](const schema::Error& e) {
        return e.within("take " + std::to_string(takeId));
    };
    AlignResult result;
    fitting::RigidTrack track;
    try {
        track =
            fitting::trackRigid(source, fitting::markerIndices(source, reference), trackOptions);
        if (options.noiseObject.empty()) {
            result.noise = fitting::estimateNoise(track);
            result.noiseSource = "reference";
        } else {
            fitting::RigidTrackOptions objectOptions = trackOptions;
            result.noise = fitting::estimateNoise(fitting::trackRigid(
                source, fitting::markerIndices(source, options.noiseObject), objectOptions));
            result.noiseSource = "object";
        }
    } catch (const schema::Error& e) {
        throw where(e);
    }
    schema::MocapTake derived = fitting::applyHeadTrack(source, track);
    if (!options.name.empty()) derived.name = options.name;
    if (options.fillGaps > 0) {
        result.gapsFilled = fitting::fillGaps(derived, options.fillGaps);
        derived.derivation += "+gap-filled";
    }
    if (options.lowpassHz > 0) {
        fitting::lowpassTake(derived, options.lowpassHz, options.lowpassOrder);
        derived.derivation += "+lowpass";
    }
    result.solvedFrames = track.solvedFrames();
    result.rejected = track.rejected;
    std::vector<float> solved;
    for (float r : track.residuals)
        if (std::isfinite(r)) solved.push_back(r);
    if (!solved.empty()) {
        result.maxResidualMm = *std::max_element(solved.begin(), solved.end());
        std::nth_element(solved.begin(),
                         solved.begin() + static_cast<std::ptrdiff_t>(solved.size() / 2),
                         solved.end());
        result.medianResidualMm = solved[solved.size() / 2];
    }
    const nlohmann::json settings = {
        {"reference", reference},
        {"noise_object", options.noiseObject},
        {"neutral", {options.neutralStart, options.neutralEnd}},
        {"outlier_factor", options.outlierFactor},
        {"fill_gaps", options.fillGaps},
        {"lowpass_hz", options.lowpassHz},
        {"lowpass_order", options.lowpassOrder},
        {"noise_mm",
         {{"x", result.noise.x},
          {"y", result.noise.y},
          {"z", result.noise.z},
          {"rms", result.noise.rms},
          {"source", result.noiseSource},
          {"frames", result.noise.frames}}},
        {"solved_frames", result.solvedFrames},
        {"rejected_samples", result.rejected},
        {"gaps_filled", result.gapsFilled},
        {"residual_mm", {{"median", result.medianResidualMm}, {"max", result.maxResidualMm}}}};
    // A take aligned from a synthetic one is as synthetic: it keeps the mark, so that what shows it
    // can say so.
    derived.settings =
        analysis::withSyntheticNote(settings.dump(), analysis::takeSyntheticNote(corpus, takeId));
    db::Transaction transaction = corpus.transaction();
    derived.id = corpus.takes().add(derived);
    transaction.commit();
    result.take = std::move(derived);
    return result;
}

}  // namespace prosodb::pipeline
