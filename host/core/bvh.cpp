#include "bvh.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>

#include "primitives/bounds_rounding.h"
#include "primitives/primitive_kind.h"

namespace curtain {

namespace {

float halfArea(const Bounds3& b) {
  if (b.empty()) return 0.0f;
  glm::vec3 e = b.extent();
  return e.x * e.y + e.y * e.z + e.z * e.x;
}

// A primitive reference being sorted into the tree: a whole primitive, or (after a spatial
// split) the part of a triangle inside `bounds`.
struct BuildPrim {
  Bounds3 bounds;
  glm::vec3 centroid;
  uint32_t ref;
};

// The cheapest plane between bins by the SAH: the left part holds the references entering in
// bins < b, the right part those leaving in bins >= b (for object binning both are the bin's
// count); `extraLimit` bounds the references a plane may add (spatial splits' budget).
struct BinSweep {
  float cost = INFINITY;
  uint32_t split = 0;  // 0: no plane separates anything
  Bounds3 left, right;
};
BinSweep sweepBins(const std::vector<Bounds3>& bounds, const std::vector<uint32_t>& entering,
                   const std::vector<uint32_t>& leaving, uint32_t count, size_t extraLimit) {
  const uint32_t bins = uint32_t(bounds.size());
  std::vector<Bounds3> rightBounds(bins);
  std::vector<uint32_t> rightCount(bins, 0);
  Bounds3 acc;
  uint32_t n = 0;
  for (uint32_t b = bins - 1; b > 0; --b) {
    acc.extend(bounds[b]);
    n += leaving[b];
    rightBounds[b] = acc;
    rightCount[b] = n;
  }
  BinSweep best;
  acc = Bounds3{};
  n = 0;
  for (uint32_t b = 1; b < bins; ++b) {
    acc.extend(bounds[b - 1]);
    n += entering[b - 1];
    if (n == 0 || rightCount[b] == 0 || n + rightCount[b] - count > extraLimit) continue;
    const float cost = halfArea(acc) * float(n) + halfArea(rightBounds[b]) * float(rightCount[b]);
    if (cost < best.cost) best = BinSweep{cost, b, acc, rightBounds[b]};
  }
  return best;
}

// `geometry` null: the references are plain indices of boxes, never cut (no spatial splits).
class Builder {
 public:
  Builder(const GpuGeometry* geometry, const BvhBuildOptions& options, Bvh& out)
      : geometry_(geometry), options_(options), out_(out) {}

  Status build(std::vector<BuildPrim> prims) {
    out_.nodes.reserve(2 * prims.size() + 1);
    out_.nodes.push_back({});
    if (prims.empty()) {
      // An empty scene: one empty leaf whose inverted box no ray can enter.
      out_.nodes[0] = BvhNode{glm::vec3(1e30f), 0u, glm::vec3(-1e30f), 0u};
      return {};
    }
    Bounds3 root;
    for (const BuildPrim& p : prims) root.extend(p.bounds);
    rootArea_ = std::max(halfArea(root), 1e-30f);
    splitsLeft_ =
        geometry_ ? size_t(double(options_.spatialSplitBudget) * double(prims.size())) : 0;
    out_.primRefs.reserve(prims.size() + splitsLeft_);
    return buildNode(0, std::move(prims), 0);
  }

 private:
  bool splittable(const BuildPrim& p) const {
    if (!geometry_) return false;
    const PrimitiveKindOps& kind = primitiveKindOf(p.ref);
    return kind.splittable(*geometry_, p.ref & gpu::PRIM_INDEX_MASK);
  }

  // The part of reference p between the planes lo and hi on `axis`, bounded conservatively by its
  // kind (core/primitives/) and cut to p's box; a kind that is never cut keeps its box cut to
  // the slab. `exact` for the references a split makes, not for the binning that only estimates
  // their cost.
  Bounds3 clip(const BuildPrim& p, int axis, float lo, float hi, bool exact) const {
    Bounds3 slab = p.bounds;
    slab.min[axis] = std::max(slab.min[axis], lo);
    slab.max[axis] = std::min(slab.max[axis], hi);
    if (slab.empty() || !splittable(p)) return slab;
    const PrimitiveKindOps& kind = primitiveKindOf(p.ref);
    return intersectBounds(kind.clip(*geometry_, p.ref & gpu::PRIM_INDEX_MASK, axis, lo, hi, exact),
                           slab);
  }

