// app/pipeline/fit_take.h: fits a face rig to a take (optionally calibrated first) and stores the
// fit, the rig and parameter tracks.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "db/corpus.h"
#include "fitting/rig_calibration.h"
#include "fitting/rig_fit.h"
#include "schema/fit.h"
#include "schema/mocap.h"
#include "schema/track.h"

namespace prosodb::pipeline {

struct FitOptions {
    std::string method = "lm";  // "lm" or "grid".
    double smooth = 0.0;        // lm: temporal weight, mm² per parameter unit².
    double huberMm = 0.0;       // lm: Huber threshold, mm; 0: least squares.
    // lm: fit a rigid head-pose correction per frame with the parameters, pinned by the rig's
    // head-rigid markers (fitting::LmOptions::headPose); false: trust the head alignment.
    bool headPose = true;
    bool calibrate = false;  // Calibrate the rig to frames [calibrateStart, calibrateEnd) first.
    std::int64_t calibrateStart = 0;
    std::int64_t calibrateEnd = -1;
    std::vector<std::pair<std::string, std::string>>
        landmarks;       // (rig role or marker, take marker).
    bool scale = false;  // Calibration also fits a uniform scale.
    std::optional<double>
        noiseMm;  // Per-axis marker noise; empty: the take's settings noise_mm.rms if any.
};

// A fit of a take that is not stored.
struct TakeFitResult {
    fitting::RigDefinition rig;  // As fitted (calibrated when asked).
    std::optional<fitting::RigCalibration> calibration;
    fitting::TakeFit fit;
    std::size_t matchedMarkers = 0;  // Rig markers found in the take.
    std::optional<double> noiseMm;
    // Expected mean per-frame error of a perfect fit at that noise (fitting::fitNoiseFloor:
    // each frame's valid markers, 19 unknowns plus 6 where the head pose was fitted).
    std::optional<double> noiseFloorMm;
    std::string settingsJson;  // Method, options, stage names, calibration.
};

// Fits `rig` to the (head-aligned) take. The markers of the rigid object the alignment took
// the noise from (settings noise_object) are not on the face: calibration leaves them out of
// the rig. kInvalidArgument for an unknown method, bad solver options or too few shared
// markers; calibration errors as fitting::calibrateRig. `progress` is told before each frame;
// what it throws ends the fit.
TakeFitResult fitMocapTake(const schema::MocapTake& take,
                           const fitting::RigDefinition& rig,
                           const FitOptions& options,
                           const fitting::FrameProgress& progress = {});

// The per-axis noise a derived take's settings record (noise_mm.rms), if any.
std::optional<double> takeNoise(const schema::MocapTake& take);

using schema::kHeadPoseTrack;

// What fitStoredTake stored.
struct StoredFit {
    TakeFitResult result;
    schema::Rig rig;
    schema::Fit fit;
    std::vector<schema::Track>
        tracks;  // param:OPEN_JAW ..., fit:error_mm, fit:head_pose when fitted.
};

// Fits take `takeId` of the corpus with the rig `rigName` (a rig stored in the corpus, else
// "default" or a rig file path), then in one transaction stores the rig as fitted (reused
// when an identical one is stored; a calibrated rig as "<rig>@<take>"), the fit (values,
// errors per stage, outcomes, noise floor), and tracks param:<NAME> for the 19 parameters
// plus fit:error_mm (and kHeadPoseTrack when lm fitted the head pose) on the take's bundle,
// frame f at audioOffset + f / frameRate.
StoredFit fitStoredTake(db::Corpus& corpus,
                        schema::RowId takeId,
                        const std::string& rigName,
                        const FitOptions& options,
                        const fitting::FrameProgress& progress = {});

}  // namespace prosodb::pipeline
