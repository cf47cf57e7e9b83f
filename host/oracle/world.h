// The Scene flattened to world space in double precision: every instance's triangles transformed
// and numbered exactly as the GPU numbers them (docs/whitted.md, "Primitive references"), the
// analytic primitives widened to double, moving ones with their motion keys. Plain data; the
// Oracle loops over all of it (no BVH).
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "../core/scene.h"
#include "heightfield.h"

namespace curtain::oracle {

// Keyframed motion (docs/distribution.md, "Motion"), evaluated in double: K + 1 keys at equally
// spaced times over [open, close]; between keys every point moves linearly. Times outside the
// shutter take the nearer end.
struct MotionSpan {
  double open = 0.0;
  double close = 0.0;
  uint32_t segments = 0;  // K; 0: it stands still
  // The key segment s and the fraction f in it at scene time t.
  void locate(double t, size_t& s, double& f) const;
};

struct WorldTriangle {
  glm::dvec3 v0, v1, v2;          // world space (key 0 when it moves)
  glm::dvec3 n0, n1, n2;          // world-space unit vertex normals (when hasNormals)
  glm::dvec3 geometricNormal;     // normalize(cross(v1 - v0, v2 - v0)); zero when degenerate
  bool hasNormals = false;        // false for an instance that turns or scales over the shutter
  // Texture coordinates (TEXCOORD_0, _1; (0, 0) when the mesh has none) and COLOR_0 (linear
  // RGBA; 1 when none) at v0, v1, v2.
  glm::dvec2 uv0[3]{}, uv1[3]{};
  glm::dvec4 color[3]{glm::dvec4(1.0), glm::dvec4(1.0), glm::dvec4(1.0)};
  // TANGENT in world space with its handedness (negated under a mirroring instance transform);
  // hasTangents false when the mesh has none.
  glm::dvec4 tangent[3]{};
  bool hasTangents = false;
  uint32_t material = 0;
  MotionSpan motion;
  std::vector<glm::dvec3> keys;   // 3 (K + 1) vertices: key k's v0, v1, v2 at 3k .. 3k + 2
  // The vertex at scene time t (inline for still triangles: the brute-force loops call it for
  // every triangle and ray).
  glm::dvec3 at(int vertex, double t) const {
    if (motion.segments == 0) return vertex == 0 ? v0 : vertex == 1 ? v1 : v2;
    return keyedAt(vertex, t);
  }
  glm::dvec3 keyedAt(int vertex, double t) const;
  // normalize(cross(v1 - v0, v2 - v0)) at scene time t (zero when degenerate then).
  glm::dvec3 geometricNormalAt(double t) const;
};

struct WorldSphere {
  glm::dvec3 center;
  double radius = 1.0;
  uint32_t material = 0;
  MotionSpan motion;
  std::vector<glm::dvec4> keys;   // K + 1 of (centre, radius)
  glm::dvec3 centerAt(double t) const { return motion.segments == 0 ? center : keyedCenterAt(t); }
  double radiusAt(double t) const { return motion.segments == 0 ? radius : keyedRadiusAt(t); }
  glm::dvec3 keyedCenterAt(double t) const;
  double keyedRadiusAt(double t) const;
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
