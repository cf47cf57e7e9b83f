// The 4-wide collapse (core/bvh_wide.h): every binary leaf exactly once, each child's box the
// binary node's it stands for and holding its own children's boxes, slots filled up to four
// while an interior child is left, empty slots marked, and the one-leaf and empty trees.
#include <gtest/gtest.h>

#include <bit>
#include <map>
#include <random>

#include "core/bvh.h"
#include "core/bvh_wide.h"
#include "core/default_scene.h"

namespace curtain::test {
namespace {

struct Box {
  glm::vec3 min, max;
};

Box childBox(const WideBvh& w, uint32_t node, uint32_t k) {
  Box b;
  for (int a = 0; a < 3; ++a) {
    b.min[a] = std::bit_cast<float>((&w.nodes[node].minX)[a][k]);
    b.max[a] = std::bit_cast<float>((&w.nodes[node].maxX)[a][k]);
  }
  return b;
}

uint32_t childWord(const WideBvh& w, uint32_t node, uint32_t k) {
  return w.nodes[node].children[k];
}

void checkCollapse(const Bvh& bvh, const WideBvh& w) {
  ASSERT_EQ(w.nodes.size(), size_t(w.nodeCount));
  EXPECT_LE(w.maxStackDepth, gpu::BVH_STACK_SIZE);
  // Binary leaves by their (first, count): each must appear once among the wide leaf words.
  std::map<std::pair<uint32_t, uint32_t>, Box> binaryLeaves;
  std::map<std::pair<uint32_t, uint32_t>, float> leafPriority;
  for (size_t i = 0; i < bvh.nodes.size(); ++i) {
    const BvhNode& n = bvh.nodes[i];
    if (n.primCount == 0) continue;
    binaryLeaves[{n.leftOrFirst, n.primCount}] = {n.boundsMin, n.boundsMax};
    leafPriority[{n.leftOrFirst, n.primCount}] = bvh.occlusionPriority.at(i);
  }
  std::map<std::pair<uint32_t, uint32_t>, int> seen;
  std::vector<int> referenced(w.nodeCount, 0);
  for (uint32_t node = 0; node < w.nodeCount; ++node) {
    uint32_t used = 0, interior = 0;
    float previousLeafPriority = INFINITY;  // any hit enters the slots in order: likeliest first
    for (uint32_t k = 0; k < 4; ++k) {
      const uint32_t word = childWord(w, node, k);
      if (word == gpu::BVH_WIDE_EMPTY) continue;
      ++used;
      const Box b = childBox(w, node, k);
      const uint32_t count = word >> gpu::BVH_PACKED_COUNT_SHIFT;
      if (count > 0) {
        const std::pair<uint32_t, uint32_t> key{word & gpu::BVH_PACKED_FIRST_MASK, count};
        ASSERT_TRUE(binaryLeaves.count(key)) << "wide node " << node << " slot " << k;
        EXPECT_EQ(b.min, binaryLeaves[key].min);
        EXPECT_EQ(b.max, binaryLeaves[key].max);
        EXPECT_LE(leafPriority[key], previousLeafPriority) << "wide node " << node << " slot " << k;
        previousLeafPriority = leafPriority[key];
        ++seen[key];
        continue;
      }
      ++interior;
      ASSERT_LT(word, w.nodeCount);
      EXPECT_GT(word, node) << "children come after their parent";
      ++referenced[word];
      for (uint32_t j = 0; j < 4; ++j) {
        if (childWord(w, word, j) == gpu::BVH_WIDE_EMPTY) continue;
        const Box c = childBox(w, word, j);
        EXPECT_TRUE(glm::all(glm::greaterThanEqual(c.min, b.min)) &&
                    glm::all(glm::lessThanEqual(c.max, b.max)))
            << "wide node " << word << " slot " << j << " outside its parent's box";
      }
    }
    // A slot stays empty only when no interior child was left to open.
    if (used < 4) {
      EXPECT_EQ(interior, 0u) << "wide node " << node << " has " << used << " slots";
    }
    if (node > 0) {
      EXPECT_GE(used, 2u);
    }
  }
  for (uint32_t node = 1; node < w.nodeCount; ++node)
    EXPECT_EQ(referenced[node], 1) << "wide node " << node;
  EXPECT_EQ(seen.size(), binaryLeaves.size());
  for (const auto& [key, n] : seen) EXPECT_EQ(n, 1) << "leaf at " << key.first;
}

TEST(BvhWide, DefaultSceneCollapse) {
  GpuGeometry g = flattenGeometry(makeWhittedScene());
  auto bvh = buildBinnedSahBvh(g);
  ASSERT_TRUE(bvh.ok());
  auto w = collapseToWide(bvh.value());
  ASSERT_TRUE(w.ok()) << w.error().message;
  checkCollapse(bvh.value(), w.value());
  // Roughly a third of the binary interior nodes (each wide node opens about three).
  EXPECT_LT(w->nodeCount, bvh->nodes.size() / 2);
}

TEST(BvhWide, SphereSoupCollapse) {
  Scene s;
  s.materials.push_back(makeDiffuseMaterial(glm::vec3(0.5f), true));
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-10.0f, 10.0f);
  for (int i = 0; i < 5000; ++i) s.spheres.push_back({{u(rng), u(rng), u(rng)}, 0.05f, 0});
  GpuGeometry g = flattenGeometry(s);
  auto bvh = buildBinnedSahBvh(g);
  ASSERT_TRUE(bvh.ok());
  auto w = collapseToWide(bvh.value());
  ASSERT_TRUE(w.ok()) << w.error().message;
  checkCollapse(bvh.value(), w.value());
  std::printf("[bvh wide] 5000 spheres: %zu binary nodes (depth %u) -> %u wide nodes, stack %u\n",
              bvh->nodes.size(), bvh->stats.maxDepth, w->nodeCount, w->maxStackDepth);
}

TEST(BvhWide, OneLeafTreeIsTheRootsOnlyChild) {
  Scene s;
  s.materials.push_back(makeDiffuseMaterial(glm::vec3(0.5f), true));
  s.spheres.push_back({{1, 2, 3}, 1.0f, 0});
  GpuGeometry g = flattenGeometry(s);
  auto bvh = buildBinnedSahBvh(g);
  ASSERT_TRUE(bvh.ok());
  ASSERT_EQ(bvh->nodes.size(), 1u);
  auto w = collapseToWide(bvh.value());
  ASSERT_TRUE(w.ok());
  ASSERT_EQ(w->nodeCount, 1u);
  EXPECT_EQ(childWord(w.value(), 0, 0), 1u << gpu::BVH_PACKED_COUNT_SHIFT);  // first 0, count 1
  for (uint32_t k = 1; k < 4; ++k) EXPECT_EQ(childWord(w.value(), 0, k), gpu::BVH_WIDE_EMPTY);
  EXPECT_EQ(childBox(w.value(), 0, 0).min, bvh->nodes[0].boundsMin);
  EXPECT_EQ(childBox(w.value(), 0, 0).max, bvh->nodes[0].boundsMax);
}

TEST(BvhWide, EmptySceneHasOnlyEmptySlots) {
  Scene s;
  GpuGeometry g = flattenGeometry(s);
  auto bvh = buildBinnedSahBvh(g);
  ASSERT_TRUE(bvh.ok());
  auto w = collapseToWide(bvh.value());
  ASSERT_TRUE(w.ok());
  ASSERT_EQ(w->nodeCount, 1u);
  for (uint32_t k = 0; k < 4; ++k) EXPECT_EQ(childWord(w.value(), 0, k), gpu::BVH_WIDE_EMPTY);
}

}  // namespace
}  // namespace curtain::test
