// BVH invariants (design.md §4): every primitive referenced, spheres, height fields and moving
// triangles exactly once and inside their leaf, static triangles and cones covered by the leaves
// of their parts (spatial splits), child bounds inside the parent, depth within the traversal
// stack, degenerate triangles left out, and a clear error when a tree cannot fit the stack.
#include <gtest/gtest.h>

#include <map>
#include <random>
#include <set>

#include "core/bvh.h"
#include "core/default_scene.h"
#include "core/scene_loader.h"
#include "support/test_support.h"

namespace curtain::test {
namespace {

bool inside(const Bounds3& inner, glm::vec3 bmin, glm::vec3 bmax) {
  return glm::all(glm::greaterThanEqual(inner.min, bmin)) && glm::all(glm::lessThanEqual(inner.max, bmax));
}

bool splittable(const GpuGeometry& g, uint32_t ref) {
  const uint32_t kind = ref >> gpu::PRIM_KIND_SHIFT;
  if (kind == gpu::PRIM_CONE) return true;
  return kind == gpu::PRIM_TRIANGLE &&
         (g.triangles[ref & gpu::PRIM_INDEX_MASK].flags >> gpu::TRIANGLE_MOTION_SHIFT) == 0;
}

// Spatial splits may cut a triangle or a cone over several leaves, but together those leaves
// cover all of it: every point of a grid on its surface (exact in double) lies in one of them.
void checkCovered(const GpuGeometry& g, uint32_t ref, const std::vector<const BvhNode*>& leaves) {
  std::vector<glm::dvec3> points;
  const int n = 8;
  if ((ref >> gpu::PRIM_KIND_SHIFT) == gpu::PRIM_TRIANGLE) {
    const gpu::Triangle& t = g.triangles[ref & gpu::PRIM_INDEX_MASK];
    for (int i = 0; i <= n; ++i) {
      for (int j = 0; i + j <= n; ++j) {
        const double a = double(i) / n, b = double(j) / n;
        points.push_back(glm::dvec3(t.v0) + a * (glm::dvec3(t.v1) - glm::dvec3(t.v0)) +
                         b * (glm::dvec3(t.v2) - glm::dvec3(t.v0)));
      }
    }
  } else {
    const gpu::Cone& c = g.cones[ref & gpu::PRIM_INDEX_MASK];
    const glm::dvec3 base(c.base), axis = glm::dvec3(c.apex) - base;
    const glm::dvec3 w = glm::normalize(axis);
    const glm::dvec3 u = glm::normalize(
        glm::cross(w, std::abs(w.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0)));
    const glm::dvec3 v = glm::cross(w, u);
    for (int i = 0; i <= n; ++i) {
      for (int j = 0; j < 4 * n; ++j) {
        const double t = double(i) / n, phi = 6.283185307179586 * j / (4 * n);
        const double r = (1.0 - t) * c.baseRadius + t * c.apexRadius;
        points.push_back(base + t * axis + r * (std::cos(phi) * u + std::sin(phi) * v));
      }
    }
  }
  for (const glm::dvec3& p : points) {
    bool found = false;
    const glm::dvec3 slack = 1e-9 * (glm::abs(p) + 1.0);
    for (const BvhNode* leaf : leaves) {
      found = found || glm::all(glm::greaterThanEqual(p + slack, glm::dvec3(leaf->boundsMin)) &&
                                glm::lessThanEqual(p - slack, glm::dvec3(leaf->boundsMax)));
    }
    ASSERT_TRUE(found) << "primitive " << ref << " point (" << p.x << ", " << p.y << ", " << p.z
                       << ") is in none of its " << leaves.size() << " leaves";
  }
}

void checkInvariants(const GpuGeometry& g, const Bvh& bvh,
                     float splitBudget = BvhBuildOptions{}.spatialSplitBudget) {
  size_t expected = g.spheres.size() + g.cones.size() + g.heightfields.size();
  for (const gpu::Triangle& t : g.triangles) expected += !isDegenerate(t);
  std::vector<int> seen(bvh.primRefs.size(), 0);
  std::map<uint32_t, std::vector<const BvhNode*>> leavesOf;
  uint32_t maxDepth = 0;
  // Walk from the root, checking containment and recording the leaf ranges.
  std::vector<std::pair<uint32_t, uint32_t>> stack{{0u, 0u}};
  size_t visited = 0;
  while (!stack.empty()) {
    auto [index, depth] = stack.back();
    stack.pop_back();
    ++visited;
    maxDepth = std::max(maxDepth, depth);
    const BvhNode& n = bvh.nodes[index];
    if (n.primCount > 0) {
      ASSERT_LE(n.leftOrFirst + n.primCount, bvh.primRefs.size());
      EXPECT_LE(n.primCount, gpu::BVH_MAX_LEAF_SIZE);
      for (uint32_t i = n.leftOrFirst; i < n.leftOrFirst + n.primCount; ++i) {
        ++seen[i];
        const uint32_t ref = bvh.primRefs[i];
        leavesOf[ref].push_back(&n);
        const Bounds3 b = primitiveBounds(g, ref);
        if (splittable(g, ref)) {
          // A part of the triangle: the leaf's box meets the triangle's.
          EXPECT_TRUE(glm::all(glm::lessThanEqual(n.boundsMin, b.max)) &&
                      glm::all(glm::greaterThanEqual(n.boundsMax, b.min)));
        } else {
          EXPECT_TRUE(inside(b, n.boundsMin, n.boundsMax));
        }
      }
      continue;
    }
    ASSERT_LT(n.leftOrFirst + 1, bvh.nodes.size());
    for (uint32_t c : {n.leftOrFirst, n.leftOrFirst + 1}) {
      const BvhNode& child = bvh.nodes[c];
      EXPECT_TRUE(inside(Bounds3{child.boundsMin, child.boundsMax}, n.boundsMin, n.boundsMax));
      stack.push_back({c, depth + 1});
    }
  }
  EXPECT_EQ(visited, bvh.nodes.size()) << "every node reachable exactly once";
  for (int s : seen) EXPECT_EQ(s, 1) << "each reference in one leaf";
  EXPECT_EQ(bvh.stats.primitiveCount, expected);
  EXPECT_EQ(bvh.stats.referenceCount, bvh.primRefs.size());
  EXPECT_EQ(leavesOf.size(), expected) << "each primitive referenced";
  EXPECT_LE(double(bvh.primRefs.size()), double(expected) * (1.0 + splitBudget) + 1.0);
  for (const auto& [ref, leaves] : leavesOf) {
    if (!splittable(g, ref)) {
      EXPECT_EQ(leaves.size(), 1u) << "primitive " << ref << " is not cut, so it is in one leaf";
    } else {
      checkCovered(g, ref, leaves);
    }
  }
  EXPECT_LE(maxDepth, gpu::BVH_MAX_DEPTH);
  EXPECT_EQ(maxDepth, bvh.stats.maxDepth);
  EXPECT_LT(bvh.stats.maxDepth, gpu::BVH_STACK_SIZE);
}

Scene randomSoup(uint32_t triangles, uint32_t spheres, uint32_t seed) {
  Scene s;
  s.materials.push_back(makeDiffuseMaterial(glm::vec3(0.5f), true));
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-10.0f, 10.0f), small(-0.5f, 0.5f);
  Mesh m;
  for (uint32_t i = 0; i < triangles; ++i) {
    glm::vec3 c(u(rng), u(rng), u(rng));
    for (int k = 0; k < 3; ++k) {
      m.positions.push_back(c + glm::vec3(small(rng), small(rng), small(rng)));
      m.indices.push_back(uint32_t(m.positions.size() - 1));
    }
  }
  s.meshes.push_back(m);
  s.instances.push_back({0, glm::mat4(1.0f)});
  for (uint32_t i = 0; i < spheres; ++i) s.spheres.push_back({{u(rng), u(rng), u(rng)}, 0.3f, 0});
  return s;
}

TEST(Bvh, DefaultSceneInvariants) {
  GpuGeometry g = flattenGeometry(makeWhittedScene());
  auto bvh = buildBinnedSahBvh(g);
  ASSERT_TRUE(bvh.ok());
  checkInvariants(g, bvh.value());
}

TEST(Bvh, RandomSoupInvariantsAndSahBeatsNaiveBound) {
  GpuGeometry g = flattenGeometry(randomSoup(20000, 500, 5));
  auto bvh = buildBinnedSahBvh(g);
  ASSERT_TRUE(bvh.ok());
  checkInvariants(g, bvh.value());
  // A tree that split by index instead of by space would have every node spanning the whole
  // cube: a cost near its node count, ~2N. A spatial tree over N scattered small primitives costs
  // O(N^(1/3)) for the interior levels plus its leaves: ~120 here. N / 100 separates the two.
  EXPECT_LT(bvh->stats.sahCost, 20500.0 / 100.0);
  std::printf("[bvh] 20500 prims: %zu nodes, depth %u, SAH %.2f, leaves %u..%u\n", bvh->stats.nodeCount,
              bvh->stats.maxDepth, bvh->stats.sahCost, bvh->stats.minLeafSize, bvh->stats.maxLeafSize);
}

TEST(Bvh, CoincidentCentroidsStillSplit) {
  // 1000 identical spheres: binning cannot separate them, the builder must still terminate
  // with leaves within the size limit.
  Scene s;
  s.materials.push_back(makeDiffuseMaterial(glm::vec3(0.5f), true));
  for (int i = 0; i < 1000; ++i) s.spheres.push_back({{1, 2, 3}, 1.0f, 0});
  GpuGeometry g = flattenGeometry(s);
  auto bvh = buildBinnedSahBvh(g);
  ASSERT_TRUE(bvh.ok());
  checkInvariants(g, bvh.value());
}

TEST(Bvh, DegenerateTrianglesAreLeftOut) {
  Scene s;
  s.materials.push_back(makeDiffuseMaterial(glm::vec3(0.5f), true));
  Mesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {2, 0, 0}, {3, 0, 0}};
  m.indices = {0, 1, 2,   // fine
               0, 1, 3,   // collinear
               4, 4, 4,   // repeated vertex
               0, 1, 2};  // fine
  s.meshes.push_back(m);
  s.instances.push_back({0, glm::mat4(1.0f)});
  GpuGeometry g = flattenGeometry(s);
  ASSERT_EQ(g.triangles.size(), 4u);
  auto bvh = buildBinnedSahBvh(g);
  ASSERT_TRUE(bvh.ok());
  EXPECT_EQ(bvh->primRefs.size(), 2u);
  std::set<uint32_t> refs(bvh->primRefs.begin(), bvh->primRefs.end());
  EXPECT_TRUE(refs.count(0) && refs.count(3));
}

