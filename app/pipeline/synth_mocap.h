// app/pipeline/synth_mocap.h: synthetic motion capture from phoneme timings (coarticulation → rig →
// head motion, noise, dropouts → C3D).
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "app/analysis/synthetic_mark.h"
#include "fitting/coarticulation.h"
#include "fitting/face_rig.h"
#include "importers/c3d_data.h"
#include "schema/mocap.h"
#include "schema/param_trajectory.h"

namespace prosodb::pipeline {

struct SynthMocapOptions {
    std::string condition =
        "normal";               // A key of the table's conditions (normal, loud, soft, fast, slow).
    double frameRate = 120.0;   // Hz, 1-10000.
    double noiseMm = 0.2;       // Gaussian per axis on every marker, mm, >= 0.
    double dropoutRate = 0.05;  // Dropout bursts per face marker per second of speech, >= 0.
    double dropoutFrames =
        12.0;  // Mean burst length, frames (lengths uniform in [L/2, 3L/2]), >= 1.
    double headRotationDeg = 3.0;    // Peak head rotation about each axis, degrees, 0-30.
    double headTranslationMm = 4.0;  // Peak head translation along each axis, mm, 0-100.
    bool referenceObject =
        true;           // Add the still rigid object (obj:A ... obj:D) beside the speaker.
    unsigned seed = 1;  // Noise, dropouts and head motion are a function of the seed.
};

// A synthesised take and its truth.
struct SynthMocap {
    // Lab coordinates (mm) of the rig's virtual markers, then the object's; noisy, with
    // dropouts. During the neutral stretch the lab frame is the rig's head frame.
    schema::MocapTake take;
    schema::ParamTrajectory truth;  // The parameters rendered, clamped to the rig's bounds.
    std::vector<std::string> objectMarkers;  // Empty without a reference object.
    // Leading frames before the first phoneme with every parameter within 0.005 of rest; the
    // head is still during them: the stretch for `prosodb align --neutral-end` and
    // `prosodb fit --calibrate 0,N`. 0 when the labels start with speech.
    std::int64_t neutralFrames = 0;
    double conditionScale = 1.0;
    std::string description;  // The note written to the C3D (starts with kSyntheticMark).
};

// The condition's scale from the table. kInvalidArgument naming the known conditions.
double conditionScale(const fitting::VisemeTable& table, const std::string& condition);

// The noise-free parameter trajectory of the segments at `frameRate`, clamped to the rig's
// bounds. Errors as fitting::Coarticulation::trajectory.
schema::ParamTrajectory synthesiseParameters(const fitting::FaceRig& rig,
                                             const fitting::Coarticulation& model,
                                             const std::vector<fitting::PhoneSegment>& segments,
                                             double conditionScale,
                                             double frameRate = 120.0);

// Phoneme timings → parameters → the rig's virtual markers (head frame) → a smooth rigid head
// motion about the upper neck (sums of 0.1-0.6 Hz sines, ramped in after the neutral stretch)
// → plus the still reference object → Gaussian noise and dropout bursts on the face markers
// (the head jig and the object never drop out). The take starts at the first segment's start
// (audioOffset). kInvalidArgument for options out of their ranges (naming the option), an
// unknown condition, or the errors of synthesiseParameters.
SynthMocap synthesiseMocap(const fitting::FaceRig& rig,
                           const fitting::Coarticulation& model,
                           const std::vector<fitting::PhoneSegment>& segments,
                           const SynthMocapOptions& options = {});

// The take as C3D (Intel, float storage) with `description` as every point's description.
// kIo when it cannot be written.
void writeSyntheticC3d(const std::filesystem::path& file, const SynthMocap& synth);

// The synthesis note of a C3D file's points (the first description that starts with
// kSyntheticMark), or nullopt for a file not made by the synthesiser.
std::optional<std::string> syntheticNote(const importers::C3dData& data);

}  // namespace prosodb::pipeline
