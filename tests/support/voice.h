// tests/support/voice.h: synthetic voiced speech with a known F0 at every sample (Rosenberg
// glottal pulses, phase-accumulated, through three formant resonators), plus noise.
#pragma once

#include <vector>

namespace prosodb::testing {

// A stretch of the signal: voiced from f0Start to f0End Hz (a log sweep) or silent when
// f0Start is 0. `level` scales the stretch (1 = full level, peak about 0.5).
struct VoiceSegment {
    double seconds = 0.1;
    double f0Start = 0.0;  // Hz; 0 = silence.
    double f0End = 0.0;    // Hz.
    double level = 1.0;
};

struct Voice {
    std::vector<double> samples;
    std::vector<double> f0;  // Per sample: the true F0 in Hz, 0 where silent.
    double rateHz = 0.0;

    // The true F0 at time t seconds (nearest sample), 0 outside the signal.
    double f0At(double t) const;
    // True when every sample within ±halfWidth seconds of t is voiced (or every one silent).
    bool steadyAround(double t, double halfWidth) const;
};

// `snrDb` adds white Gaussian noise at that ratio to the power of the voiced samples
// (no noise when snrDb is infinite); the seed makes it repeatable.
Voice synthVoice(const std::vector<VoiceSegment>& segments,
                 double rateHz,
                 double snrDb,
                 unsigned seed = 1);

}  // namespace prosodb::testing