TEST(Bvh, EmptySceneHasOneEmptyRoot) {
  Scene s;
  GpuGeometry g = flattenGeometry(s);
  auto bvh = buildBinnedSahBvh(g);
  ASSERT_TRUE(bvh.ok());
  EXPECT_EQ(bvh->nodes.size(), 1u);
  EXPECT_GT(bvh->nodes[0].boundsMin.x, bvh->nodes[0].boundsMax.x);
}

TEST(Bvh, TreeTooDeepForTheStackIsAnError) {
  GpuGeometry g = flattenGeometry(randomSoup(5000, 0, 9));
  BvhBuildOptions o;
  o.maxDepth = 6;  // a 5000-primitive tree with leaves of <= 8 needs at least 10 levels
  auto bvh = buildBinnedSahBvh(g, o);
  ASSERT_FALSE(bvh.ok());
  EXPECT_NE(bvh.error().message.find("more than 6 levels"), std::string::npos) << bvh.error().message;
}

TEST(Bvh, LeafSizeBeyondThePackedCountIsAnError) {
  // The traversal carries a node as one word with its primitive count in the top 4 bits
  // (shared/config.h): 15 primitives per leaf at most, and at least one.
  GpuGeometry g = flattenGeometry(randomSoup(200, 0, 3));
  for (uint32_t size : {0u, 16u, 1000u}) {
    BvhBuildOptions o;
    o.maxLeafSize = size;
    auto bvh = buildBinnedSahBvh(g, o);
    ASSERT_FALSE(bvh.ok()) << size;
    EXPECT_NE(bvh.error().message.find("leaf size must be 1 to 15"), std::string::npos)
        << bvh.error().message;
  }
  BvhBuildOptions o;
  o.maxLeafSize = 15;
  auto bvh = buildBinnedSahBvh(g, o);
  ASSERT_TRUE(bvh.ok()) << bvh.error().message;
  for (const BvhNode& n : bvh->nodes) EXPECT_LE(n.primCount, 15u);
}

