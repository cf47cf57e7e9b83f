// Cones (open truncated cones between two disks): flattened, bounded, and clipped for spatial
// splits.
#include <algorithm>
#include <cmath>

#include "bounds_rounding.h"
#include "primitive_kind.h"

namespace curtain {

namespace {

// Bounds of a disk (centre c, unit axis a, radius r): extent r * sqrt(1 - a_i^2) on each axis.
void extendDisk(Bounds3& b, glm::vec3 c, glm::vec3 a, float r) {
  glm::vec3 e = r * glm::sqrt(glm::max(glm::vec3(1.0f) - a * a, glm::vec3(0.0f)));
  b.extend(c - e);
  b.extend(c + e);
}

void flatten(const Scene& scene, GpuGeometry& g) {
  for (const ConeDesc& c : scene.cones) {
    g.cones.push_back(gpu::Cone{c.base, c.baseRadius, c.apex, c.apexRadius, c.material, 0u});
  }
}

size_t count(const GpuGeometry& g) { return g.cones.size(); }

bool inTree(const GpuGeometry&, uint32_t) { return true; }

Bounds3 bounds(const GpuGeometry& g, uint32_t index) {
  Bounds3 b;
  const gpu::Cone& c = g.cones[index];
  glm::vec3 axis = c.apex - c.base;
  float len = glm::length(axis);
  glm::vec3 a = len > 0.0f ? axis / len : glm::vec3(0.0f, 1.0f, 0.0f);
  extendDisk(b, c.base, a, c.baseRadius * (1.0f + 1e-6f));
  extendDisk(b, c.apex, a, c.apexRadius * (1.0f + 1e-6f));
  // c +- e rounds to the nearest float, which may fall inside the surface: pad by a few ulps of
  // the coordinates, as for spheres (a padding of the radius alone is smaller than one ulp of
  // a coordinate far from the origin).
  const glm::vec3 pad = 1e-6f * glm::max(glm::abs(b.min), glm::abs(b.max));
  b.min -= pad;
  b.max += pad;
  return b;
}

// The lateral surface.
double area(const GpuGeometry& g, uint32_t index) {
  const gpu::Cone& c = g.cones[index];
  const double h = glm::length(glm::dvec3(c.apex - c.base)),
               dr = double(c.baseRadius) - c.apexRadius;
  return M_PI * (double(c.baseRadius) + c.apexRadius) * std::sqrt(h * h + dr * dr);
}

bool splittable(const GpuGeometry&, uint32_t) { return true; }

// The box of the part of a cone (a frustum around the segment base-apex) between two planes on
// `axis`: a surface point lies within r * sqrt(1 - a_axis^2) of the axis point at the same
// parameter along that coordinate, so the part lies over the segment's parameters [t0, t1]
// whose axis points are within that of the slab; its box is that sub-frustum's, widened by the
// larger radius and padded as bounds() pads. Computed in double whatever `exact` asks.
Bounds3 clip(const GpuGeometry& g, uint32_t index, int axis, float lo, float hi, bool) {
  const gpu::Cone& c = g.cones[index];
  const glm::dvec3 b(c.base), d = glm::dvec3(c.apex) - b;
  const double len = glm::length(d);
  if (!(len > 0.0)) return Bounds3{};
  const glm::dvec3 a = d / len;
  const double r = std::max(c.baseRadius, c.apexRadius) * (1.0 + 1e-5);
  const double reach =
      r * std::sqrt(std::max(0.0, 1.0 - a[axis] * a[axis])) + 1e-6 * std::abs(b[axis]);
  double t0 = 0.0, t1 = 1.0;
  if (std::abs(d[axis]) > 0.0) {
    double u0 = (double(lo) - reach - b[axis]) / d[axis],
           u1 = (double(hi) + reach - b[axis]) / d[axis];
    if (u0 > u1) std::swap(u0, u1);
    t0 = std::max(t0, u0);
    t1 = std::min(t1, u1);
    if (t0 > t1) return Bounds3{};
  }
  Bounds3 box;
  for (double t : {t0, t1}) {
    const glm::dvec3 p = b + t * d;
    for (int i = 0; i < 3; ++i) {
      const double e =
          r * std::sqrt(std::max(0.0, 1.0 - a[i] * a[i])) * (1.0 + 1e-6) + 1e-6 * std::abs(p[i]);
      box.min[i] = std::min(box.min[i], floatDown(p[i] - e));
      box.max[i] = std::max(box.max[i], floatUp(p[i] + e));
    }
  }
  return box;
}

}  // namespace

const PrimitiveKindOps& conePrimitive() {
  static const PrimitiveKindOps ops{gpu::PRIM_CONE, "cone", flatten,    count, inTree,
                                    bounds,         area,   splittable, clip};
  return ops;
}

}  // namespace curtain
