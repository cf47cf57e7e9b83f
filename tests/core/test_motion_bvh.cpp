// Keyframed motion and the BVH (docs/distribution.md, "Motion"): every moving primitive, at any
// time in the shutter, lies inside its primitiveBounds and inside every node on its path from the
// root. Positions are taken two ways: as the shader computes them from the GPU buffers (key 0
// plus the float lerp of two displacement keys), and from the Scene model itself in double
// (core/motion.h: the piecewise-linear transform of the instance's keys), which does not read the
// GPU encoding at all.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <random>

#include <glm/gtc/matrix_transform.hpp>

#include "core/bvh.h"
#include "core/motion.h"

namespace curtain::test {
namespace {

bool contains(glm::vec3 lo, glm::vec3 hi, glm::dvec3 p) {
  return glm::all(glm::lessThanEqual(glm::dvec3(lo), p)) && glm::all(glm::lessThanEqual(p, glm::dvec3(hi)));
}

Mesh randomMesh(std::mt19937& rng, uint32_t triangles) {
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  Mesh mesh;
  for (uint32_t i = 0; i < 3 * triangles; ++i) {
    mesh.positions.push_back({u(rng), 0.2f * u(rng), 0.3f * u(rng)});
    mesh.indices.push_back(i);
  }
  return mesh;
}

// Keys of a TRS motion sampled at K + 1 equally spaced fractions.
std::vector<glm::mat4> sampledKeys(const TrsTransform& open, const TrsTransform& close, uint32_t k) {
  std::vector<glm::mat4> keys;
  for (uint32_t i = 0; i <= k; ++i) keys.emplace_back(interpolateTrs(open, close, double(i) / k).matrix());
  return keys;
}

// Instances turning by different angles about different axes with K = 1, 5 and 18 (and one that
// also has a velocity), a still one, and spheres with keyed centres and radii, over [0.3, 1.7].
Scene movingScene() {
  std::mt19937 rng(7);
  Scene scene;
  scene.materials.push_back(makeDiffuseMaterial(glm::vec3(0.5f), true));
  scene.camera.shutterOpen = 0.3f;
  scene.camera.shutterClose = 1.7f;
  const struct {
    double angle;
    glm::dvec3 axis;
    uint32_t segments;
  } motions[] = {{1.2, {0, 1, 0}, 1}, {2.5, {1, 1, 0}, 5}, {1.5708, {0, 0, 1}, 18}, {0.0, {0, 1, 0}, 0}};
  for (size_t i = 0; i < std::size(motions); ++i) {
    scene.meshes.push_back(randomMesh(rng, 40));
    MeshInstance inst;
    inst.mesh = uint32_t(i);
    inst.objectToWorld = glm::translate(glm::mat4(1.0f), glm::vec3(3.0f * float(i), 0.0f, 0.0f));
    if (motions[i].segments > 0) {
      TrsTransform open, close;
      open.translation = close.translation = {3.0 * double(i), 0.0, 0.0};
      close.translation.y += 0.5;
      close.rotation = glm::angleAxis(motions[i].angle, glm::normalize(motions[i].axis));
      close.scale = glm::dvec3(1.5, 1.0, 0.7);
      inst.motionKeys = sampledKeys(open, close, motions[i].segments);
    }
    if (i == 1) inst.velocity = {0.0f, 0.0f, 2.0f};
    scene.instances.push_back(inst);
  }
  for (int i = 0; i < 5; ++i) {
    SphereDesc s{{float(i), 2.0f, 0.0f}, 0.3f, 0u};
    for (int k = 0; i > 0 && k <= 2 * i; ++k) {
      const float a = float(k) / float(2 * i);
      s.motionKeys.push_back({{float(i) + std::cos(3.0f * a), 2.0f + std::sin(3.0f * a), a}, 0.3f + a});
    }
    scene.spheres.push_back(s);
  }
  return scene;
}

// The nodes on the path from the root to the leaf holding each primitive reference.
std::vector<std::vector<uint32_t>> pathsByRef(const Bvh& bvh, size_t triangles, size_t spheres) {
  std::vector<std::vector<uint32_t>> paths(triangles + spheres);
  std::vector<std::vector<uint32_t>> stack{{0u}};
  while (!stack.empty()) {
    std::vector<uint32_t> path = stack.back();
    stack.pop_back();
    const BvhNode& n = bvh.nodes[path.back()];
    if (n.primCount == 0) {
      for (uint32_t c : {n.leftOrFirst, n.leftOrFirst + 1}) {
        stack.push_back(path);
        stack.back().push_back(c);
      }
      continue;
    }
    for (uint32_t i = n.leftOrFirst; i < n.leftOrFirst + n.primCount; ++i) {
      const uint32_t ref = bvh.primRefs[i];
      const uint32_t index = ref & gpu::PRIM_INDEX_MASK;
      paths[(ref >> gpu::PRIM_KIND_SHIFT) == gpu::PRIM_TRIANGLE ? index : triangles + index] = path;
    }
  }
  return paths;
}

// The shader's triangleAtTime (shaders/lib/primitives.glsl) in float, from the GPU buffers.
std::array<glm::vec3, 3> shaderTriangle(const GpuGeometry& g, uint32_t index, float u) {
  const gpu::Triangle& t = g.triangles[index];
  std::array<glm::vec3, 3> v{t.v0, t.v1, t.v2};
  const uint32_t segments = t.flags >> gpu::TRIANGLE_MOTION_SHIFT;
  if (segments == 0) return v;
  const float x = u * float(segments);
  const uint32_t s = std::min(uint32_t(x), segments - 1);
  const float f = x - float(s);
  const gpu::TriangleMotion b = g.triangleMotion[t.motionFirstKey + s];
  const gpu::TriangleMotion a = s > 0 ? g.triangleMotion[t.motionFirstKey + s - 1] : gpu::TriangleMotion{};
  v[0] += glm::mix(a.d0, b.d0, f);
  v[1] += glm::mix(a.d1, b.d1, f);
  v[2] += glm::mix(a.d2, b.d2, f);
  return v;
}

TEST(MotionBvh, EveryPrimitiveInsideItsNodesAtEveryTime) {
  const Scene scene = movingScene();
  ASSERT_TRUE(hasMotion(scene));
  const GpuGeometry g = flattenGeometry(scene);
  // Key storage: K keys per moving triangle (K = 1, 5, 18), none for the still instance; sphere i
  // has 2 i segments, so 2 i keys.
  EXPECT_EQ(g.triangleMotion.size(), size_t(40) * (1 + 5 + 18));
  EXPECT_EQ(g.sphereMotion.size(), size_t(2 + 4 + 6 + 8));
  Result<Bvh> bvh = buildBinnedSahBvh(g);
  ASSERT_TRUE(bvh.ok()) << bvh.error().message;
  const auto paths = pathsByRef(bvh.value(), g.triangles.size(), g.spheres.size());
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  size_t checked = 0, outsideOpenClose = 0;
  uint32_t tri = 0;
  for (const MeshInstance& inst : scene.instances) {
    const std::vector<glm::dmat4> keys = instanceMotionKeys(scene.camera, inst);
    const Mesh& mesh = scene.meshes[inst.mesh];
    for (size_t i = 0; i < mesh.indices.size(); i += 3, ++tri) {
      const Bounds3 pb = primitiveBounds(g, tri);
      // What bounding at shutter open and close alone (the linear-motion rule) would give.
      Bounds3 ends;
      for (const glm::dmat4& k : {keys.front(), keys.back()}) {
        for (int c = 0; c < 3; ++c) ends.extend(glm::vec3(k * glm::dvec4(mesh.positions[mesh.indices[i + c]], 1.0)));
      }
      for (int sample = 0; sample < 64; ++sample) {
        const double u = sample < 2 ? double(sample) : unit(rng);
        const glm::dmat4 model = keyedTransformAt(keys, u);
        const std::array<glm::vec3, 3> shader = shaderTriangle(g, tri, float(u));
        for (int c = 0; c < 3; ++c) {
          const glm::dvec3 exact(model * glm::dvec4(mesh.positions[mesh.indices[i + c]], 1.0));
          // A still triangle is its float vertices, bounded unpadded: only those are checked.
          const size_t count = keys.size() == 1 ? 1 : 2;
          const std::array<glm::dvec3, 2> points{glm::dvec3(shader[size_t(c)]), exact};
          for (size_t which = 0; which < count; ++which) {
            const glm::dvec3& p = points[which];
            ASSERT_TRUE(contains(pb.min, pb.max, p)) << "triangle " << tri << " at u " << u;
            for (uint32_t node : paths[tri]) {
              const BvhNode& n = bvh->nodes[node];
              ASSERT_TRUE(contains(n.boundsMin, n.boundsMax, p)) << "triangle " << tri << " node " << node;
            }
          }
          outsideOpenClose += !contains(ends.min, ends.max, exact);
          ++checked;
        }
      }
      // Tight: no wider than the keys' own union, up to the float-rounding pad.
      Bounds3 keyed;
      for (const glm::dmat4& k : keys) {
        for (int c = 0; c < 3; ++c) keyed.extend(glm::vec3(k * glm::dvec4(mesh.positions[mesh.indices[i + c]], 1.0)));
      }
      const glm::vec3 slack = 2e-6f * glm::max(glm::abs(keyed.min), glm::abs(keyed.max)) + 1e-7f;
      EXPECT_TRUE(glm::all(glm::lessThanEqual(keyed.min - slack, pb.min)) &&
                  glm::all(glm::lessThanEqual(pb.max, keyed.max + slack)))
          << "triangle " << tri;
    }
  }
  for (uint32_t s = 0; s < scene.spheres.size(); ++s) {
    const std::vector<SphereMotionKey> keys = sphereMotionKeys(scene.camera, scene.spheres[s]);
    const uint32_t ref = (gpu::PRIM_SPHERE << gpu::PRIM_KIND_SHIFT) | s;
    const Bounds3 pb = primitiveBounds(g, ref);
    for (int sample = 0; sample < 256; ++sample) {
      const double x = unit(rng) * double(keys.size() - 1);
      const size_t k = std::min(size_t(x), keys.size() - (keys.size() > 1 ? 2 : 1));
      const double f = keys.size() > 1 ? x - double(k) : 0.0;
      const SphereMotionKey& a = keys[k];
      const SphereMotionKey& b = keys[std::min(k + 1, keys.size() - 1)];
      const glm::dvec3 c = glm::mix(glm::dvec3(a.center), glm::dvec3(b.center), f);
      const double r = glm::mix(double(a.radius), double(b.radius), f);
      for (int axis = 0; axis < 3; ++axis) {
        for (double side : {-1.0, 1.0}) {
          glm::dvec3 p = c;
          p[axis] += side * r;
          ASSERT_TRUE(contains(pb.min, pb.max, p)) << "sphere " << s;
          for (uint32_t node : paths[g.triangles.size() + s]) {
            ASSERT_TRUE(contains(bvh->nodes[node].boundsMin, bvh->nodes[node].boundsMax, p));
          }
        }
      }
    }
  }
  // The rotations carry vertices out of the open/close boxes: bounding every key is needed.
  std::printf("[motion bvh] %zu vertex positions inside their bounds; %zu (%.1f%%) outside the "
              "shutter-open/close box\n",
              checked, outsideOpenClose, 100.0 * double(outsideOpenClose) / double(checked));
  EXPECT_GT(outsideOpenClose, checked / 20);
}

TEST(MotionBvh, VelocityIsOneSegmentAndNothingMovingMeansNoBuffers) {
  Scene scene = movingScene();
  for (MeshInstance& inst : scene.instances) inst.motionKeys.clear();
  for (SphereDesc& s : scene.spheres) s.motionKeys.clear();
  scene.instances[2].velocity = {1.0f, 0.0f, 0.0f};
  const GpuGeometry g = flattenGeometry(scene);
  // Only the velocity instances move, each with one key: (close - open) * velocity.
  EXPECT_EQ(g.triangleMotion.size(), size_t(80));
  EXPECT_TRUE(g.sphereMotion.empty());
  const gpu::Triangle& t = g.triangles[80];
  EXPECT_EQ(t.flags >> gpu::TRIANGLE_MOTION_SHIFT, 1u);
  const glm::vec3 d = g.triangleMotion[t.motionFirstKey].d0;
  EXPECT_NEAR(d.x, 1.4f, 1e-5f);
  EXPECT_NEAR(d.y, 0.0f, 1e-5f);
  // Key 0 is the pose at shutter open: v + 0.3 velocity.
  const glm::vec3 v0 = scene.meshes[2].positions[0] + glm::vec3(6.0f + 0.3f, 0.0f, 0.0f);
  EXPECT_NEAR(glm::length(t.v0 - v0), 0.0f, 1e-5f);
  scene.instances[1].velocity = scene.instances[2].velocity = glm::vec3(0.0f);
  EXPECT_FALSE(hasMotion(scene));
  const GpuGeometry still = flattenGeometry(scene);
  EXPECT_TRUE(still.triangleMotion.empty());  // a scene pays only for what it uses
  EXPECT_TRUE(still.sphereMotion.empty());
}

}  // namespace
}  // namespace curtain::test