// Long, thin, parallel triangles on a diagonal: their boxes overlap almost entirely though the
// triangles are apart, which no object split can separate and planes across them can (the case
// spatial splits were made for).
Scene diagonalSlivers(uint32_t count) {
  Scene s;
  s.materials.push_back(makeDiffuseMaterial(glm::vec3(0.5f), true));
  Mesh m;
  for (uint32_t i = 0; i < count; ++i) {
    const float c = 0.05f * float(i);
    for (glm::vec3 v :
         {glm::vec3(0, c, 0), glm::vec3(10, 10 + c, 0), glm::vec3(10, 10 + c + 0.01f, 0.5f)}) {
      m.positions.push_back(v);
      m.indices.push_back(uint32_t(m.positions.size() - 1));
    }
  }
  s.meshes.push_back(m);
  s.instances.push_back({0, glm::mat4(1.0f)});
  return s;
}

TEST(Bvh, SpatialSplitsCutOverlappingTrianglesWithinTheBudget) {
  GpuGeometry g = flattenGeometry(diagonalSlivers(2000));
  BvhBuildOptions none;
  none.spatialSplitBudget = 0.0f;
  auto plain = buildBinnedSahBvh(g, none);
  ASSERT_TRUE(plain.ok());
  checkInvariants(g, plain.value(), 0.0f);
  EXPECT_EQ(plain->primRefs.size(), 2000u) << "no spatial splits without a budget";
  for (float budget : {1.0f, 16.0f}) {
    BvhBuildOptions o;
    o.spatialSplitBudget = budget;
    auto split = buildBinnedSahBvh(g, o);
    ASSERT_TRUE(split.ok());
    checkInvariants(g, split.value(), budget);
    EXPECT_GT(split->primRefs.size(), 2000u);
    // Every plane across the bundle cuts all of it, so the default budget of one extra reference
    // per primitive buys one level of cuts; a large one separates the slivers.
    EXPECT_LT(split->stats.sahCost, (budget > 1.0f ? 0.5 : 0.99) * plain->stats.sahCost)
        << "budget " << budget;
    std::printf(
        "[bvh] 2000 diagonal slivers: SAH %.2f, budget %.2f: SAH %.2f with %zu references\n",
        plain->stats.sahCost, budget, split->stats.sahCost, split->primRefs.size());
  }
}

