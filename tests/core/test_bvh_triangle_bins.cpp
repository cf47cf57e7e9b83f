// binTriangleParts (core/bvh_triangle_bins.h) against the triangle kind's own float clip, bin by
// bin, bit for bit, on random triangles, reference boxes and bin ranges.
#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include "core/bvh_triangle_bins.h"
#include "core/primitives/bounds_rounding.h"
#include "core/primitives/primitive_kind.h"

namespace curtain::test {
namespace {

TEST(BvhTriangleBins, EveryBinEqualsTheKindsClip) {
  std::mt19937 rng(17);
  std::uniform_real_distribution<float> u(-4.0f, 4.0f), unit(0.0f, 1.0f);
  const PrimitiveKindOps& kind = trianglePrimitive();
  std::vector<glm::vec3> scratch;
  int compared = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    GpuGeometry g;
    gpu::Triangle t{};
    t.v0 = glm::vec3(u(rng), u(rng), u(rng));
    t.v1 = glm::vec3(u(rng), u(rng), u(rng));
    // Every fourth triangle has an edge along a bin plane or a vertex on one.
    t.v2 = trial % 4 == 0 ? glm::vec3(t.v0.x, u(rng), u(rng)) : glm::vec3(u(rng), u(rng), u(rng));
    g.triangles.push_back(t);
    Bounds3 box = kind.bounds(g, 0);
    // Half the trials: a reference already cut to part of its box.
    if (trial % 2 == 1) {
      for (int i = 0; i < 3; ++i) {
        const float a = box.min[i] + unit(rng) * 0.3f * (box.max[i] - box.min[i]);
        const float b = box.max[i] - unit(rng) * 0.3f * (box.max[i] - box.min[i]);
        box.min[i] = a;
        box.max[i] = b;
      }
    }
    const int axis = trial % 3;
    const uint32_t bins = 16;
    const float lo = box.min[axis] - unit(rng), width = (box.max[axis] + unit(rng) - lo) / bins;
    std::vector<float> planes(bins + 1);
    for (uint32_t b = 0; b <= bins; ++b) planes[b] = lo + float(b) * width;
    if (trial % 4 == 0) planes[5] = t.v0.x;  // exactly through a vertex (and an edge on x)
    uint32_t b0 = uint32_t(rng() % bins), b1 = uint32_t(rng() % bins);
    if (b0 == b1) continue;
    if (b0 > b1) std::swap(b0, b1);
    std::vector<Bounds3> got(bins), expected(bins);
    binTriangleParts(t, box, axis, b0, b1, planes.data(), got.data(), scratch);
    for (uint32_t b = b0; b <= b1; ++b) {
      const float pl = b == b0 ? -INFINITY : planes[b];
      const float ph = b == b1 ? INFINITY : planes[b + 1];
      Bounds3 slab = box;
      slab.min[axis] = std::max(slab.min[axis], pl);
      slab.max[axis] = std::min(slab.max[axis], ph);
      expected[b].extend(slab.empty() ? slab
                                      : intersectBounds(kind.clip(g, 0, axis, pl, ph, false), slab));
    }
    ASSERT_EQ(std::memcmp(got.data(), expected.data(), bins * sizeof(Bounds3)), 0)
        << "trial " << trial << " axis " << axis << " bins " << b0 << ".." << b1;
    ++compared;
  }
  std::printf("[bvh-triangle-bins] %d triangles, every bin bit for bit\n", compared);
  EXPECT_GT(compared, 2500);
}

}  // namespace
}  // namespace curtain::test
