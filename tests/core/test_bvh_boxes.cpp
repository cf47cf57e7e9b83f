// The binned SAH builder over plain boxes (core/bvh.h, the top level of a two-level tree): every
// non-empty box referenced exactly once by its index, each inside the leaf that holds it, child
// boxes inside their parent, empty boxes left out, occlusion priorities in [0, 1].
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "core/bvh.h"

namespace curtain::test {
namespace {

bool inside(const Bounds3& inner, glm::vec3 bmin, glm::vec3 bmax) {
  return glm::all(glm::greaterThanEqual(inner.min, bmin)) &&
         glm::all(glm::lessThanEqual(inner.max, bmax));
}

void checkBoxTree(const std::vector<Bounds3>& boxes, const Bvh& bvh) {
  std::vector<int> seen(boxes.size(), 0);
  std::vector<uint32_t> stack{0u};
  while (!stack.empty()) {
    const BvhNode& n = bvh.nodes[stack.back()];
    stack.pop_back();
    if (n.primCount > 0) {
      for (uint32_t k = 0; k < n.primCount; ++k) {
        const uint32_t ref = bvh.primRefs[n.leftOrFirst + k];
        ASSERT_LT(ref, boxes.size());
        ++seen[ref];
        EXPECT_TRUE(inside(boxes[ref], n.boundsMin, n.boundsMax)) << "box " << ref;
      }
      continue;
    }
    for (uint32_t c : {n.leftOrFirst, n.leftOrFirst + 1}) {
      ASSERT_LT(c, bvh.nodes.size());
      const BvhNode& child = bvh.nodes[c];
      EXPECT_TRUE(inside(Bounds3{child.boundsMin, child.boundsMax}, n.boundsMin, n.boundsMax));
      stack.push_back(c);
    }
  }
  for (size_t i = 0; i < boxes.size(); ++i) {
    EXPECT_EQ(seen[i], boxes[i].empty() ? 0 : 1) << "box " << i;
  }
  EXPECT_EQ(bvh.primRefs.size(), bvh.stats.primitiveCount);
  ASSERT_EQ(bvh.occlusionPriority.size(), bvh.nodes.size());
  for (float p : bvh.occlusionPriority) {
    EXPECT_GE(p, 0.0f);
    EXPECT_LE(p, 1.0f);
  }
}

TEST(BvhBoxes, FewBoxesEachReferencedOnceInsideItsLeaf) {
  // Two clusters of overlapping boxes, one box spanning both, and one empty box.
  std::vector<Bounds3> boxes = {
      {{0, 0, 0}, {1, 1, 1}},       {{0.5f, 0, 0}, {1.5f, 1, 1}}, {{10, 0, 0}, {11, 1, 1}},
      {{10.5f, 0, 0}, {12, 2, 1}},  {{0, 0, 0}, {12, 0.5f, 0.5f}}, Bounds3{},
      {{5, 5, 5}, {5, 5, 5}},  // a point: not empty, kept
  };
  BvhBuildOptions options;
  options.maxLeafSize = 1;  // so that every box is split off into a leaf of its own
  auto bvh = buildBinnedSahBvh(boxes, options);
  ASSERT_TRUE(bvh.ok()) << bvh.error().message;
  EXPECT_EQ(bvh->stats.primitiveCount, 6u);
  EXPECT_EQ(bvh->stats.leafCount, 6u);
  checkBoxTree(boxes, bvh.value());
}

TEST(BvhBoxes, RandomBoxesNeverSplitSpatially) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> pos(-100.0f, 100.0f), size(0.1f, 30.0f);
  std::vector<Bounds3> boxes(1000);
  for (Bounds3& b : boxes) {
    b.min = glm::vec3(pos(rng), pos(rng), pos(rng));
    b.max = b.min + glm::vec3(size(rng), size(rng), size(rng));
  }
  // Large overlapping boxes would invite spatial splits; the box builder makes none, whatever the
  // budget: exactly one reference per box.
  BvhBuildOptions options;
  options.spatialSplitBudget = 4.0f;
  auto bvh = buildBinnedSahBvh(boxes, options);
  ASSERT_TRUE(bvh.ok()) << bvh.error().message;
  EXPECT_EQ(bvh->primRefs.size(), boxes.size());
  checkBoxTree(boxes, bvh.value());
}

TEST(BvhBoxes, OneBoxIsALeafRootAndNoBoxesAnEmptyRoot) {
  std::vector<Bounds3> one = {{{1, 2, 3}, {4, 5, 6}}};
  auto bvh = buildBinnedSahBvh(one);
  ASSERT_TRUE(bvh.ok());
  ASSERT_EQ(bvh->nodes.size(), 1u);
  EXPECT_EQ(bvh->nodes[0].primCount, 1u);
  EXPECT_EQ(bvh->primRefs, std::vector<uint32_t>{0u});
  // A ray through a box's own bounds always hits it: chance 1 at the cost of one test.
  EXPECT_FLOAT_EQ(bvh->occlusionPriority[0], 1.0f);

  auto none = buildBinnedSahBvh(std::vector<Bounds3>{Bounds3{}});
  ASSERT_TRUE(none.ok());
  ASSERT_EQ(none->nodes.size(), 1u);
  EXPECT_EQ(none->nodes[0].primCount, 0u);
  EXPECT_TRUE(none->primRefs.empty());
}

TEST(BvhBoxes, BadLeafSizeIsAnError) {
  BvhBuildOptions options;
  options.maxLeafSize = 0;
  auto bvh = buildBinnedSahBvh(std::vector<Bounds3>{{{0, 0, 0}, {1, 1, 1}}}, options);
  ASSERT_FALSE(bvh.ok());
  EXPECT_NE(bvh.error().message.find("leaf size"), std::string::npos) << bvh.error().message;
}

}  // namespace
}  // namespace curtain::test
