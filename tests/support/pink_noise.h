// tests/support/pink_noise.h: repeatable pink (1/f) noise, for aligners' tests in noise.
#pragma once

#include <vector>

namespace prosodb::testing {

// n samples of pink noise (white Gaussian noise through Paul Kellet's refined 1/f filter, -3 dB
// per octave within 1 % from 10 Hz to Nyquist at 44.1 kHz), of unit RMS; the seed repeats it.
std::vector<double> pinkNoise(std::size_t n, unsigned seed = 1);

// `signal` with pink noise added at `snrDb` (the ratio of the signal's mean power over the
// whole signal to the noise's).
std::vector<double> addPinkNoise(const std::vector<double>& signal,
                                 double snrDb,
                                 unsigned seed = 1);

}  // namespace prosodb::testing
