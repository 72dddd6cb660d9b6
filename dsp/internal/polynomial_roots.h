// dsp/internal/polynomial_roots.h: all complex roots of a real polynomial (Aberth–Ehrlich
// iteration) and Praat's Newton polish of one root.
#pragma once

#include <complex>
#include <span>

namespace prosodb::dsp {

// The roots of sum_k c[k] z^k (c.size() = m + 1, c[m] != 0) into roots (m values). When
// `seeded`, roots holds starting guesses on entry (e.g. the roots of a similar polynomial),
// else the iteration starts from points on a circle whose radius follows the coefficients.
// Each root stops moving once the polynomial there is within rounding of zero. Returns false
// when some root had not converged after 200 iterations (the roots are then the last iterates;
// repeated roots converge only linearly and may end there).
bool aberthRoots(std::span<const double> c, std::span<std::complex<double>> roots, bool seeded);

// Praat's Roots_Polynomial_polish for one complex root: Newton steps (the polynomial evaluated
// in long double) while |p(z)| falls by more than rounding, at most `maxIterations`, returning
// the best iterate.
std::complex<double> polishComplexRoot(std::span<const double> c,
                                       std::complex<double> z,
                                       int maxIterations = 80);

}  // namespace prosodb::dsp
