// Binned SAH BVH over every primitive of a GpuGeometry (Wald 2007, "On fast Construction of
// SAH-based Bounding Volume Hierarchies", binned on all three axes) with spatial splits of
// triangles and cones where object splits overlap (Stich et al. 2009, within a reference budget),
// flattened into BvhNode below: children of an interior node are adjacent, the root
// is node 0. Measured against Embree on the same rays: bench/results.md.
#pragma once

#include <vector>

#include "error.h"
#include "gpu_geometry.h"

namespace curtain {

struct BvhStats {
  size_t nodeCount = 0;
  size_t leafCount = 0;
  size_t primitiveCount = 0;  // primitives in the tree (degenerate triangles excluded)
  size_t referenceCount = 0;  // references in leaves: more than primitives after spatial splits
  uint32_t maxDepth = 0;      // root has depth 0
  double sahCost = 0.0;       // expected cost with C_traversal = 1, C_intersect = 1, per root area
  uint32_t minLeafSize = 0;
  uint32_t maxLeafSize = 0;
  double meanLeafSize = 0.0;
  double buildSeconds = 0.0;
};

// A node of the binary SAH tree, 32 bytes (the GPU traverses its 4-wide collapse,
// core/bvh_wide.h). Interior: primCount == 0 and the children are nodes[leftOrFirst] and
// nodes[leftOrFirst + 1]. Leaf: primCount > 0 primitives at primRefs[leftOrFirst ...].
struct BvhNode {
  glm::vec3 boundsMin;
  uint32_t leftOrFirst;
  glm::vec3 boundsMax;
  uint32_t primCount;
};

struct Bvh {
  std::vector<BvhNode> nodes;
  std::vector<uint32_t> primRefs;  // (kind << PRIM_KIND_SHIFT) | index, in leaf order
  // Per node, for any-hit rays (Ize & Hansen 2011, "RTSAH Traversal Order for Occlusion Rays"):
  // the chance that a ray entering the node's box hits something in it, per unit of its expected
  // cost. Visiting the child with the higher value first minimises the expected cost of an
  // occlusion query; core/bvh_wide.h orders a wide node's slots by it.
  std::vector<float> occlusionPriority;
  BvhStats stats;
};

struct BvhBuildOptions {
  uint32_t binCount = 16;
  uint32_t maxLeafSize = gpu::BVH_MAX_LEAF_SIZE;
  float traversalCost = 1.0f;  // relative to one primitive test
  uint32_t maxDepth = gpu::BVH_MAX_DEPTH;
  // Spatial splits: at most this many extra references per primitive (0: none), tried where
  // the best object split's children overlap by more than this part of the root's area.
  float spatialSplitBudget = 1.0f;
  float spatialSplitOverlap = 1e-4f;
  // Threads the build may use (0: std::thread::hardware_concurrency()); the tree is the same,
  // node for node, for every count.
  unsigned threads = 0;
};

// Fails (never silently truncates) when the tree would be deeper than the traversal stack allows.
Result<Bvh> buildBinnedSahBvh(const GpuGeometry& geometry, const BvhBuildOptions& options = {});

// The same builder over arbitrary boxes (a top-level tree over instance bounds): object splits
// only (options.spatialSplitBudget is ignored), primRefs are plain indices into `boxes` (no kind
// bits), empty boxes are left out (stats.primitiveCount counts the others), and
// occlusionPriority treats each box as one convex primitive of its own surface area.
Result<Bvh> buildBinnedSahBvh(const std::vector<Bounds3>& boxes,
                              const BvhBuildOptions& options = {});

// World-space bounds of one primitive reference.
Bounds3 primitiveBounds(const GpuGeometry& geometry, uint32_t primRef);

}  // namespace curtain
