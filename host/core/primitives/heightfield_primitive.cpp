// Height fields: one primitive per field (its min-max quadtree walk is its own acceleration
// structure, core/heightfield/heightfield_grid.h), bounded by its box, never cut.
#include <cmath>

#include "core/heightfield/heightfield_grid.h"
#include "primitive_kind.h"

namespace curtain {

namespace {

void flatten(const Scene& scene, GpuGeometry& g) {
  for (const HeightfieldDesc& h : scene.heightfields) {
    appendGpuHeightfield(h, g.heightfields, g.heightfieldHeights, g.heightfieldMinMax);
  }
}

size_t count(const GpuGeometry& g) { return g.heightfields.size(); }

bool inTree(const GpuGeometry&, uint32_t) { return true; }

Bounds3 bounds(const GpuGeometry& g, uint32_t index) {
  Bounds3 b;
  const gpu::Heightfield& h = g.heightfields[index];
  b.extend(h.boundsMin);
  b.extend(h.boundsMax);
  return b;
}

// Not convex and usually covering its box: assume it stops every ray that enters the box.
double area(const GpuGeometry&, uint32_t) { return INFINITY; }

bool splittable(const GpuGeometry&, uint32_t) { return false; }

}  // namespace

const PrimitiveKindOps& heightfieldPrimitive() {
  static const PrimitiveKindOps ops{gpu::PRIM_HEIGHTFIELD,
                                    "height field",
                                    flatten,
                                    count,
                                    inTree,
                                    bounds,
                                    area,
                                    splittable,
                                    nullptr};
  return ops;
}

}  // namespace curtain
