#include "bvh_wide.h"

#include <algorithm>
#include <bit>
#include <string>

namespace curtain {

namespace {

float halfArea(const BvhNode& n) {
  const glm::vec3 e = glm::max(n.boundsMax - n.boundsMin, glm::vec3(0.0f));
  return e.x * e.y + e.y * e.z + e.z * e.x;
}

}  // namespace

Result<WideBvh> collapseToWide(const Bvh& bvh) {
  CURTAIN_CHECK(!bvh.nodes.empty());
  const std::vector<BvhNode>& nodes = bvh.nodes;
  auto isLeaf = [&](uint32_t i) { return nodes[i].primCount > 0; };
  WideBvh w;
  // Wide node i opens binary node order[i]; `depth` is the stack entries its path can hold above
  // it.
  std::vector<uint32_t> order{0}, depth{0};
  for (size_t i = 0; i < order.size(); ++i) {
    const uint32_t b = order[i];
    std::vector<uint32_t> kids;
    if (isLeaf(b)) {
      kids = {b};  // a one-leaf tree: the root's only child
    } else if (!(nodes[b].boundsMin.x <= nodes[b].boundsMax.x)) {
      kids = {};  // the empty scene's root (inverted box, no children)
    } else {
      kids = {nodes[b].leftOrFirst, nodes[b].leftOrFirst + 1};
    }
    while (kids.size() < gpu::WIDE_NODE_CHILDREN) {
      auto open = kids.end();
      for (auto it = kids.begin(); it != kids.end(); ++it) {
        if (!isLeaf(*it) && (open == kids.end() || halfArea(nodes[*it]) > halfArea(nodes[*open])))
          open = it;
      }
      if (open == kids.end()) break;
      const uint32_t first = nodes[*open].leftOrFirst;
      *open = first;
      kids.insert(open + 1, first + 1);
    }
    // Any-hit traversal enters the slots in order: the likeliest occluder per unit cost first.
    if (bvh.occlusionPriority.size() == nodes.size()) {
      std::stable_sort(kids.begin(), kids.end(), [&](uint32_t a, uint32_t b) {
        return bvh.occlusionPriority[a] > bvh.occlusionPriority[b];
      });
    }
    gpu::WideBvhNode wide{};
    glm::uvec4* const boxMin[3] = {&wide.minX, &wide.minY, &wide.minZ};
    glm::uvec4* const boxMax[3] = {&wide.maxX, &wide.maxY, &wide.maxZ};
    for (uint32_t k = 0; k < gpu::WIDE_NODE_CHILDREN; ++k) {
      if (k >= kids.size()) {
        wide.children[k] = gpu::BVH_WIDE_EMPTY;  // its box stays all zero bits
        continue;
      }
      const BvhNode& n = nodes[kids[k]];
      for (int a = 0; a < 3; ++a) {
        (*boxMin[a])[k] = std::bit_cast<uint32_t>(n.boundsMin[a]);
        (*boxMax[a])[k] = std::bit_cast<uint32_t>(n.boundsMax[a]);
      }
      if (isLeaf(kids[k])) {
        wide.children[k] = n.leftOrFirst | (n.primCount << gpu::BVH_PACKED_COUNT_SHIFT);
      } else {
        wide.children[k] = uint32_t(order.size());
        order.push_back(kids[k]);
        // The traversal descends into one child and pushes the others (at most kids - 1).
        depth.push_back(depth[i] + uint32_t(kids.size()) - 1);
      }
    }
    const uint32_t pathDepth = depth[i] + uint32_t(std::max<size_t>(kids.size(), 1)) - 1;
    w.maxStackDepth = std::max(w.maxStackDepth, pathDepth);
    w.nodes.push_back(wide);
  }
  w.nodeCount = uint32_t(order.size());
  if (w.maxStackDepth > gpu::BVH_STACK_SIZE) {
    return Error{"BVH: the 4-wide tree needs " + std::to_string(w.maxStackDepth) +
                 " traversal stack entries on its deepest path, more than the " +
                 std::to_string(gpu::BVH_STACK_SIZE) + " the traversal has"};
  }
  if (w.nodeCount >= gpu::BVH_PACKED_FIRST_MASK) {
    return Error{"BVH: " + std::to_string(w.nodeCount) +
                 " wide nodes exceed the traversal's limit of " +
                 std::to_string(gpu::BVH_PACKED_FIRST_MASK)};
  }
  return w;
}

}  // namespace curtain
