// Spatial-split binning of one triangle (core/bvh.cpp): the boxes of its parts in consecutive
// bins along one axis, in one sweep. Each edge's crossing of a plane between two bins is computed
// once and serves both bins, and every box is bit for bit the one the triangle kind's float clip
// gives for that bin's slab (primitives/triangle_primitive.cpp, clip with exact = false), cut to
// the reference's box.
#pragma once

#include <cstdint>
#include <vector>

#include "core/scene.h"

namespace curtain {

// The planes between bins: bin b spans [planes[b], planes[b + 1]] (the first and the last bin of a
// reference are open towards -inf and +inf). Extends bins[b] for every b in [b0, b1] (b0 < b1) by
// the part of `t` in bin b cut to `box`, exactly as
//   intersectBounds(trianglePrimitive().clip(g, t, axis, lo_b, hi_b, false), box cut to the slab)
// would, or by that slab of `box` where the slab is empty. `scratch` is working space.
void binTriangleParts(const gpu::Triangle& t, const Bounds3& box, int axis, uint32_t b0,
                      uint32_t b1, const float* planes, Bounds3* bins,
                      std::vector<glm::vec3>& scratch);

}  // namespace curtain
