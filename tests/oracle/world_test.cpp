// Flattening to world space and primitive references (docs/whitted.md, "Primitive references").
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include <glm/gtc/matrix_transform.hpp>

#include "oracle/analytic_scenes.h"
#include "oracle/oracle.h"

namespace curtain::oracle {
namespace {

using glm::dvec3;
constexpr double kInf = 1e300;

// A unit square in z = 0 made of two triangles: 0 = (0,0)-(1,0)-(1,1), 1 = (0,0)-(1,1)-(0,1).
Mesh unitSquare(uint32_t material) {
  Mesh mesh;
  mesh.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  mesh.indices = {0, 1, 2, 0, 2, 3};
  mesh.material = material;
  return mesh;
}

Ray down(double x, double y) { return Ray{{x, y, 5}, {0, 0, -1}}; }

TEST(World, PrimRefsFollowInstancesThenIndexOrderThenSpheresAndCones) {
  Scene scene;
  scene.materials = {makeDiffuseMaterial(glm::vec3(1), true), makeDiffuseMaterial(glm::vec3(1), true),
                     makeDiffuseMaterial(glm::vec3(1), true)};
  scene.meshes.push_back(unitSquare(1));
  scene.instances.push_back(MeshInstance{0, glm::mat4(1.0f)});
  scene.instances.push_back(
      MeshInstance{0, glm::translate(glm::mat4(1.0f), glm::vec3(3, 0, 0))});
  scene.spheres.push_back(SphereDesc{{10, 0, 0}, 0.5f, 2});
  scene.spheres.push_back(SphereDesc{{20, 0, 0}, 0.5f, 0});
  scene.cones.push_back(ConeDesc{{30, -1, 0}, 0.5f, {30, 1, 0}, 0.5f, 2});
  Oracle oracle(scene);
  ASSERT_EQ(oracle.world().triangles.size(), 4u);

  struct Case { Ray ray; uint32_t primRef; uint32_t material; };
  const Case cases[] = {
      {down(0.75, 0.25), makePrimRef(gpu::PRIM_TRIANGLE, 0), 1},
      {down(0.25, 0.75), makePrimRef(gpu::PRIM_TRIANGLE, 1), 1},
      {down(3.75, 0.25), makePrimRef(gpu::PRIM_TRIANGLE, 2), 1},
      {down(3.25, 0.75), makePrimRef(gpu::PRIM_TRIANGLE, 3), 1},
      {down(10, 0), makePrimRef(gpu::PRIM_SPHERE, 0), 2},
      {down(20, 0), makePrimRef(gpu::PRIM_SPHERE, 1), 0},
      {down(30, 0), makePrimRef(gpu::PRIM_CONE, 0), 2},
  };
  for (const Case& c : cases) {
    Hit hit = oracle.closestHit(c.ray, 0.0, kInf);
    ASSERT_TRUE(hit.hit);
    EXPECT_EQ(hit.primRef, c.primRef) << c.ray.origin.x;
    EXPECT_EQ(hit.material, c.material) << c.ray.origin.x;
  }
  EXPECT_EQ(makePrimRef(gpu::PRIM_SPHERE, 1), (1u << 29) | 1u);
  EXPECT_EQ(makePrimRef(gpu::PRIM_CONE, 0), 2u << 29);
  EXPECT_FALSE(oracle.closestHit(down(2, 0.5), 0.0, kInf).hit);  // between the instances
}

TEST(World, HitRecordHasBarycentricsAndNormals) {
  Scene scene;
  scene.materials = {makeDiffuseMaterial(glm::vec3(1), true)};
  scene.meshes.push_back(unitSquare(0));
  scene.instances.push_back(MeshInstance{0, glm::mat4(1.0f)});
  Oracle oracle(scene);
  Hit hit = oracle.closestHit(down(0.75, 0.25), 0.0, kInf);
  ASSERT_TRUE(hit.hit);
  EXPECT_DOUBLE_EQ(hit.t, 5.0);
  // p = (1-u-v) (0,0) + u (1,0) + v (1,1)  =>  v = 0.25, u = 0.5.
  EXPECT_DOUBLE_EQ(hit.u, 0.5);
  EXPECT_DOUBLE_EQ(hit.v, 0.25);
  EXPECT_EQ(hit.geometricNormal, dvec3(0, 0, 1));
  EXPECT_EQ(hit.shadingNormal, dvec3(0, 0, 1));
  // The closest of several: tMin past the square finds nothing else.
  EXPECT_FALSE(oracle.closestHit(down(0.75, 0.25), 5.0, kInf).hit);
}

TEST(World, InstanceTransformsPositionsAndNormals) {
  // Vertex normals (1, 0, 1)/sqrt2 under scale (2, 1, 1): the inverse transpose gives (1/2, 0, 1).
  Scene scene;
  scene.materials = {makeDiffuseMaterial(glm::vec3(1), true)};
  Mesh mesh = unitSquare(0);
  mesh.normals.assign(4, glm::normalize(glm::vec3(1, 0, 1)));
  scene.meshes.push_back(mesh);
  glm::mat4 toWorld = glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, -1)) *
                      glm::scale(glm::mat4(1.0f), glm::vec3(2, 1, 1));
  scene.instances.push_back(MeshInstance{0, toWorld});
  Oracle oracle(scene);
  Hit hit = oracle.closestHit(down(1.5, 0.25), 0.0, kInf);  // x = 1.5 only exists scaled
  ASSERT_TRUE(hit.hit);
  EXPECT_DOUBLE_EQ(hit.t, 6.0);
  EXPECT_NEAR(glm::length(hit.shadingNormal - glm::normalize(dvec3(0.5, 0, 1))), 0.0, 1e-7);
  EXPECT_EQ(hit.geometricNormal, dvec3(0, 0, 1));
}

