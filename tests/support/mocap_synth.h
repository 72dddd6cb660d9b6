// tests/support/mocap_synth.h: a synthetic face take with known rigid head motion, noise and
// markers.
#pragma once

#include <string>
#include <vector>

#include "schema/mocap.h"

namespace prosodb::testing {

struct SyntheticTakeOptions {
    long frames = 1200;
    double rateHz = 120.0;
    double noiseMm = 0.1;            // Gaussian, per axis, on every marker in the lab.
    double maxRotationDeg = 10.0;    // Peak head rotation about each axis.
    double maxTranslationMm = 20.0;  // Peak head translation along each axis.
    int faceMarkers = 10;
    unsigned seed = 1;
};

// Markers, in this order: the 7 thesis jig markers (jig1:LOH ... jig1:LOWV) fixed on the head,
// `faceMarkers` moving skin markers ("sk:F1"...; 2-6 Hz, ±5 mm in the head frame), and a
// 4-marker rigid object standing still beside the speaker ("obj:A"...). The head's pose is the
// identity at frame 0 and moves smoothly after it.
struct SyntheticTake {
    schema::MocapTake take;        // Lab coordinates with noise; every sample valid.
    std::vector<float> headFixed;  // frames × markers × 3: the noise-free head-frame truth.
    std::vector<std::string> jig, face, object;
};

SyntheticTake makeSyntheticTake(const SyntheticTakeOptions& options = {});

}  // namespace prosodb::testing
