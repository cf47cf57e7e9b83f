// The Scene flattened to world space in double precision: every instance's triangles transformed
// and numbered exactly as the GPU numbers them (docs/whitted.md, "Primitive references"), the
// analytic primitives widened to double, moving ones with their velocities. Plain data; the
// Oracle loops over all of it (no BVH).
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "../core/scene.h"
#include "heightfield.h"

namespace curtain::oracle {

struct WorldTriangle {
  glm::dvec3 v0, v1, v2;          // world space
  glm::dvec3 n0, n1, n2;          // world-space unit vertex normals (when hasNormals)
  glm::dvec3 geometricNormal;     // normalize(cross(v1 - v0, v2 - v0)); zero when degenerate
  bool hasNormals = false;
  uint32_t material = 0;
  glm::dvec3 velocity{0.0};       // its instance's world-space velocity (motion blur)
  // The vertices at scene time t: v_i + t * velocity (docs/distribution.md, "Motion"). A
  // translation keeps the normals.
  glm::dvec3 at(int vertex, double t) const {
    return (vertex == 0 ? v0 : vertex == 1 ? v1 : v2) + t * velocity;
  }
};

struct WorldSphere {
  glm::dvec3 center;
  double radius = 1.0;
  uint32_t material = 0;
  glm::dvec3 velocity{0.0};
  glm::dvec3 centerAt(double t) const { return center + t * velocity; }
};

struct WorldCone {
  glm::dvec3 base;
  double baseRadius = 1.0;
  glm::dvec3 apex;
  double apexRadius = 0.0;
  uint32_t material = 0;
};

struct World {
  std::vector<WorldTriangle> triangles;  // index i has primRef (PRIM_TRIANGLE << 29) | i
  std::vector<WorldSphere> spheres;      // (PRIM_SPHERE << 29) | i
  std::vector<WorldCone> cones;          // (PRIM_CONE << 29) | i
  std::vector<WorldHeightfield> heightfields;  // (PRIM_HEIGHTFIELD << 29) | i
};

// Positions go through objectToWorld, normals through its inverse transpose (both in double);
// triangles follow Scene::instances order, then each mesh's index-buffer order. Index and material
// references must be valid (an importer's job): checked with CURTAIN_CHECK.
World flattenScene(const Scene& scene);

}  // namespace curtain::oracle