TEST(Bvh, SpatialSplitBudgetOutOfRangeIsAnError) {
  GpuGeometry g = flattenGeometry(randomSoup(50, 0, 3));
  for (float budget : {-1.0f, 17.0f, NAN}) {
    BvhBuildOptions o;
    o.spatialSplitBudget = budget;
    auto bvh = buildBinnedSahBvh(g, o);
    ASSERT_FALSE(bvh.ok()) << budget;
    EXPECT_NE(bvh.error().message.find("spatial split budget"), std::string::npos)
        << bvh.error().message;
  }
}

TEST(Bvh, SpatialSplitsCutTiltedCylinders) {
  // Thin rods on a diagonal, side by side (the SPD rings are chains of such cylinders): their boxes
  // overlap, the rods do not.
  Scene s;
  s.materials.push_back(makeDiffuseMaterial(glm::vec3(0.5f), true));
  for (int i = 0; i < 400; ++i) {
    const float c = 0.2f * float(i);
    s.cones.push_back(ConeDesc{{0, c, 0}, 0.05f, {10, 10 + c, 3}, 0.05f, 0});
  }
  GpuGeometry g = flattenGeometry(s);
  BvhBuildOptions none;
  none.spatialSplitBudget = 0.0f;
  auto plain = buildBinnedSahBvh(g, none);
  auto split = buildBinnedSahBvh(g);
  ASSERT_TRUE(plain.ok() && split.ok());
  checkInvariants(g, plain.value(), 0.0f);
  checkInvariants(g, split.value());
  EXPECT_GT(split->primRefs.size(), 400u);
  EXPECT_LT(split->stats.sahCost, 0.99 * plain->stats.sahCost);
  std::printf("[bvh] 400 tilted rods: SAH %.2f, with spatial splits %.2f (%zu references)\n",
              plain->stats.sahCost, split->stats.sahCost, split->primRefs.size());
}

