// tests/support/vowel_synth.h: synthetic vowels with known formants (an impulse-like glottal
// source through a cascade of resonators), optionally gliding, plus noise.
#pragma once

#include <vector>

namespace prosodb::testing {

struct FormantSpec {
    double frequency = 500.0;  // Hz.
    double bandwidth = 80.0;   // Hz.
};

// One vowel: formants glide linearly from `start` to `end` (equal sizes; `end` empty = steady)
// while F0 glides from f0Start to f0End Hz, with a little jitter.
struct VowelSpec {
    double seconds = 0.5;
    double f0Start = 120.0, f0End = 120.0;  // Hz.
    std::vector<FormantSpec> start;
    std::vector<FormantSpec> end;
};

// The vowels in a row at `rateHz`, scaled to a peak of 0.5, with white Gaussian noise `snrDb`
// below the signal's power (none when infinite); the seed makes it repeatable.
std::vector<double> synthVowels(const std::vector<VowelSpec>& vowels,
                                double rateHz,
                                double snrDb,
                                unsigned seed = 1);

}  // namespace prosodb::testing
