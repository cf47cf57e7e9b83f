// Rays and hit records of the CPU oracle (double precision throughout, docs/whitted.md).
#pragma once

#include <cstdint>

#include <glm/glm.hpp>

#include "../../shaders/shared/gpu_types.h"

namespace curtain::oracle {

// A ray o + t d. Directions need not be unit length for the intersection functions (t is then in
// units of |d|); the integrator always uses unit directions, so its t are world distances.
struct Ray {
  glm::dvec3 origin{0.0};
  glm::dvec3 direction{0.0, 0.0, -1.0};
};

// The closest intersection along a ray.
struct Hit {
  bool hit = false;
  double t = 0.0;
  uint32_t primRef = gpu::INVALID_INDEX;  // (kind << PRIM_KIND_SHIFT) | index, as on the GPU
  // Triangles: barycentrics of v1 and v2 (p = (1-u-v) v0 + u v1 + v v2).
  // Spheres: u = azimuth / 2pi around +Y, v = polar angle from +Y / pi.
  // Cones: u = 0, v = axial fraction from base (0) to apex (1).
  double u = 0.0;
  double v = 0.0;
  glm::dvec3 geometricNormal{0.0};  // unit; triangle winding / sphere and cone outward
  glm::dvec3 shadingNormal{0.0};    // unit; interpolated vertex normals, else geometricNormal
  uint32_t material = 0;            // index into Scene::materials
};

inline uint32_t primKind(uint32_t primRef) { return primRef >> gpu::PRIM_KIND_SHIFT; }
inline uint32_t primIndex(uint32_t primRef) { return primRef & gpu::PRIM_INDEX_MASK; }
inline uint32_t makePrimRef(uint32_t kind, uint32_t index) {
  return (kind << gpu::PRIM_KIND_SHIFT) | index;
}

}  // namespace curtain::oracle
