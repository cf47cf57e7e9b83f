// The oracle's height fields: the same bilinear patches the GPU walks (shaders/lib/heightfield.glsl)
// in double precision and by brute force, every cell of the field tested against every ray (no DDA,
// no quadtree to get wrong). Only the geometry is shared with the GPU: the Scene's samples.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "../core/scene.h"
#include "ray.h"

namespace curtain::oracle {

struct WorldHeightfield {
  uint32_t width = 0, height = 0;  // samples along x and z
  std::vector<double> y;           // world heights, row-major: origin.y + heightScale * h
  glm::dvec3 origin{0.0};          // world position of sample (0, 0) at height 0
  glm::dvec2 cellSize{1.0};        // extent / (samples - 1)
  double yMin = 0.0, yMax = 0.0;   // over every sample
  uint32_t material = 0;
  double at(uint32_t x, uint32_t z) const { return y[size_t(z) * width + x]; }
};

WorldHeightfield makeWorldHeightfield(const HeightfieldDesc& desc);

struct HeightfieldHit {
  double t = 0.0;
  glm::ivec2 cell{0};  // (x, z) index of the cell hit
};

// The smallest t with tMin < t < tMax at which the ray meets a cell's bilinear patch
// y = h00 (1-u)(1-v) + h10 u (1-v) + h01 (1-u) v + h11 u v, u, v in [0, 1] the point's position in
// the cell. Per cell: the parameter interval over which the ray's xz projection lies in the cell
// (closed), then the quadratic A t^2 + B t + C from substituting the ray into the patch, solved
// with the cancellation-free pair of roots, its linear form when A vanishes (a flat or a planar
// cell), each root polished by Newton steps.
std::optional<HeightfieldHit> intersectHeightfield(const Ray& ray, const WorldHeightfield& f,
                                                   double tMin, double tMax);

// Upward unit normal of the patch of `cell` at world point p: normalize(-dy/dx, 1, -dy/dz) from
// the bilinear surface's partial derivatives; `gridUv` receives p's continuous grid coordinates
// (cell + position in the cell).
glm::dvec3 heightfieldNormal(const WorldHeightfield& f, glm::ivec2 cell, const glm::dvec3& p,
                             glm::dvec2* gridUv = nullptr);

}  // namespace curtain::oracle