TEST(Bvh, OcclusionPriorityIsHitChancePerCost) {
  // One right triangle in z = 0 over the box [0, 2] x [0, 1]: by Cauchy's formula a line through
  // the (flat) box meets the triangle, half its area on each of two sides, with chance
  // 2 * 1 / (2 * 2 * 1) = 0.5, and the leaf costs one test.
  Scene s;
  s.materials.push_back(makeDiffuseMaterial(glm::vec3(0.5f), true));
  Mesh m;
  m.positions = {{0, 0, 0}, {2, 0, 0}, {0, 1, 0}};
  m.indices = {0, 1, 2};
  s.meshes.push_back(m);
  s.instances.push_back({0, glm::mat4(1.0f)});
  GpuGeometry g = flattenGeometry(s);
  auto bvh = buildBinnedSahBvh(g);
  ASSERT_TRUE(bvh.ok());
  ASSERT_EQ(bvh->nodes.size(), 1u);
  ASSERT_EQ(bvh->occlusionPriority.size(), 1u);
  EXPECT_NEAR(bvh->occlusionPriority[0], 0.5f, 1e-5f);

  // Every node of a larger tree: a chance in [0, 1] over a cost of at least one step or test.
  GpuGeometry soup = flattenGeometry(randomSoup(2000, 200, 11));
  auto big = buildBinnedSahBvh(soup);
  ASSERT_TRUE(big.ok());
  ASSERT_EQ(big->occlusionPriority.size(), big->nodes.size());
  for (float p : big->occlusionPriority) {
    EXPECT_GE(p, 0.0f);
    EXPECT_LE(p, 1.0f);
  }
}

TEST(Bvh, SharedScenesInvariants) {
  for (const char* rel : {"spd/balls-s3.nff", "spd/tree-s4.nff", "spd/gears-s2.nff",
                          "spd/rings-s2.nff", "meshes/stanford-bunny/stanford-bunny.obj"}) {
    std::filesystem::path path = sharedScene(rel);
    CURTAIN_REQUIRE_SHARED_SCENE(path);
    Result<Scene> s = loadScene(path);
    ASSERT_TRUE(s.ok()) << s.error().message;
    GpuGeometry g = flattenGeometry(s.value());
    auto bvh = buildBinnedSahBvh(g);
    ASSERT_TRUE(bvh.ok()) << bvh.error().message;
    checkInvariants(g, bvh.value());
    std::printf("[bvh] %-40s %zu prims, %zu references: %zu nodes, depth %u, SAH %.2f, %.3f s\n",
                rel, bvh->stats.primitiveCount, bvh->primRefs.size(), bvh->stats.nodeCount,
                bvh->stats.maxDepth, bvh->stats.sahCost, bvh->stats.buildSeconds);
  }
}

}  // namespace
}  // namespace curtain::test