  Status makeLeaf(uint32_t nodeIndex, const Bounds3& bounds, const std::vector<BuildPrim>& prims) {
    const uint32_t first = uint32_t(out_.primRefs.size());
    for (const BuildPrim& p : prims) out_.primRefs.push_back(p.ref);
    out_.nodes[nodeIndex] = BvhNode{bounds.min, first, bounds.max, uint32_t(prims.size())};
    return {};
  }

  Status buildNode(uint32_t nodeIndex, std::vector<BuildPrim> prims, uint32_t depth) {
    Bounds3 bounds, centroidBounds;
    for (const BuildPrim& p : prims) {
      bounds.extend(p.bounds);
      centroidBounds.extend(p.centroid);
    }
    out_.stats.maxDepth = std::max(out_.stats.maxDepth, depth);
    const uint32_t count = uint32_t(prims.size());
    if (count == 1) return makeLeaf(nodeIndex, bounds, prims);

    // Binned SAH on each axis (Wald 2007 bins only the widest; Embree, like pbrt, tries all
    // three and keeps the cheapest split).
    const glm::vec3 extent = centroidBounds.extent();
    const uint32_t bins = options_.binCount;
    auto binOf = [&](const BuildPrim& p, int axis) {
      const float scale = float(bins) / extent[axis];
      int b = int((p.centroid[axis] - centroidBounds.min[axis]) * scale);
      return uint32_t(std::clamp(b, 0, int(bins) - 1));
    };
    float bestCost = INFINITY;
    int bestAxis = -1;
    uint32_t bestSplit = 0;
    Bounds3 bestLeft, bestRight;
    std::vector<Bounds3> binBounds(bins);
    std::vector<uint32_t> binCounts(bins);
    for (int axis = 0; axis < 3; ++axis) {
      if (!(extent[axis] > 0.0f)) continue;
      std::fill(binBounds.begin(), binBounds.end(), Bounds3{});
      std::fill(binCounts.begin(), binCounts.end(), 0u);
      for (const BuildPrim& p : prims) {
        const uint32_t b = binOf(p, axis);
        binBounds[b].extend(p.bounds);
        ++binCounts[b];
      }
      const BinSweep sweep = sweepBins(binBounds, binCounts, binCounts, count, 0);
      if (sweep.cost < bestCost) {
        bestCost = sweep.cost;
        bestAxis = axis;
        bestSplit = sweep.split;
        bestLeft = sweep.left;
        bestRight = sweep.right;
      }
    }

    // Spatial splits (Stich, Friedrich & Dietrich 2009, "Spatial Splits in Bounding Volume
    // Hierarchies"): where the object split's children overlap, planes through the node's box
    // that cut references in two, each part with its own clipped box. Tried only while the
    // reference budget lasts and the overlap is a noticeable part of the scene (their alpha).
    int spatialAxis = -1;
    float spatialPlane = 0.0f;
    const Bounds3 overlap = intersectBounds(bestLeft, bestRight);
    if (splitsLeft_ > 0 && bestAxis >= 0 && !overlap.empty() &&
        halfArea(overlap) > options_.spatialSplitOverlap * rootArea_) {
      std::vector<Bounds3> sBounds(bins);
      std::vector<uint32_t> entries(bins), exits(bins);
      for (int axis = 0; axis < 3; ++axis) {
        const float lo = bounds.min[axis], width = (bounds.max[axis] - lo) / float(bins);
        if (!(width > 0.0f)) continue;
        auto binAt = [&](float x) {
          return uint32_t(std::clamp(int((x - lo) / width), 0, int(bins) - 1));
        };
        auto planeAt = [&](uint32_t b) { return lo + float(b) * width; };
        std::fill(sBounds.begin(), sBounds.end(), Bounds3{});
        std::fill(entries.begin(), entries.end(), 0u);
        std::fill(exits.begin(), exits.end(), 0u);
        for (const BuildPrim& p : prims) {
          // An unsplittable reference goes whole to the side of its centroid.
          const bool whole = !splittable(p);
          const uint32_t b0 = binAt(whole ? p.centroid[axis] : p.bounds.min[axis]);
          const uint32_t b1 = whole ? b0 : binAt(p.bounds.max[axis]);
          ++entries[b0];
          ++exits[b1];
          if (b0 == b1) {
            sBounds[b0].extend(p.bounds);
            continue;
          }
          for (uint32_t b = b0; b <= b1; ++b) {
            const float pl = b == b0 ? -INFINITY : planeAt(b);
            const float ph = b == b1 ? INFINITY : planeAt(b + 1);
            sBounds[b].extend(clip(p, axis, pl, ph, false));
          }
        }
        const BinSweep sweep = sweepBins(sBounds, entries, exits, count, splitsLeft_);
        if (sweep.cost < bestCost) {
          bestCost = sweep.cost;
          spatialAxis = axis;
          spatialPlane = planeAt(sweep.split);
        }
      }
    }

    const float splitCost = options_.traversalCost + bestCost / std::max(halfArea(bounds), 1e-30f);
    const bool split = bestAxis >= 0 && (splitCost < float(count) || count > options_.maxLeafSize);
    if (!split && count <= options_.maxLeafSize) return makeLeaf(nodeIndex, bounds, prims);

    std::vector<BuildPrim> left, right;
    if (split && spatialAxis >= 0) {
      for (const BuildPrim& p : prims) {
        if (!splittable(p)) {
          (p.centroid[spatialAxis] < spatialPlane ? left : right).push_back(p);
        } else if (p.bounds.max[spatialAxis] <= spatialPlane) {
          left.push_back(p);
        } else if (p.bounds.min[spatialAxis] >= spatialPlane) {
          right.push_back(p);
        } else {
          const Bounds3 l = clip(p, spatialAxis, -INFINITY, spatialPlane, true);
          const Bounds3 r = clip(p, spatialAxis, spatialPlane, INFINITY, true);
          if (!l.empty()) left.push_back(BuildPrim{l, l.center(), p.ref});
          if (!r.empty()) right.push_back(BuildPrim{r, r.center(), p.ref});
        }
      }
      if (left.empty() || right.empty()) {
        left.clear();
        right.clear();
      } else {
        splitsLeft_ -= std::min(splitsLeft_, left.size() + right.size() - count);
      }
    }
    if (left.empty() && split) {
      for (const BuildPrim& p : prims) (binOf(p, bestAxis) < bestSplit ? left : right).push_back(p);
    }
    if (left.empty() || right.empty()) {
      // All centroids coincide (or binning could not separate them): split by index so that
      // the recursion always makes progress.
      left.assign(prims.begin(), prims.begin() + count / 2);
      right.assign(prims.begin() + count / 2, prims.end());
    }
    prims = {};
    if (depth + 1 > options_.maxDepth) {
      return Error{"BVH: the tree needs more than " + std::to_string(options_.maxDepth) +
                   " levels (traversal stack size " + std::to_string(gpu::BVH_STACK_SIZE) +
                   "); the scene has too many primitives in one place"};
    }
    uint32_t leftNode = uint32_t(out_.nodes.size());
    out_.nodes.push_back({});
    out_.nodes.push_back({});
    out_.nodes[nodeIndex] = BvhNode{bounds.min, leftNode, bounds.max, 0u};
    CURTAIN_TRY(buildNode(leftNode, std::move(left), depth + 1));
    CURTAIN_TRY(buildNode(leftNode + 1, std::move(right), depth + 1));
    return {};
  }

  const GpuGeometry* geometry_;
  const BvhBuildOptions& options_;
  Bvh& out_;
  float rootArea_ = 1.0f;
  size_t splitsLeft_ = 0;  // references spatial splits may still add
};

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
  Builder builder(geometry, options, bvh);
  CURTAIN_TRY(builder.build(std::move(prims)));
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
      const Bounds3 b = kind.bounds(g, i);
      prims.push_back(BuildPrim{b, b.center(), ref});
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
    if (!boxes[i].empty()) prims.push_back(BuildPrim{boxes[i], boxes[i].center(), i});
  }
  // A box is a convex primitive: a ray through its parent meets it with the ratio of surface
  // areas (Cauchy), the parent's box counted as 2 halfArea.
  const auto area = [&boxes](uint32_t ref) { return 2.0 * double(halfArea(boxes[ref])); };
  return buildTree(nullptr, std::move(prims), options, area, start);
}

}  // namespace curtain
