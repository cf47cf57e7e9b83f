// Rounding helpers for conservative float bounds computed in double (the primitive kinds' bounds
// and spatial-split clipping).
#pragma once

#include <cmath>
#include <glm/glm.hpp>

#include "core/scene.h"

namespace curtain {

// A float at or below (at or above) x.
inline float floatDown(double x) {
  float f = float(x);
  return double(f) > x ? std::nextafter(f, -INFINITY) : f;
}
inline float floatUp(double x) {
  float f = float(x);
  return double(f) < x ? std::nextafter(f, INFINITY) : f;
}

// The overlap of two boxes (inverted on an axis where they do not overlap).
inline Bounds3 intersectBounds(const Bounds3& a, const Bounds3& b) {
  return Bounds3{glm::max(a.min, b.min), glm::min(a.max, b.max)};
}

}  // namespace curtain
