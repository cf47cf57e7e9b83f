// The traversal's 4-wide BVH, collapsed from the binary SAH tree (core/bvh.h): each wide node holds
// up to four children, found by opening the interior child of largest surface area until there
// are four (or only leaves), the same collapse as Embree's BVH4 from a binary build. The slots are
// ordered by the binary nodes' occlusionPriority (core/bvh.h): the order any-hit traversal enters
// them in.
// The layout is gpu::WideBvhNode (shared/gpu_types.h); leaves index the binary tree's primitive
// references.
#pragma once

#include <vector>

#include "core/bvh.h"

namespace curtain {

struct WideBvh {
  std::vector<gpu::WideBvhNode> nodes;  // node 0 is the root
  uint32_t nodeCount = 0;               // nodes.size()
  uint32_t maxStackDepth = 0;  // the most entries the traversal's stack can hold on any path
};

// Fails when a path could need more stack entries than the traversal has (BVH_STACK_SIZE).
Result<WideBvh> collapseToWide(const Bvh& bvh);

}  // namespace curtain
