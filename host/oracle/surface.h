// Hit records and the side-of-surface bookkeeping of docs/whitted.md step 2.
#pragma once

#include <glm/glm.hpp>

#include "ray.h"
#include "world.h"

namespace curtain::oracle {

// The full hit record for primitive primRef hit at t (bary: the triangle barycentrics), with the
// primitives placed at scene time `time` (motion blur).
Hit makeHit(const World& world, const Ray& ray, double t, uint32_t primRef, glm::dvec2 bary,
            double time = 0.0);

// The normals oriented toward the side the ray came from.
struct SurfaceFrame {
  bool entering = true;  // dot(ray.dir, Ng) < 0
  glm::dvec3 n{0.0};     // N  = entering ? Ns : -Ns  (shading)
  glm::dvec3 nFace{0.0}; // Nf = entering ? Ng : -Ng  (geometric)
};
SurfaceFrame orientSurface(const glm::dvec3& rayDirection, const Hit& hit);

}  // namespace curtain::oracle
