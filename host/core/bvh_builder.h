// The recursive part of the binned SAH build (core/bvh.h): the tree's nodes and references over
// prepared primitive references, on one or more threads. Subtrees above a size go to free threads;
// what each thread builds is merged in the serial build's order, and a subtree built before its
// share of the spatial-split budget was known is kept only when that budget would have made the
// same decisions (else it is built again), so the tree is the same for every thread count.
#pragma once

#include <vector>

#include "bvh.h"

namespace curtain {

inline float halfArea(const Bounds3& b) {
  if (b.empty()) return 0.0f;
  glm::vec3 e = b.extent();
  return e.x * e.y + e.y * e.z + e.z * e.x;
}

// A primitive reference being sorted into the tree: a whole primitive, or (after a spatial split)
// the part of it inside `bounds`; its centroid is bounds.center().
struct BuildPrim {
  Bounds3 bounds;
  uint32_t ref;
  uint32_t splittable;  // 1: spatial splits may cut it (its kind's splittable())
};

// Fills out.nodes, out.primRefs and out.stats.maxDepth. `geometry` null: the references are plain
// box indices, never cut (no spatial splits). Fails when the tree is deeper than options.maxDepth.
Status buildBvhNodes(const GpuGeometry* geometry, std::vector<BuildPrim> prims,
                     const BvhBuildOptions& options, Bvh& out);

}  // namespace curtain
