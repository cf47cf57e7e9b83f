#include "bvh.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>

namespace curtain {

namespace {

float halfArea(const Bounds3& b) {
  if (b.empty()) return 0.0f;
  glm::vec3 e = b.extent();
  return e.x * e.y + e.y * e.z + e.z * e.x;
}

// Bounds of a disk (centre c, unit axis a, radius r): extent r * sqrt(1 - a_i^2) on each axis.
void extendDisk(Bounds3& b, glm::vec3 c, glm::vec3 a, float r) {
  glm::vec3 e = r * glm::sqrt(glm::max(glm::vec3(1.0f) - a * a, glm::vec3(0.0f)));
  b.extend(c - e);
  b.extend(c + e);
}

struct BuildPrim {
  Bounds3 bounds;
  glm::vec3 centroid;
  uint32_t ref;
};

class Builder {
 public:
  Builder(std::vector<BuildPrim>& prims, const BvhBuildOptions& options, Bvh& out)
      : prims_(prims), options_(options), out_(out) {}

  Status build() {
    out_.nodes.reserve(2 * prims_.size() + 1);
    out_.nodes.push_back({});
    if (prims_.empty()) {
      // An empty scene: one empty leaf whose inverted box no ray can enter.
      out_.nodes[0] = gpu::BvhNode{glm::vec3(1e30f), 0u, glm::vec3(-1e30f), 0u};
      return {};
    }
    CURTAIN_TRY(buildNode(0, 0, uint32_t(prims_.size()), 0));
    out_.primRefs.reserve(prims_.size());
    for (const BuildPrim& p : prims_) out_.primRefs.push_back(p.ref);
    return {};
  }

 private:
  Status buildNode(uint32_t nodeIndex, uint32_t begin, uint32_t end, uint32_t depth) {
    Bounds3 bounds, centroidBounds;
    for (uint32_t i = begin; i < end; ++i) {
      bounds.extend(prims_[i].bounds);
      centroidBounds.extend(prims_[i].centroid);
    }
    out_.stats.maxDepth = std::max(out_.stats.maxDepth, depth);
    const uint32_t count = end - begin;
    auto makeLeaf = [&]() {
      out_.nodes[nodeIndex] = gpu::BvhNode{bounds.min, begin, bounds.max, count};
      return Status{};
    };
    if (count == 1) return makeLeaf();

    // Binned SAH over the axis of largest centroid extent.
    glm::vec3 extent = centroidBounds.extent();
    int axis = extent.x >= extent.y && extent.x >= extent.z ? 0 : (extent.y >= extent.z ? 1 : 2);
    uint32_t mid = begin;
    float bestCost = INFINITY;
    if (extent[axis] > 0.0f) {
      const uint32_t bins = options_.binCount;
      std::vector<Bounds3> binBounds(bins);
      std::vector<uint32_t> binCounts(bins, 0);
      const float scale = float(bins) / extent[axis];
      auto binOf = [&](const BuildPrim& p) {
        int b = int((p.centroid[axis] - centroidBounds.min[axis]) * scale);
        return uint32_t(std::clamp(b, 0, int(bins) - 1));
      };
      for (uint32_t i = begin; i < end; ++i) {
        uint32_t b = binOf(prims_[i]);
        binBounds[b].extend(prims_[i].bounds);
        ++binCounts[b];
      }
      // Sweep from the right to get the cost of every right part, then from the left.
      std::vector<float> rightArea(bins, 0.0f);
      std::vector<uint32_t> rightCount(bins, 0);
      Bounds3 acc;
      uint32_t n = 0;
      for (uint32_t b = bins - 1; b > 0; --b) {
        acc.extend(binBounds[b]);
        n += binCounts[b];
        rightArea[b] = halfArea(acc);
        rightCount[b] = n;
      }
      acc = Bounds3{};
      n = 0;
      uint32_t bestSplit = 0;
      for (uint32_t b = 1; b < bins; ++b) {
        acc.extend(binBounds[b - 1]);
        n += binCounts[b - 1];
        if (n == 0 || rightCount[b] == 0) continue;
        float cost = halfArea(acc) * float(n) + rightArea[b] * float(rightCount[b]);
        if (cost < bestCost) {
          bestCost = cost;
          bestSplit = b;
        }
      }
      const float parentArea = halfArea(bounds);
      const float leafCost = float(count);
      const float splitCost = options_.traversalCost + bestCost / std::max(parentArea, 1e-30f);
      if (bestSplit > 0 && (splitCost < leafCost || count > options_.maxLeafSize)) {
        auto it = std::partition(prims_.begin() + begin, prims_.begin() + end,
                                 [&](const BuildPrim& p) { return binOf(p) < bestSplit; });
        mid = uint32_t(it - prims_.begin());
      } else if (count <= options_.maxLeafSize) {
        return makeLeaf();
      }
    } else if (count <= options_.maxLeafSize) {
      return makeLeaf();
    }
    if (mid == begin || mid == end) {
      // All centroids coincide (or binning could not separate them): split by index so that
      // the recursion always makes progress.
      mid = begin + count / 2;
    }
    if (depth + 1 > options_.maxDepth) {
      return Error{"BVH: the tree needs more than " + std::to_string(options_.maxDepth) +
                   " levels (traversal stack size " + std::to_string(gpu::BVH_STACK_SIZE) +
                   "); the scene has too many primitives in one place"};
    }
    uint32_t left = uint32_t(out_.nodes.size());
    out_.nodes.push_back({});
    out_.nodes.push_back({});
    out_.nodes[nodeIndex] = gpu::BvhNode{bounds.min, left, bounds.max, 0u};
    CURTAIN_TRY(buildNode(left, begin, mid, depth + 1));
    CURTAIN_TRY(buildNode(left + 1, mid, end, depth + 1));
    return {};
  }