TEST(World, RotatedInstanceRotatesTheGeometricNormal) {
  Scene scene;
  scene.materials = {makeDiffuseMaterial(glm::vec3(1), true)};
  scene.meshes.push_back(unitSquare(0));
  // 90 degrees about +Y takes +Z to +X: the square now lies in x = 0, z in [-1, 0].
  glm::mat4 rot = glm::rotate(glm::mat4(1.0f), float(std::numbers::pi / 2), glm::vec3(0, 1, 0));
  scene.instances.push_back(MeshInstance{0, rot});
  Oracle oracle(scene);
  Hit hit = oracle.closestHit(Ray{{5, 0.5, -0.5}, {-1, 0, 0}}, 0.0, kInf);
  ASSERT_TRUE(hit.hit);
  EXPECT_NEAR(hit.t, 5.0, 1e-6);
  EXPECT_NEAR(glm::length(hit.geometricNormal - dvec3(1, 0, 0)), 0.0, 1e-7);
}

TEST(World, DegenerateTrianglesKeepTheirNumberButNeverHit) {
  Scene scene;
  scene.materials = {makeDiffuseMaterial(glm::vec3(1), true)};
  Mesh mesh;
  mesh.positions = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {1, 1, 0}};
  mesh.indices = {0, 1, 2, 0, 1, 3};  // the first is a line segment
  scene.meshes.push_back(mesh);
  scene.instances.push_back(MeshInstance{0, glm::mat4(1.0f)});
  Oracle oracle(scene);
  // Straight through the segment: at most the neighbour's shared edge, never triangle 0.
  EXPECT_NE(oracle.closestHit(down(0.5, 0.0), 0.0, kInf).primRef,
            makePrimRef(gpu::PRIM_TRIANGLE, 0));
  Hit hit = oracle.closestHit(down(0.9, 0.5), 0.0, kInf);
  ASSERT_TRUE(hit.hit);
  EXPECT_EQ(hit.primRef, makePrimRef(gpu::PRIM_TRIANGLE, 1));
}

TEST(World, SphereAndConeHitRecords) {
  Scene scene;
  scene.materials = {makeDiffuseMaterial(glm::vec3(1), true)};
  scene.spheres.push_back(SphereDesc{{0, 0, 0}, 2.0f, 0});
  scene.cones.push_back(ConeDesc{{10, 0, 0}, 1.0f, {10, 1, 0}, 0.0f, 0});
  Oracle oracle(scene);
  Hit s = oracle.closestHit(Ray{{0, 0, 5}, {0, 0, -1}}, 0.0, kInf);
  ASSERT_TRUE(s.hit);
  EXPECT_DOUBLE_EQ(s.t, 3.0);
  EXPECT_EQ(s.geometricNormal, dvec3(0, 0, 1));
  EXPECT_DOUBLE_EQ(s.v, 0.5);  // on the equator
  Hit c = oracle.closestHit(Ray{{15, 0.5, 0}, {-1, 0, 0}}, 0.0, kInf);
  ASSERT_TRUE(c.hit);
  EXPECT_NEAR(c.t, 4.5, 1e-14);
  EXPECT_NEAR(c.v, 0.5, 1e-15);
  EXPECT_NEAR(glm::length(c.geometricNormal - glm::normalize(dvec3(1, 1, 0))), 0.0, 1e-15);
}

TEST(World, SpawnedRaysIgnoreTheSurfaceTheyLeave) {
  // A mirror sphere inside a uniform background: the reflected ray starts exactly on the sphere
  // and must not find it again at t ~ 0 (which would trap it in a loop of zero-length bounces).
  Scene scene;
  Material mirror = makeDiffuseMaterial(glm::vec3(0.0f), true);
  mirror.reflection = glm::vec3(0.5f);
  scene.materials = {mirror};
  scene.spheres.push_back(SphereDesc{{0, 0, 0}, 1.0f, 0});
  scene.background = glm::vec3(1.0f);
  Oracle oracle(scene);
  Stats stats;
  for (double x : {0.0, 0.3, 0.9, 0.999}) {
    dvec3 l = oracle.radiance(Ray{{x, 0, 5}, {0, 0, -1}}, TraceOptions{8, 0.0}, &stats);
    EXPECT_DOUBLE_EQ(l.x, 0.5) << x;
  }
  EXPECT_EQ(stats.reflectedRays, 4u);
}

}  // namespace
}  // namespace curtain::oracle
