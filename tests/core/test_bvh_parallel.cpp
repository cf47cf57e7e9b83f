// The parallel BVH build (core/bvh_builder.h) makes the serial build's tree, node for node, for
// every thread count: on shared scenes with triangles, spheres and cones, on slivers that use up
// the spatial-split budget (so that subtrees built before their budget was known are checked
// against it), and over plain boxes.
#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include "core/bvh.h"
#include "core/scene_loader.h"
#include "support/test_support.h"

namespace curtain::test {
namespace {

// Bit for bit: the same nodes, references, occlusion priorities and statistics.
void expectSameTree(const Bvh& a, const Bvh& b, const std::string& what) {
  ASSERT_EQ(a.nodes.size(), b.nodes.size()) << what;
  EXPECT_EQ(std::memcmp(a.nodes.data(), b.nodes.data(), a.nodes.size() * sizeof(BvhNode)), 0)
      << what << ": nodes differ";
  EXPECT_EQ(a.primRefs, b.primRefs) << what;
  ASSERT_EQ(a.occlusionPriority.size(), b.occlusionPriority.size()) << what;
  EXPECT_EQ(std::memcmp(a.occlusionPriority.data(), b.occlusionPriority.data(),
                        a.occlusionPriority.size() * sizeof(float)),
            0)
      << what << ": occlusion priorities differ";
  EXPECT_EQ(a.stats.maxDepth, b.stats.maxDepth) << what;
  EXPECT_EQ(a.stats.referenceCount, b.stats.referenceCount) << what;
  EXPECT_EQ(a.stats.leafCount, b.stats.leafCount) << what;
}

template <typename Input>
void expectSameTreeForEveryThreadCount(const Input& input, const std::string& what,
                                       BvhBuildOptions options = {}) {
  options.threads = 1;
  Result<Bvh> serial = buildBinnedSahBvh(input, options);
  ASSERT_TRUE(serial.ok()) << serial.error().message;
  for (unsigned threads : {2u, 3u}) {
    options.threads = threads;
    Result<Bvh> parallel = buildBinnedSahBvh(input, options);
    ASSERT_TRUE(parallel.ok()) << parallel.error().message;
    expectSameTree(serial.value(), parallel.value(), what + ", " + std::to_string(threads) +
                                                         " threads");
    std::printf("[bvh-parallel] %-22s %zu prims, %zu references, %zu nodes: %u threads %.3f s, "
                "1 thread %.3f s\n",
                what.c_str(), parallel->stats.primitiveCount, parallel->primRefs.size(),
                parallel->nodes.size(), threads, parallel->stats.buildSeconds,
                serial->stats.buildSeconds);
  }
}

TEST(BvhParallel, SharedScenesSameTreeForOneTwoAndThreeThreads) {
  for (const char* rel : {"spd/gears-s4.nff", "spd/teapot-s6.nff", "spd/rings-s7.nff",
                          "spd/tree-s11.nff", "spd/balls-s4.nff"}) {
    const std::filesystem::path path = sharedScene(rel);
    CURTAIN_REQUIRE_SHARED_SCENE(path);
    Result<Scene> s = loadScene(path);
    ASSERT_TRUE(s.ok()) << s.error().message;
    expectSameTreeForEveryThreadCount(flattenGeometry(s.value()), rel);
  }
}

// Long parallel slivers on a diagonal (as in test_bvh.cpp), in four groups far apart so that the
// first splits give each thread a large subtree: spatial splits spend the whole budget.
GpuGeometry sliverGroups(uint32_t perGroup) {
  GpuGeometry g;
  for (int group = 0; group < 4; ++group) {
    const glm::vec3 offset(float(group % 2) * 100.0f, float(group / 2) * 100.0f, 0.0f);
    for (uint32_t i = 0; i < perGroup; ++i) {
      const float c = 0.05f * float(i);
      gpu::Triangle t{};
      t.v0 = offset + glm::vec3(0, c, 0);
      t.v1 = offset + glm::vec3(10, 10 + c, 0);
      t.v2 = offset + glm::vec3(10, 10 + c + 0.01f, 0.5f);
      g.triangles.push_back(t);
    }
  }
  return g;
}

TEST(BvhParallel, BudgetSpentByEarlierSubtreesSameTree) {
  const GpuGeometry g = sliverGroups(3000);
  BvhBuildOptions options;
  options.spatialSplitBudget = 0.5f;
  expectSameTreeForEveryThreadCount(g, "slivers, budget 0.5", options);
  Result<Bvh> bvh = buildBinnedSahBvh(g, options);
  ASSERT_TRUE(bvh.ok());
  // The budget binds: at most 12000 + 0.5 * 12000 references (measured 17999), and a larger one
  // would be used (budget 1: measured 23999).
  EXPECT_LE(bvh->primRefs.size(), 18000u);
  options.spatialSplitBudget = 1.0f;
  Result<Bvh> larger = buildBinnedSahBvh(g, options);
  ASSERT_TRUE(larger.ok());
  EXPECT_GT(larger->primRefs.size(), 18000u);
}

GpuGeometry randomTriangles(int count, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-10.0f, 10.0f), small(-1.5f, 1.5f);
  GpuGeometry g;
  for (int i = 0; i < count; ++i) {
    const glm::vec3 c(u(rng), u(rng), u(rng));
    gpu::Triangle t{};
    t.v0 = c + glm::vec3(small(rng), small(rng), small(rng));
    t.v1 = c + glm::vec3(small(rng), small(rng), small(rng));
    t.v2 = c + glm::vec3(small(rng), small(rng), small(rng));
    g.triangles.push_back(t);
  }
  return g;
}

TEST(BvhParallel, RandomTrianglesSameTree) {
  expectSameTreeForEveryThreadCount(randomTriangles(30000, 3), "random triangles");
}

TEST(BvhParallel, BoxesSameTree) {
  // The boxes of random triangles, as a top-level tree over instances would see them.
  const GpuGeometry g = randomTriangles(20000, 5);
  std::vector<Bounds3> boxes;
  for (uint32_t i = 0; i < g.triangles.size(); ++i) {
    boxes.push_back(primitiveBounds(g, (gpu::PRIM_TRIANGLE << gpu::PRIM_KIND_SHIFT) | i));
  }
  expectSameTreeForEveryThreadCount(boxes, "boxes");
}

}  // namespace
}  // namespace curtain::test
