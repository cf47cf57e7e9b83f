#include "bvh.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>

#include "bvh_builder.h"
#include "primitives/bounds_rounding.h"
#include "primitives/primitive_kind.h"

namespace curtain {

namespace {

void computeStats(Bvh& bvh, const BvhBuildOptions& options) {
  BvhStats& s = bvh.stats;
  s.nodeCount = bvh.nodes.size();
  s.referenceCount = bvh.primRefs.size();
  const auto area = [](const BvhNode& n) { return halfArea(Bounds3{n.boundsMin, n.boundsMax}); };
  const float rootArea = std::max(area(bvh.nodes[0]), 1e-30f);
  double cost = 0.0;
  s.minLeafSize = UINT32_MAX;
  for (const BvhNode& n : bvh.nodes) {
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
  s.meanLeafSize = s.leafCount ? double(s.referenceCount) / double(s.leafCount) : 0.0;
}

// Fills bvh.occlusionPriority bottom-up: for node N, the chance p(N) that a ray entering its box
// hits something (in a leaf, 1 - the product of each reference's chance to be missed, area /
// box area each; in an interior node, 1 - the chance to miss both children, each entered with
// the ratio of box areas), and its expected cost C(N) for such a ray (the SAH recursion: a leaf
// costs its tests, an interior node one step plus its children's costs weighted by the chance
// of entering them); priority p / C. Treating the parts as independent is the approximation.
// `surfaceArea(ref)`: the reference's area, in the units of a box's full surface area.
template <typename SurfaceArea>
void computeOcclusionPriority(const SurfaceArea& surfaceArea, Bvh& bvh, float traversalCost) {
  const size_t n = bvh.nodes.size();
  std::vector<double> hit(n, 0.0), cost(n, 0.0);
  bvh.occlusionPriority.assign(n, 0.0f);
  auto boxArea = [&](uint32_t i) {
    const BvhNode& node = bvh.nodes[i];
    return std::max(double(halfArea(Bounds3{node.boundsMin, node.boundsMax})) * 2.0, 1e-300);
  };
  // Children are stored after their parent, so a reverse sweep sees them first.
  for (size_t i = n; i-- > 0;) {
    const BvhNode& node = bvh.nodes[i];
    const double box = boxArea(uint32_t(i));
    if (node.primCount > 0) {
      double miss = 1.0;
      for (uint32_t k = 0; k < node.primCount; ++k) {
        miss *= 1.0 - std::min(1.0, surfaceArea(bvh.primRefs[node.leftOrFirst + k]) / box);
      }
      hit[i] = 1.0 - miss;
      cost[i] = double(node.primCount);
    } else if (node.boundsMin.x <= node.boundsMax.x) {
      const uint32_t l = node.leftOrFirst, r = l + 1;
      const double ql = std::min(1.0, boxArea(l) / box), qr = std::min(1.0, boxArea(r) / box);
      hit[i] = 1.0 - (1.0 - ql * hit[l]) * (1.0 - qr * hit[r]);
      cost[i] = traversalCost + ql * cost[l] + qr * cost[r];
    }
    bvh.occlusionPriority[i] = cost[i] > 0.0 ? float(hit[i] / cost[i]) : 0.0f;
  }
}

Status checkOptions(const BvhBuildOptions& options) {
  if (options.binCount < 2 || options.binCount > 1024) {
    return Error{"BVH: the bin count must be 2 to 1024, not " + std::to_string(options.binCount)};
  }
  // The traversal packs (leftOrFirst, primCount) into one word (shared/config.h).
  if (options.maxLeafSize == 0 ||
      options.maxLeafSize > (0xFFFFFFFFu >> gpu::BVH_PACKED_COUNT_SHIFT)) {
    return Error{"BVH: the largest leaf size must be 1 to " +
                 std::to_string(0xFFFFFFFFu >> gpu::BVH_PACKED_COUNT_SHIFT) + ", not " +
                 std::to_string(options.maxLeafSize)};
  }
  if (!(options.spatialSplitBudget >= 0.0f && options.spatialSplitBudget <= 16.0f)) {
    return Error{"BVH: the spatial split budget must be 0 to 16 extra references per primitive"};
  }
  return {};
}

// The tree over `prims` (geometry null: plain box indices), its statistics and occlusion
// priorities; `start` is when the build began, for stats.buildSeconds.
template <typename SurfaceArea>
Result<Bvh> buildTree(const GpuGeometry* geometry, std::vector<BuildPrim> prims,
                      const BvhBuildOptions& options, const SurfaceArea& surfaceArea,
                      std::chrono::steady_clock::time_point start) {
  Bvh bvh;
  bvh.stats.primitiveCount = prims.size();
  CURTAIN_TRY(buildBvhNodes(geometry, std::move(prims), options, bvh));
  if (bvh.nodes.size() > gpu::BVH_PACKED_FIRST_MASK ||
      bvh.primRefs.size() > gpu::BVH_PACKED_FIRST_MASK) {
    return Error{"BVH: " + std::to_string(bvh.nodes.size()) + " nodes or " +
                 std::to_string(bvh.primRefs.size()) +
                 " primitive references exceed the traversal's limit of " +
                 std::to_string(gpu::BVH_PACKED_FIRST_MASK)};
  }
  computeStats(bvh, options);
  computeOcclusionPriority(surfaceArea, bvh, options.traversalCost);
  bvh.stats.buildSeconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return bvh;
}

}  // namespace

Bounds3 primitiveBounds(const GpuGeometry& g, uint32_t primRef) {
  return primitiveKindOf(primRef).bounds(g, primRef & gpu::PRIM_INDEX_MASK);
}

Result<Bvh> buildBinnedSahBvh(const GpuGeometry& g, const BvhBuildOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  std::vector<BuildPrim> prims;
  size_t total = 0;
  for (const PrimitiveKindOps& kind : primitiveKinds()) total += kind.count(g);
  prims.reserve(total);
  for (const PrimitiveKindOps& kind : primitiveKinds()) {
    const uint32_t n = uint32_t(std::min(kind.count(g), size_t(gpu::PRIM_INDEX_MASK) + 1));
    for (uint32_t i = 0; i < n; ++i) {
      if (!kind.inTree(g, i)) continue;
      const uint32_t ref = (kind.kind << gpu::PRIM_KIND_SHIFT) | i;
      prims.push_back(BuildPrim{kind.bounds(g, i), ref, kind.splittable(g, i) ? 1u : 0u});
    }
  }
  if (prims.size() > gpu::PRIM_INDEX_MASK) {
    return Error{"BVH: " + std::to_string(prims.size()) + " primitives exceed the limit of " +
                 std::to_string(gpu::PRIM_INDEX_MASK)};
  }
  CURTAIN_TRY(checkOptions(options));
  const auto area = [&g](uint32_t ref) {
    return primitiveKindOf(ref).area(g, ref & gpu::PRIM_INDEX_MASK);
  };
  return buildTree(&g, std::move(prims), options, area, start);
}

Result<Bvh> buildBinnedSahBvh(const std::vector<Bounds3>& boxes, const BvhBuildOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  if (boxes.size() > gpu::BVH_PACKED_FIRST_MASK) {
    return Error{"BVH: " + std::to_string(boxes.size()) + " boxes exceed the traversal's limit of " +
                 std::to_string(gpu::BVH_PACKED_FIRST_MASK)};
  }
  CURTAIN_TRY(checkOptions(options));
  std::vector<BuildPrim> prims;
  prims.reserve(boxes.size());
  for (uint32_t i = 0; i < uint32_t(boxes.size()); ++i) {
    if (!boxes[i].empty()) prims.push_back(BuildPrim{boxes[i], i, 0u});
  }
  // A box is a convex primitive: a ray through its parent meets it with the ratio of surface
  // areas (Cauchy), the parent's box counted as 2 halfArea.
  const auto area = [&boxes](uint32_t ref) { return 2.0 * double(halfArea(boxes[ref])); };
  return buildTree(nullptr, std::move(prims), options, area, start);
}

}  // namespace curtain
