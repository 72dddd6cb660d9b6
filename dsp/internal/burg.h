// dsp/internal/burg.h: linear prediction by Burg's method, as Praat's VECburg computes it.
#pragma once

#include <span>
#include <vector>

namespace prosodb::dsp {

// Reusable buffers for burgLpc, so that frames do not allocate.
struct BurgWorkspace {
    std::vector<double> forward, backward, previous;
};

// The predictor a[0..m-1] (m = a.size()) of x by Burg's method, in Praat's sign convention:
// x[n] ≈ sum_k a[k] x[n - 1 - k]. Returns the mean squared residual. As Praat: a = {-1, 0, ...}
// for fewer than three samples, all zeros for silence, and the coefficients found so far when
// the recursion runs out of energy. Sums run in double (Praat uses long double); the two
// agree to rounding.
double burgLpc(std::span<const double> x, std::span<double> a, BurgWorkspace& work);

}  // namespace prosodb::dsp