  std::vector<BuildPrim>& prims_;
  const BvhBuildOptions& options_;
  Bvh& out_;
};

void computeStats(Bvh& bvh, const BvhBuildOptions& options) {
  BvhStats& s = bvh.stats;
  s.nodeCount = bvh.nodes.size();
  s.primitiveCount = bvh.primRefs.size();
  const auto area = [](const gpu::BvhNode& n) {
    return halfArea(Bounds3{n.boundsMin, n.boundsMax});
  };
  const float rootArea = std::max(area(bvh.nodes[0]), 1e-30f);
  double cost = 0.0;
  s.minLeafSize = UINT32_MAX;
  for (const gpu::BvhNode& n : bvh.nodes) {
    double rel = area(n) / rootArea;
    if (n.primCount > 0) {
      ++s.leafCount;
      cost += rel * n.primCount;
      s.minLeafSize = std::min(s.minLeafSize, n.primCount);
      s.maxLeafSize = std::max(s.maxLeafSize, n.primCount);
    } else {
      cost += rel * options.traversalCost;
    }
  }
  if (s.leafCount == 0) s.minLeafSize = 0;
  s.sahCost = cost;
  s.meanLeafSize = s.leafCount ? double(s.primitiveCount) / double(s.leafCount) : 0.0;
}

}  // namespace

Bounds3 primitiveBounds(const GpuGeometry& g, uint32_t primRef) {
  const uint32_t kind = primRef >> gpu::PRIM_KIND_SHIFT;
  const uint32_t index = primRef & gpu::PRIM_INDEX_MASK;
  Bounds3 b;
  // A moving primitive is bounded by the union of its bounds at every key: between two keys each
  // vertex (a sphere's centre and radius) moves linearly, so it stays inside their union.
  if (kind == gpu::PRIM_TRIANGLE) {
    const gpu::Triangle& t = g.triangles[index];
    b.extend(t.v0);
    b.extend(t.v1);
    b.extend(t.v2);
    const uint32_t segments = t.flags >> gpu::TRIANGLE_MOTION_SHIFT;
    if (segments > 0) {
      for (uint32_t k = 0; k < segments; ++k) {
        const gpu::TriangleMotion& m = g.triangleMotion[t.motionFirstKey + k];
        b.extend(t.v0 + m.d0);
        b.extend(t.v1 + m.d1);
        b.extend(t.v2 + m.d2);
      }
      // The shader computes v + mix(d_s, d_s+1, f) in float, |d| <= twice the bounds' magnitude:
      // pad by a few of its ulps.
      glm::vec3 pad = 1e-6f * glm::max(glm::abs(b.min), glm::abs(b.max));
      b.min -= pad;
      b.max += pad;
    }
  } else if (kind == gpu::PRIM_SPHERE) {
    const gpu::Sphere& s = g.spheres[index];
    const uint32_t segments = s.motion >> gpu::SPHERE_MOTION_SHIFT;
    const uint32_t first = s.motion & gpu::SPHERE_MOTION_FIRST_MASK;
    for (uint32_t k = 0; k <= segments; ++k) {
      const gpu::SphereMotion key =
          k == 0 ? gpu::SphereMotion{glm::vec3(0.0f), s.radius} : g.sphereMotion[first + k - 1];
      const glm::vec3 c = s.center + key.offset;
      // Pad by a relative 1e-6 so that float rounding of centre +- radius never clips the surface.
      glm::vec3 rr(key.radius * (1.0f + 1e-6f) + 1e-6f * glm::length(c));
      rr += 1e-6f * (glm::abs(c) + glm::abs(key.offset));
      b.extend(c - rr);
      b.extend(c + rr);
    }
  } else if (kind == gpu::PRIM_CONE) {
    const gpu::Cone& c = g.cones[index];
    glm::vec3 axis = c.apex - c.base;
    float len = glm::length(axis);
    glm::vec3 a = len > 0.0f ? axis / len : glm::vec3(0.0f, 1.0f, 0.0f);
    extendDisk(b, c.base, a, c.baseRadius * (1.0f + 1e-6f));
    extendDisk(b, c.apex, a, c.apexRadius * (1.0f + 1e-6f));
  } else if (kind == gpu::PRIM_HEIGHTFIELD) {
    // One leaf primitive per field: its walk is its own acceleration structure.
    const gpu::Heightfield& h = g.heightfields[index];
    b.extend(h.boundsMin);
    b.extend(h.boundsMax);
  }
  return b;
}

Result<Bvh> buildBinnedSahBvh(const GpuGeometry& g, const BvhBuildOptions& options) {
  auto start = std::chrono::steady_clock::now();
  std::vector<BuildPrim> prims;
  prims.reserve(g.triangles.size() + g.spheres.size() + g.cones.size());
  auto add = [&](uint32_t kind, uint32_t index) {
    uint32_t ref = (kind << gpu::PRIM_KIND_SHIFT) | index;
    Bounds3 b = primitiveBounds(g, ref);
    prims.push_back(BuildPrim{b, b.center(), ref});
  };
  for (uint32_t i = 0; i < g.triangles.size(); ++i) {
    if (!isDegenerate(g.triangles[i])) add(gpu::PRIM_TRIANGLE, i);
  }
  for (uint32_t i = 0; i < g.spheres.size(); ++i) add(gpu::PRIM_SPHERE, i);
  for (uint32_t i = 0; i < g.cones.size(); ++i) add(gpu::PRIM_CONE, i);
  for (uint32_t i = 0; i < g.heightfields.size(); ++i) add(gpu::PRIM_HEIGHTFIELD, i);
  if (prims.size() > gpu::PRIM_INDEX_MASK) {
    return Error{"BVH: " + std::to_string(prims.size()) + " primitives exceed the limit of " +
                 std::to_string(gpu::PRIM_INDEX_MASK)};
  }
  // The traversal packs (leftOrFirst, primCount) into one word (shared/config.h).
  if (options.maxLeafSize == 0 ||
      options.maxLeafSize > (0xFFFFFFFFu >> gpu::BVH_PACKED_COUNT_SHIFT)) {
    return Error{"BVH: the largest leaf size must be 1 to " +
                 std::to_string(0xFFFFFFFFu >> gpu::BVH_PACKED_COUNT_SHIFT) + ", not " +
                 std::to_string(options.maxLeafSize)};
  }
  Bvh bvh;
  Builder builder(prims, options, bvh);
  CURTAIN_TRY(builder.build());
  if (bvh.nodes.size() > gpu::BVH_PACKED_FIRST_MASK ||
      bvh.primRefs.size() > gpu::BVH_PACKED_FIRST_MASK) {
    return Error{"BVH: " + std::to_string(bvh.nodes.size()) + " nodes or " +
                 std::to_string(bvh.primRefs.size()) +
                 " primitive references exceed the traversal's limit of " +
                 std::to_string(gpu::BVH_PACKED_FIRST_MASK)};
  }
  computeStats(bvh, options);
  bvh.stats.buildSeconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return bvh;
}

}  // namespace curtain
