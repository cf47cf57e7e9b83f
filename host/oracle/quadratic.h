// Small numerical helpers shared by the oracle's ray tests.
#pragma once

#include <cmath>
#include <utility>

namespace curtain::oracle {

inline bool inRange(double t, double tMin, double tMax) { return t > tMin && t < tMax; }

// Roots of a t^2 + 2 b t + c = 0 (note the half coefficient b), given the discriminant
// disc = b^2 - a c >= 0, without the cancellation of the textbook form (Press et al., Numerical
// Recipes §5.6): q = -(b + sign(b) sqrt(disc)), roots q/a and c/q. Non-finite roots (a = 0 or
// q = 0) come back as NaN, which no range test accepts. Sorted ascending.
inline void stableRoots(double a, double b, double c, double disc, double& t0, double& t1) {
  double q = -(b + std::copysign(std::sqrt(disc), b));
  t0 = (q != 0.0) ? c / q : (c == 0.0 ? 0.0 : std::nan(""));
  t1 = (a != 0.0) ? q / a : std::nan("");
  if (!std::isfinite(t0)) t0 = std::nan("");
  if (!std::isfinite(t1)) t1 = std::nan("");
  if (t1 < t0) std::swap(t0, t1);
}

}  // namespace curtain::oracle
