// Independent statistics for the sampling tests: chi-square goodness of fit, exact minimum
// distances, coverage (maximality) and the periodogram of a point set on the unit torus.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "core/sampling/sample_table.h"

namespace curtain::test {

// Pearson's chi-square of `bins` equal bins of [0,1) against the uniform expectation, for the
// values f(point i). Degrees of freedom: bins - 1.
double chiSquareUniform(const sampling::SampleTable& t, uint32_t bins,
                        const std::function<double(const float*)>& f);

// Upper 0.1% points of chi-square (standard tables, e.g. Abramowitz & Stegun 26.4; Wilson-
// Hilferty gives the same to 0.1): a uniform set exceeds them with probability 0.001.
inline constexpr double kChi2Critical999Dof31 = 61.098;
inline constexpr double kChi2Critical999Dof63 = 103.442;

// Torus offset (shorter way round) or plain difference.
inline double axisDelta(double a, double b, bool torus) {
  double d = b - a;
  if (torus) {
    if (d > 0.5) d -= 1.0;
    else if (d < -0.5) d += 1.0;
  }
  return d;
}

// The smallest squared distance between two points of t (dims 1..4, in [0,1)^d), exactly, by a
// grid of cells no smaller than `cell` (pairs in non-adjacent cells are farther than `cell`, so
// the result is exact whenever it is below cell^2; else it is reported as cell^2).
double minDistance2(const sampling::SampleTable& t, bool torus, double cell);

// The largest distance from a point of the regular grid of res^d cell centres in [0,1)^d to
// its nearest sample (found within `reach` of the grid point; farther counts as `reach`).
double coverageRadius(const sampling::SampleTable& t, bool torus, uint32_t res, double reach);

// Periodogram P(k) = |sum_j exp(-2 pi i k.x_j)|^2 / N of a 2D set on the unit torus, averaged
// over `sets` and over the integer frequencies k != 0 with lo <= |k| < hi (half plane: P is
// even). Random points have E[P(k)] = 1 for every k != 0; blue noise is far below 1 under its
// ring.
double meanPeriodogram(const std::vector<sampling::SampleTable>& sets, double lo, double hi);

}  // namespace curtain::test
