// The traversal's 4-wide BVH, collapsed from the binary SAH tree (core/bvh.h): each wide node holds
// up to four children, found by opening the interior child of largest surface area until there
// are four (or only leaves), the same collapse as Embree's BVH4 from a binary build. The slots are
// ordered by the binary nodes' occlusionPriority (core/bvh.h): the order any-hit traversal enters
// them in.
//
// Layout (lib/bvh.glsl reads it through an RGBA32UI texel view, 7 texels per node, SoA so that
// one fetch gives one coordinate of all four boxes): minX, minY, minZ, maxX, maxY, maxZ (float
// bits), then the four child words: an interior child's wide node index (count bits 0), a leaf's
// packed (first | count << BVH_PACKED_COUNT_SHIFT) over the binary tree's primitive references,
// or BVH_WIDE_EMPTY for an unused slot. Node 0 is the root.
#pragma once

#include <vector>

#include "core/bvh.h"

namespace curtain {

struct WideBvh {
  std::vector<glm::uvec4> texels;  // 7 per node
  uint32_t nodeCount = 0;
  uint32_t maxStackDepth = 0;  // the most entries the traversal's stack can hold on any path
};

// Fails when a path could need more stack entries than the traversal has (BVH_STACK_SIZE).
Result<WideBvh> collapseToWide(const Bvh& bvh);

}  // namespace curtain
