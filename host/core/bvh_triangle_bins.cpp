#include "bvh_triangle_bins.h"

#include <algorithm>
#include <cmath>

namespace curtain {

namespace {

bool straddles(float a, float b, float plane) {
  return (a < plane && b > plane) || (a > plane && b < plane);
}

}  // namespace

void binTriangleParts(const gpu::Triangle& t, const Bounds3& box, int axis, uint32_t b0,
                      uint32_t b1, const float* planes, Bounds3* bins,
                      std::vector<glm::vec3>& scratch) {
  const glm::vec3 v[3] = {t.v0, t.v1, t.v2};
  // Crossing of edge e (from v[e] to v[e + 1]) with planes[b0 + 1 + k] at scratch[e * n + k],
  // its x set to NaN where the edge does not cross. The expression is the kind's, term for term.
  const uint32_t n = b1 - b0;
  scratch.resize(size_t(3) * n);
  for (int e = 0; e < 3; ++e) {
    const glm::vec3 a = v[e], b = v[(e + 1) % 3];
    for (uint32_t k = 0; k < n; ++k) {
      const float plane = planes[b0 + 1 + k];
      glm::vec3& q = scratch[size_t(e) * n + k];
      if (straddles(a[axis], b[axis], plane)) {
        q = a + (plane - a[axis]) / (b[axis] - a[axis]) * (b - a);
        q[axis] = plane;
      } else {
        q = glm::vec3(NAN);
      }
    }
  }
  for (uint32_t bin = b0; bin <= b1; ++bin) {
    const float lo = bin == b0 ? -INFINITY : planes[bin];
    const float hi = bin == b1 ? INFINITY : planes[bin + 1];
    Bounds3 slab = box;
    slab.min[axis] = std::max(slab.min[axis], lo);
    slab.max[axis] = std::min(slab.max[axis], hi);
    if (slab.empty()) {
      bins[bin].extend(slab);
      continue;
    }
    // The polygon's points in the kind's order: per edge its first vertex if inside, then its
    // crossing of lo, then of hi.
    glm::vec3 mn(INFINITY), mx(-INFINITY);
    for (int e = 0; e < 3; ++e) {
      const glm::vec3 a = v[e];
      if (a[axis] >= lo && a[axis] <= hi) {
        mn = glm::min(mn, a);
        mx = glm::max(mx, a);
      }
      if (bin > b0) {
        const glm::vec3& q = scratch[size_t(e) * n + (bin - b0 - 1)];
        if (!std::isnan(q.x)) {
          mn = glm::min(mn, q);
          mx = glm::max(mx, q);
        }
      }
      if (bin < b1) {
        const glm::vec3& q = scratch[size_t(e) * n + (bin - b0)];
        if (!std::isnan(q.x)) {
          mn = glm::min(mn, q);
          mx = glm::max(mx, q);
        }
      }
    }
    Bounds3 part;  // empty where no point of the triangle is in the slab
    if (mn.x <= mx.x) part = Bounds3{mn, mx};
    bins[bin].extend(Bounds3{glm::max(part.min, slab.min), glm::min(part.max, slab.max)});
  }
}

}  // namespace curtain
